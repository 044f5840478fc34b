// The pose cell network: a 3-D continuous attractor network over (x, y, theta) that wraps on every
// axis, moved by odometry and pulled by view-template injection (Milford; OpenRatSLAM, re-derived).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "ratslam/ratslam_params.h"

namespace lodestone {

// A position in the network in cell units: x, y in [0, dim_xy), th in [0, dim_th); fractional.
struct PoseCellPose {
  double x = 0.0;
  double y = 0.0;
  double th = 0.0;
  friend bool operator==(const PoseCellPose&, const PoseCellPose&) = default;
};

// Shortest wrapped distance per axis, combined as sqrt(dx^2 + dy^2 + dth^2), in cells (the
// experience map's measure; it mixes xy and theta cells as OpenRatSLAM does).
double pose_cell_distance(const PoseCellPose& a, const PoseCellPose& b, int dim_xy, int dim_th);

struct PoseCellCounters {
  std::uint64_t steps = 0;
  std::uint64_t fast_steps = 0;   // steps that moved the packet more than one cell (speed too high for the cell size)
  std::uint64_t recoveries = 0;   // steps whose activity vanished and was re-seeded at the last best pose
  std::uint64_t injections = 0;   // view-template messages that added energy
  std::uint64_t templates = 0;    // view templates remembered
};

class PoseCellNetwork {
 public:
  // Throws std::invalid_argument for invalid parameters (see validate()).
  explicit PoseCellNetwork(const PoseCellParams& params);

  // All activity in the single centre cell (dim_xy/2, dim_xy/2, dim_th/2), templates forgotten.
  void reset();

  // One odometry step, in this fixed order: excitation, inhibition, global inhibition (clipped at
  // zero), normalisation to unit mass, translation, rotation, best pose. The translation is given
  // in the body frame (forward, and lateral to the left for holonomic odometry such as the
  // Kok-Solin model); each theta layer moves along its own direction, the mass split bilinearly,
  // which is exact for any direction, either sign and any length. Non-finite input: invalid_argument.
  void step(double forward_m, double lateral_m, double dtheta_rad);
  void on_odo(double v_m_s, double w_rad_s, double dt_s) { step(v_m_s * dt_s, 0.0, w_rad_s * dt_s); }

  // One view-template message (the local view's output for this step). The first sighting of an
  // id remembers the current best pose; a later one injects energy at the remembered pose turned
  // by rel_rad, scaled down by the template's active decay (repeats of the previous id raise it, so
  // a long run of one template injects at most a couple of times), and only when at least
  // vt_inject_min_age templates were created after it. Ids may arrive in any order. Returns true
  // when energy was injected.
  bool on_view_template(std::size_t id, double rel_rad);

  // Adds `energy` at a fractional pose, split trilinearly over the 8 surrounding cells.
  void inject(const PoseCellPose& at, double energy);

  // The estimate after the last step: the circular mean of the activity in a window of
  // +-cells_to_avg cells around the strongest cell.
  const PoseCellPose& best() const { return best_; }
  double best_heading_rad() const;  // best().th in radians, [0, 2 pi)

  double distance_cells(const PoseCellPose& a, const PoseCellPose& b) const {
    return pose_cell_distance(a, b, dxy_, dth_);
  }

  double activity(int x, int y, int th) const;   // wrapped indices
  std::size_t active_cells() const { return cur().list.size(); }
  double total_mass() const;
  // Activity summed over theta, dim_xy * dim_xy values, row-major (index y * dim_xy + x): the x-y
  // projection a SLAM page draws.
  std::vector<double> xy_projection() const;
  // Calls f(x, y, th, activity) for every active cell, in a fixed order.
  template <class F> void for_each_active(F&& f) const {
    const Buffer& b = cur();
    for (std::uint32_t c : b.list) f(int(c % dxy_), int((c / dxy_) % dxy_), int(c / (dxy_ * dxy_)), b.v[c]);
  }

  std::optional<PoseCellPose> template_pose(std::size_t id) const;
  const PoseCellCounters& counters() const { return counters_; }
  bool last_step_fast() const { return last_fast_; }
  bool last_step_recovered() const { return last_recovered_; }
  const PoseCellParams& params() const { return p_; }

 private:
  struct Template {
    bool known = false;
    PoseCellPose pose;
    double decay = 0.0;            // active decay after the restore of message decay_msg
    std::uint64_t decay_msg = 0;
    std::uint64_t order = 0;       // creation ordinal
  };
  struct Interval {
    int start = 0;
    int len = 0;
  };
  struct Buffer {
    std::vector<double> v;              // zero outside `list`
    std::vector<std::uint32_t> stamp;   // stamp[c] == gen  <=>  c is in `list`
    std::vector<std::uint32_t> list;
    std::uint32_t gen = 1;
  };

  void excite_and_inhibit();
  void path_integrate(double forward_m, double lateral_m, double dtheta_rad);
  void find_best();
  void seed(int x, int y, int th);
  void new_generation(Buffer& b);
  void add_to(Buffer& b, std::uint32_t cell, double value);
  void clear(Buffer& b);
  void intervals(const std::vector<char>& occupied, int dim, std::vector<Interval>& out) const;
  void convolve_box(int nx, int ny, int nt, int sx, int sy, int st, bool direct, double& mass);
  double decay_at(const Template& t, std::uint64_t msg) const;

  std::uint32_t index(int x, int y, int th) const {
    return static_cast<std::uint32_t>((th * dxy_ + y) * dxy_ + x);
  }

  PoseCellParams p_;
  int dxy_ = 0, dth_ = 0, pad_ = 0;
  std::vector<double> ge_, gc_;       // 1-D kernels: excitation, and inhibition composed with excitation
  std::vector<double> sin_xy_, cos_xy_, sin_th_, cos_th_;
  Buffer bufs_[2];                    // the current activity and the next one, swapped per stage
  int cur_ = 0;
  Buffer& cur() { return bufs_[cur_]; }
  const Buffer& cur() const { return bufs_[cur_]; }
  Buffer& nxt() { return bufs_[1 - cur_]; }
  // Scratch for the box convolution (reused every step).
  std::vector<double> box_in_, t1e_, t2e_, t1c_, t2c_, box_out_;
  std::vector<char> row_used_;
  std::vector<std::uint32_t> gx_;
  std::vector<char> occ_x_, occ_y_, occ_t_;
  std::vector<int> ivx_, ivy_, ivt_;  // coordinate -> interval
  std::vector<Interval> ix_, iy_, it_;
  std::vector<std::vector<std::uint32_t>> box_cells_;
  std::vector<double> mx_, my_, mt_;

  PoseCellPose best_;
  std::vector<Template> templates_;
  std::uint64_t vt_msgs_ = 0;
  std::uint64_t created_ = 0;
  std::optional<std::size_t> prev_vt_;
  PoseCellCounters counters_;
  bool last_fast_ = false, last_recovered_ = false;
};

}  // namespace lodestone
