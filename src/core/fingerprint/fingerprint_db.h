// The fingerprint database in the layout the measurement model scans: structure of arrays with
// the positions, the room index and the chosen components of every fingerprint, contiguous.
#pragma once

#include <string>
#include <vector>

#include "field/field_components.h"
#include "fingerprint/fingerprint.h"
#include "survey/site.h"

namespace lodestone {

class FingerprintDb {
 public:
  FingerprintDb() = default;
  // Takes positions, rooms and means of the fingerprints; rooms are resolved by name against the
  // site's rooms, then by the site polygons when a fingerprint has no room name.
  FingerprintDb(const std::vector<Fingerprint>& fingerprints, const Site& site);

  size_t size() const { return x_.size(); }
  bool empty() const { return x_.empty(); }
  double x(size_t i) const { return x_[i]; }
  double y(size_t i) const { return y_[i]; }
  const std::vector<double>& xs() const { return x_; }
  const std::vector<double>& ys() const { return y_; }
  Point2 position(size_t i) const { return {x_[i], y_[i]}; }
  int room(size_t i) const { return room_[i]; }        // -1 when unknown
  double value(size_t i, Component c) const { return values_[static_cast<int>(c)][i]; }
  const std::vector<double>& column(Component c) const { return values_[static_cast<int>(c)]; }
  const std::vector<std::string>& room_names() const { return room_names_; }
  bool has_rooms() const;                                // at least one fingerprint has a room
  // Room of an arbitrary point (an estimate): the room polygon containing it, else the room of the
  // nearest fingerprint (so sites with named but undrawn rooms still get a room rate).
  int room_of(const Point2& p) const;
  // True when every fingerprint carries tilt-compensated Z and H.
  bool has_tilt() const { return has_tilt_; }

  void add(const Point2& p, int room, const ComponentValues& mean);
  void set_room_names(std::vector<std::string> names) { room_names_ = std::move(names); }

 private:
  std::vector<double> x_, y_;
  std::vector<int> room_;
  std::array<std::vector<double>, kComponentCount> values_;
  std::vector<std::string> room_names_;
  std::vector<Polygon> room_outlines_;  // parallel to room_names_, empty when not drawn
  bool has_tilt_ = true;
};

// The components Algorithm 1 uses for a set: F -> {F}; HZ -> {H, Z} when both database and query
// are tilt-compensated, else {H', Z'}; XYZ -> {X', Y', Z'}.
std::vector<Component> components_for(ComponentSet set, bool tilt_available);

}  // namespace lodestone
