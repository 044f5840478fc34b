// Footprint overlap by rasterising both footprints on one grid over their joint bounding box.
#include "survey/site_overlap.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace lodestone {

namespace {

struct Footprint {
  const SiteData* sd;
  double cell;
  bool rooms;
  Bounds bounds;
  std::set<std::pair<long long, long long>> cells;  // surveyed grid cells, for a site without rooms
};

std::pair<long long, long long> cell_of(const Footprint& f, const Point2& p) {
  const Point2 o = f.sd->site.grid_origin;
  return {static_cast<long long>(std::floor((p.x - o.x) / f.cell)), static_cast<long long>(std::floor((p.y - o.y) / f.cell))};
}

Footprint footprint(const SiteData& sd) {
  Footprint f{&sd, std::max(sd.site.grid_cell_m > 0 ? sd.site.grid_cell_m : 1.0, 0.25), !sd.site.rooms.empty(), {}, {}};
  if (f.rooms) {
    for (const Room& r : sd.site.rooms)
      for (const Point2& p : r.outline) f.bounds.extend(p);
  } else {
    for (const Fingerprint& fp : sd.fingerprints) {
      if (!std::isfinite(fp.position.x) || !std::isfinite(fp.position.y)) continue;
      f.bounds.extend({fp.position.x - f.cell, fp.position.y - f.cell});
      f.bounds.extend({fp.position.x + f.cell, fp.position.y + f.cell});
      f.cells.insert(cell_of(f, fp.position));
    }
  }
  return f;
}

bool covers(const Footprint& f, const Point2& p) {
  if (f.rooms) return f.sd->site.room_at(p) >= 0;
  return f.cells.count(cell_of(f, p)) > 0;
}

}  // namespace

double site_overlap(const SiteData& a, const SiteData& b) {
  const Footprint fa = footprint(a), fb = footprint(b);
  if (!fa.bounds.valid || !fb.bounds.valid) return 0.0;
  Bounds all = fa.bounds;
  all.extend({fb.bounds.min_x, fb.bounds.min_y});
  all.extend({fb.bounds.max_x, fb.bounds.max_y});
  // About 200 x 200 samples: an IoU to half a per cent, whatever the floor's size.
  const double step = std::max(all.width(), all.height()) / 200.0;
  if (!(step > 0.0)) return 0.0;
  long both = 0, either = 0;
  for (double y = all.min_y + step / 2; y < all.max_y; y += step)
    for (double x = all.min_x + step / 2; x < all.max_x; x += step) {
      const bool ina = covers(fa, {x, y}), inb = covers(fb, {x, y});
      both += ina && inb;
      either += ina || inb;
    }
  return either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

}  // namespace lodestone
