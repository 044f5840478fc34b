// Table XI: six route evaluations (global and room known, three component sets) of one walk.
#include "fingerprint/route_table.h"

#include <stdexcept>

#include "text/message.h"

namespace lodestone {

int component_set_index(ComponentSet s) {
  switch (s) {
    case ComponentSet::F: return 0;
    case ComponentSet::HZ: return 1;
    case ComponentSet::XYZ: return 2;
  }
  return 0;
}

RouteTable evaluate_route_table(const FingerprintDb& db, const Walk& walk, const Site& site,
                                const RouteTableOptions& options) {
  if (db.empty()) throw std::invalid_argument("the fingerprint database is empty");
  RouteTable t;
  t.walk_name = walk.name;
  t.options = options;
  t.rooms_available = db.has_rooms();
  for (bool room_known : {false, true}) {
    for (ComponentSet set : kAllComponentSets) {
      RouteColumn& col = (room_known ? t.room_known : t.global)[static_cast<size_t>(component_set_index(set))];
      if (room_known && !t.rooms_available) {
        col.error = LODESTONE_TR_NOOP("lodestone::core", "the database has no rooms");
        continue;
      }
      LocalizerParams p;
      p.model.components = set;
      p.model.sigma_ut = options.sigma_ut;
      p.method = options.method;
      RouteOptions ro;
      ro.every_s = options.every_s;
      ro.room_known = room_known;
      try {
        col.result = evaluate_route(db, p, walk, site, ro);
      } catch (const std::invalid_argument& e) {
        col.error = e.what();
      }
    }
  }
  return t;
}

}  // namespace lodestone
