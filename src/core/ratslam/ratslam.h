// Geomagnetic RatSLAM as one deterministic single-threaded loop: per step odometry, local view,
// pose cells (injection, then the network step), experience map, always in that order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "ratslam/experience_map.h"
#include "ratslam/local_view.h"
#include "motion/odometry.h"
#include "ratslam/pose_cell_network.h"
#include "ratslam/ratslam_params.h"

namespace lodestone {

// What one step did, kept for every step (the Figure-18 diagrams, trajectories, evaluation).
struct RatSlamStep {
  double t_s = 0.0;
  std::optional<std::size_t> template_id;  // nullopt: no view this step
  bool template_created = false;
  double view_weight = 0.0;                // best candidate's match weight
  bool injected = false;
  std::optional<std::size_t> experience_id;
  ExperienceAction action = ExperienceAction::None;
  PoseCellPose pose_cells;                 // best pose after the step
  Pose2 odometry;                          // dead reckoning alone
  Pose2 ratslam;                           // the map's estimate at that time (online)
  Pose2 offset;                            // dead reckoning since the current experience, in its frame
};

class RatSlam {
 public:
  // Takes ownership of the local view. Throws std::invalid_argument for invalid parameters or a
  // null view.
  RatSlam(const RatSlamParams& params, std::unique_ptr<LocalView> view);

  // One step: `odo` is the motion since the previous step (none for the first), `sample` the
  // reading for the local view (nullptr for a replayed stream).
  const RatSlamStep& step(const OdometryStep& odo, const RawSample* sample, double t_s);

  const std::vector<RatSlamStep>& trace() const { return trace_; }
  const PoseCellNetwork& pose_cells() const { return pc_; }
  const ExperienceMap& experience_map() const { return em_; }
  const LocalView& local_view() const { return *view_; }
  const RatSlamParams& params() const { return p_; }

  // Every step placed on the final (relaxed) map: its experience's final pose plus its offset.
  // Before the first experience, the dead reckoning.
  std::vector<Pose2> final_trajectory() const;

 private:
  RatSlamParams p_;
  std::unique_ptr<LocalView> view_;
  PoseCellNetwork pc_;
  ExperienceMap em_;
  Pose2 odo_pose_;
  double distance_m_ = 0.0;
  std::vector<RatSlamStep> trace_;
};

// Builds the local view the parameters describe (a MagneticLocalView).
std::unique_ptr<LocalView> make_magnetic_local_view(const LocalViewParams& params);

// Counts and errors of a finished run.
struct RatSlamReport {
  std::size_t steps = 0;
  std::size_t templates = 0, experiences = 0, links = 0, loop_closures = 0, revisits = 0;
  std::size_t template_matches = 0;       // steps whose view matched an existing template
  std::size_t false_template_matches = 0; // ... created more than false_match_m from here (truth)
  std::size_t experience_revisits = 0, false_experience_revisits = 0;
  double false_match_pct = 0.0;           // 100 * false_template_matches / template_matches; NaN without truth
  double false_experience_pct = 0.0;
  double ate_odometry_m = 0.0;            // RMSE after rigid 2-D alignment; NaN without truth
  double ate_ratslam_m = 0.0;             // the final-map trajectory
  double ate_ratslam_online_m = 0.0;      // the estimate as it was at each step
  std::uint64_t fast_steps = 0, recoveries = 0, injections = 0;
  bool has_truth = false;
};

// Per-step marks of false matches against ground truth (false when there is none).
struct FalseMatchMarks {
  std::vector<char> template_false;    // the step matched a template created > limit away
  std::vector<char> experience_false;  // the step switched to an experience created > limit away
};

inline constexpr double kFalseMatchDistanceM = 1.0;  // matched places more than 1 m apart

// `truth` is empty or one optional position per step.
FalseMatchMarks false_matches(const RatSlam& slam, const std::vector<std::optional<Point2>>& truth,
                              double limit_m = kFalseMatchDistanceM);
RatSlamReport make_report(const RatSlam& slam, const std::vector<std::optional<Point2>>& truth);

// Runs a whole recording: step k gets odometry.steps[k] and samples[k] (samples may be empty for a
// stream; times from `t`).
void run_ratslam(RatSlam& slam, const std::vector<double>& t, const std::vector<OdometryStep>& odometry,
                 const std::vector<RawSample>* samples);

}  // namespace lodestone
