// The experience map: a graph of experiences (pose-cell pose + view template + map pose) joined by
// links carrying odometric transforms, relaxed after every change. Positions come from odometry only.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "motion/odometry.h"
#include "ratslam/pose_cell_network.h"
#include "ratslam/ratslam_params.h"

namespace lodestone {

struct Experience {
  PoseCellPose pc;              // pose-cell estimate when it was created
  std::size_t template_id = 0;  // view template it was created with
  Pose2 map;                    // map pose, metres and radians (changed by relaxation)
  double t_s = 0.0;
  std::size_t step = 0;         // step of creation
};

// A link from experience `from` to `to`, in the frame of `from`: the target lies d_m away in
// direction heading_rad (relative to from's heading) and faces facing_rad relative to it.
struct ExperienceLink {
  std::size_t from = 0, to = 0;
  double d_m = 0.0;
  double heading_rad = 0.0;
  double facing_rad = 0.0;
  double dt_s = 0.0;            // time travelled along the link
};

enum class ExperienceAction {
  None,        // stay with the current experience
  CreateNode,  // a new experience, linked from the current one
  CreateEdge,  // switch to an existing experience through a new link: a loop closure
  SetNode,     // switch to an existing experience already linked from the current one
};

class ExperienceMap {
 public:
  // dim_xy and dim_th are the pose-cell dimensions (distances wrap on them). invalid_argument
  // for invalid parameters.
  ExperienceMap(const ExperienceMapParams& params, int dim_xy, int dim_th);

  // Dead reckoning since the current experience, in its frame (translation in the step's start
  // frame, then turn).
  void on_odo(const OdometryStep& step);

  // The decision after a pose-cell step with a view (OpenRatSLAM's rule): with no experience, or
  // none of this template, create one. Otherwise, when the pose-cell estimate (turned back by
  // rel_rad) is more than delta_pc_threshold cells from the current experience or the template
  // changed, switch to the closest experience of this template if it is within the threshold,
  // else create one. Every action is followed by relaxation.
  ExperienceAction on_view(const PoseCellPose& pc, std::size_t template_id, double rel_rad, double t_s, std::size_t step);

  // `loops` Gauss-Seidel passes over all links, in creation order: each link moves its two ends
  // towards agreement by `correction` of the error (position, then heading).
  void relax(int loops);
  // Sum over links of the squared position error |to - predicted(from, link)|^2, m^2.
  double link_error() const;

  const std::vector<Experience>& experiences() const { return exps_; }
  const std::vector<ExperienceLink>& links() const { return links_; }
  std::optional<std::size_t> current() const { return current_; }
  // The robot's pose: the current experience plus the dead reckoning since it (before any
  // experience: the dead reckoning from the start at initial_heading_deg).
  Pose2 robot_pose() const;
  // The dead reckoning since the current experience, in that experience's frame (x forward along
  // its heading), so it can be replayed on the final map.
  Pose2 offset_in_current() const;
  std::size_t loop_closures() const { return loop_closures_; }  // CreateEdge actions
  std::size_t revisits() const { return revisits_; }            // CreateEdge + SetNode actions
  const ExperienceMapParams& params() const { return p_; }

 private:
  void create(const PoseCellPose& pc, std::size_t template_id, double rel_rad, double t_s, std::size_t step);
  bool linked(std::size_t a, std::size_t b) const;
  void add_link(std::size_t to, double rel_rad);
  const Pose2& base() const;  // the current experience's pose, or the start pose before any
  void set_current(std::size_t id, double rel_rad);

  ExperienceMapParams p_;
  int dim_xy_, dim_th_;
  std::vector<Experience> exps_;
  std::vector<ExperienceLink> links_;
  std::vector<std::vector<std::size_t>> by_template_;   // experiences of each template id
  std::vector<std::vector<std::size_t>> links_of_;      // links touching each experience
  std::optional<std::size_t> current_;
  Pose2 start_;  // (0, 0, initial_heading_deg)
  double acc_x_ = 0.0, acc_y_ = 0.0, acc_th_ = 0.0, acc_dt_ = 0.0;  // in the frame of base()
  std::size_t loop_closures_ = 0, revisits_ = 0;
};

}  // namespace lodestone
