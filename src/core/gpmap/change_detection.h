// Has the building's field changed? Readings of a new walk or survey are compared with a GP map of
// the old survey as standardized residuals, z = (reading - map mean) / sd, where the sd is the
// map's uncertainty about the field there plus the noise a new reading has; readings beyond a
// threshold are grouped into regions (a moved cabinet, new steel), and a live monitor says when a
// walk leaves the map's band for more than a moment.
#pragma once

#include <vector>

#include "fingerprint/fingerprint.h"
#include "gpmap/gp_map.h"
#include "survey/walk.h"

namespace lodestone {

struct ChangeReading {
  double x = 0.0, y = 0.0;   // site metres
  double value = 0.0;        // uT
  double known_var = 0.0;    // known variance of the value (of a fingerprint's mean), uT^2
  double t = 0.0;            // seconds
  // A mean of many samples (a fingerprint): its known_var replaces the one-sample sensor noise of
  // the map's model (GpHyper::reading_sd_ut), which a mean does not carry.
  bool is_mean = false;
};

// One reading per fingerprint with component c (its mean, with the variance of that mean).
std::vector<ChangeReading> change_readings_from_fingerprints(const std::vector<Fingerprint>& fps, Component c);
// The walk's readings with a ground-truth position, one per every_s seconds (0: all).
std::vector<ChangeReading> change_readings_from_walk(const Walk& walk, Component c, double every_s = 0.1);

// The smallest region worth reporting: a walk reading is one sample, so a region needs two of
// them; a fingerprint is already the mean of a capture's samples, and on a 1 m grid a small object
// (a cabinet) may change only the one cell it stands next to.
inline constexpr int kMinRegionReadingsWalk = 2;
inline constexpr int kMinRegionReadingsFingerprints = 1;

struct ChangeOptions {
  double threshold_z = 3.0;    // a reading is flagged when |z| exceeds this
  int min_readings = kMinRegionReadingsWalk;   // regions with fewer flagged readings are dropped
  bool remove_offset = true;   // subtract the readings' median residual first (offset_ut)
  // A reading where the map's field sd is above this share of its prior sd is not compared: the
  // old survey did not see that spot (the map there is little more than its prior), so a
  // difference is news about the field, not a change of it. 0.8: the map has removed at least a
  // third of the prior variance.
  double mapped_sd_share = 0.8;
};

struct ChangeRegion {
  Point2 centre;               // mean position of its flagged readings
  double radius_m = 0.0;       // farthest member from the centre, at least half the link distance
  double max_abs_z = 0.0;
  double mean_delta_ut = 0.0;  // mean of reading - map mean - offset_ut
  int n = 0;                   // flagged readings in it
};

struct ChangeResult {
  int n = 0;                   // readings compared (on the mapped area)
  int unmapped = 0;            // readings not compared: where the map is its prior (mapped_sd_share)
  double flagged_pct = 0.0;    // share with |z| > threshold
  double offset_ut = 0.0;      // the median residual removed (0 with remove_offset false)
  double link_m = 0.0;         // the single-linkage distance of the regions
  std::vector<double> z;       // per reading, in input order; NaN where unmapped
  std::vector<ChangeRegion> regions;   // largest max_abs_z first
};

// Throws GpError for fewer than 3 readings or a non-finite position, value or variance, and
// std::invalid_argument for options out of range.
ChangeResult detect_changes(const GpFieldMap& map, const std::vector<ChangeReading>& readings,
                            const ChangeOptions& options = {});

// The live version for a walk in progress: fed one reading's z at a time, it goes off band after k
// consecutive readings beyond the threshold and back in band after k consecutive inside, so one
// stray reading neither raises nor clears the warning. A NaN z (no prediction) changes nothing.
class LiveBandMonitor {
 public:
  explicit LiveBandMonitor(double threshold_z = 3.0, int k = 3);
  // Returns off_band() after this reading.
  bool add(double z);
  bool off_band() const { return off_band_; }
  void reset();

 private:
  double threshold_;
  int k_;
  int run_ = 0;          // consecutive readings that disagree with the current state
  bool off_band_ = false;
};

}  // namespace lodestone
