// Packing fingerprints into the structure-of-arrays database and choosing Algorithm 1's components.
#include "fingerprint/fingerprint_db.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lodestone {

FingerprintDb::FingerprintDb(const std::vector<Fingerprint>& fingerprints, const Site& site) {
  std::vector<std::string> names;
  for (const auto& r : site.rooms) names.push_back(r.name);
  auto index_of = [&names](const std::string& n) {
    auto it = std::find(names.begin(), names.end(), n);
    if (it != names.end()) return static_cast<int>(it - names.begin());
    names.push_back(n);
    return static_cast<int>(names.size() - 1);
  };
  x_.reserve(fingerprints.size());
  y_.reserve(fingerprints.size());
  room_.reserve(fingerprints.size());
  for (auto& col : values_) col.reserve(fingerprints.size());
  for (const auto& fp : fingerprints) {
    int room = -1;
    if (!fp.room.empty())
      room = index_of(fp.room);
    else
      room = site.room_at(fp.position);
    add(fp.position, room, fp.mean);
  }
  room_names_ = std::move(names);
  room_outlines_.assign(room_names_.size(), {});
  for (size_t i = 0; i < site.rooms.size(); ++i) room_outlines_[i] = site.rooms[i].outline;
}

int FingerprintDb::room_of(const Point2& p) const {
  for (size_t r = 0; r < room_outlines_.size(); ++r)
    if (room_outlines_[r].size() >= 3 && contains(room_outlines_[r], p)) return static_cast<int>(r);
  int best_room = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < size(); ++i) {
    const double dx = x_[i] - p.x, dy = y_[i] - p.y, d2 = dx * dx + dy * dy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best_room = room_[i];
    }
  }
  return best_room;
}

void FingerprintDb::add(const Point2& p, int room, const ComponentValues& mean) {
  x_.push_back(p.x);
  y_.push_back(p.y);
  room_.push_back(room);
  for (int k = 0; k < kComponentCount; ++k) values_[k].push_back(mean[k]);
  if (!lodestone::has_tilt(mean)) has_tilt_ = false;
}

bool FingerprintDb::has_rooms() const {
  return std::any_of(room_.begin(), room_.end(), [](int r) { return r >= 0; });
}

std::vector<Component> components_for(ComponentSet set, bool tilt_available) {
  switch (set) {
    case ComponentSet::F: return {Component::F};
    case ComponentSet::HZ:
      if (tilt_available) return {Component::H, Component::V};
      return {Component::Hs, Component::Zs};
    case ComponentSet::XYZ: return {Component::Xs, Component::Ys, Component::Zs};
  }
  return {Component::F};
}

}  // namespace lodestone
