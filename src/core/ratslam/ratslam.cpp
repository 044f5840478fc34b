// The RatSLAM loop and its evaluation: false matches against ground truth, and the absolute
// trajectory error of odometry alone and of RatSLAM after rigid alignment.
#include "ratslam/ratslam.h"

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "ratslam/magnetic_local_view.h"
#include "ratslam/trajectory_metrics.h"

namespace lodestone {

RatSlam::RatSlam(const RatSlamParams& params, std::unique_ptr<LocalView> view)
    : p_(params),
      view_(std::move(view)),
      pc_(params.pose_cells),
      em_(params.experience_map, params.pose_cells.dim_xy, params.pose_cells.dim_th) {
  validate(p_);
  if (!view_) throw std::invalid_argument("RatSLAM needs a local view");
  odo_pose_.th = p_.experience_map.initial_heading_deg * std::numbers::pi / 180.0;
}

std::unique_ptr<LocalView> make_magnetic_local_view(const LocalViewParams& params) {
  return std::make_unique<MagneticLocalView>(params);
}

const RatSlamStep& RatSlam::step(const OdometryStep& odo, const RawSample* sample, double t_s) {
  const std::size_t k = trace_.size();
  // 1. Odometry: dead reckoning alone (for comparison) and the path length for sequence views.
  {
    const double c = std::cos(odo_pose_.th), s = std::sin(odo_pose_.th);
    odo_pose_.x += c * odo.forward_m - s * odo.lateral_m;
    odo_pose_.y += s * odo.forward_m + c * odo.lateral_m;
    odo_pose_.th += odo.dtheta_rad;
    distance_m_ += std::hypot(odo.forward_m, odo.lateral_m);
  }
  // 2. Local view.
  const std::optional<ViewOutput> view = view_->on_sample({k, t_s, sample, distance_m_});
  RatSlamStep st;
  st.t_s = t_s;
  // 3. Pose cells: the view's injection lands before this step's network update.
  if (view) {
    st.template_id = view->template_id;
    st.template_created = view->created;
    st.view_weight = view->best_weight;
    st.injected = pc_.on_view_template(view->template_id, view->rel_rad);
  }
  pc_.step(odo.forward_m, odo.lateral_m, odo.dtheta_rad);
  // 4. Experience map.
  em_.on_odo(odo);
  if (view) st.action = em_.on_view(pc_.best(), view->template_id, view->rel_rad, t_s, k);
  st.experience_id = em_.current();
  st.pose_cells = pc_.best();
  st.odometry = odo_pose_;
  st.ratslam = em_.robot_pose();
  st.offset = em_.offset_in_current();
  trace_.push_back(st);
  return trace_.back();
}

std::vector<Pose2> RatSlam::final_trajectory() const {
  std::vector<Pose2> out;
  out.reserve(trace_.size());
  const auto& exps = em_.experiences();
  for (const RatSlamStep& s : trace_) {
    if (!s.experience_id) {
      out.push_back(s.ratslam);
      continue;
    }
    const Pose2& e = exps[*s.experience_id].map;
    const double c = std::cos(e.th), sn = std::sin(e.th);
    out.push_back({e.x + c * s.offset.x - sn * s.offset.y, e.y + sn * s.offset.x + c * s.offset.y, e.th + s.offset.th});
  }
  return out;
}

void run_ratslam(RatSlam& slam, const std::vector<double>& t, const std::vector<OdometryStep>& odometry,
                 const std::vector<RawSample>* samples) {
  if (t.size() != odometry.size() || (samples && samples->size() != t.size()))
    throw std::invalid_argument("RatSLAM run: times, odometry and samples differ in length");
  for (std::size_t k = 0; k < t.size(); ++k) slam.step(odometry[k], samples ? &(*samples)[k] : nullptr, t[k]);
}

FalseMatchMarks false_matches(const RatSlam& slam, const std::vector<std::optional<Point2>>& truth, double limit_m) {
  const auto& tr = slam.trace();
  FalseMatchMarks m;
  m.template_false.assign(tr.size(), 0);
  m.experience_false.assign(tr.size(), 0);
  if (truth.size() != tr.size()) return m;
  std::map<std::size_t, std::size_t> first_seen;  // template id -> step of creation
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (!tr[k].template_id) continue;
    const auto [it, inserted] = first_seen.emplace(*tr[k].template_id, k);
    if (inserted || !truth[k] || !truth[it->second]) continue;
    m.template_false[k] = distance(*truth[k], *truth[it->second]) > limit_m;
  }
  const auto& exps = slam.experience_map().experiences();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (tr[k].action != ExperienceAction::CreateEdge && tr[k].action != ExperienceAction::SetNode) continue;
    const std::size_t c = exps[*tr[k].experience_id].step;
    if (truth[k] && c < truth.size() && truth[c]) m.experience_false[k] = distance(*truth[k], *truth[c]) > limit_m;
  }
  return m;
}

RatSlamReport make_report(const RatSlam& slam, const std::vector<std::optional<Point2>>& truth) {
  const auto& tr = slam.trace();
  const auto& em = slam.experience_map();
  RatSlamReport r;
  r.steps = tr.size();
  r.templates = slam.local_view().template_count();
  r.experiences = em.experiences().size();
  r.links = em.links().size();
  r.loop_closures = em.loop_closures();
  r.revisits = em.revisits();
  r.fast_steps = slam.pose_cells().counters().fast_steps;
  r.recoveries = slam.pose_cells().counters().recoveries;
  r.injections = slam.pose_cells().counters().injections;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& s : tr) {
    if (s.template_id && !s.template_created) ++r.template_matches;
    if (s.action == ExperienceAction::CreateEdge || s.action == ExperienceAction::SetNode) ++r.experience_revisits;
  }
  r.has_truth = truth.size() == tr.size() && !tr.empty();
  if (r.has_truth)
    for (const auto& p : truth) r.has_truth = r.has_truth && p.has_value();
  if (!r.has_truth) {
    r.false_match_pct = r.false_experience_pct = nan;
    r.ate_odometry_m = r.ate_ratslam_m = r.ate_ratslam_online_m = nan;
    return r;
  }
  const FalseMatchMarks marks = false_matches(slam, truth);
  for (std::size_t k = 0; k < tr.size(); ++k) {
    r.false_template_matches += marks.template_false[k] ? 1 : 0;
    r.false_experience_revisits += marks.experience_false[k] ? 1 : 0;
  }
  r.false_match_pct = r.template_matches ? 100.0 * double(r.false_template_matches) / double(r.template_matches) : 0.0;
  r.false_experience_pct =
      r.experience_revisits ? 100.0 * double(r.false_experience_revisits) / double(r.experience_revisits) : 0.0;
  std::vector<Point2> gt, odo, online, fin;
  const std::vector<Pose2> final_traj = slam.final_trajectory();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    gt.push_back(*truth[k]);
    odo.push_back({tr[k].odometry.x, tr[k].odometry.y});
    online.push_back({tr[k].ratslam.x, tr[k].ratslam.y});
    fin.push_back({final_traj[k].x, final_traj[k].y});
  }
  r.ate_odometry_m = absolute_trajectory_error(odo, gt);
  r.ate_ratslam_m = absolute_trajectory_error(fin, gt);
  r.ate_ratslam_online_m = absolute_trajectory_error(online, gt);
  return r;
}

}  // namespace lodestone
