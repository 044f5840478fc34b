// Experience creation, switching and graph relaxation. Unlike OpenRatSLAM, the dead reckoning lives
// in the current experience's frame and a link's time is the time since the last experience.
#include "ratslam/experience_map.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace lodestone {

namespace {

// Angles here are sums of a few wrapped angles, so a loop is cheaper than fmod (relaxation
// wraps four angles per link and pass, and is the loop's hot spot).
double wrap_pi(double a) {
  constexpr double pi = std::numbers::pi;
  if (!std::isfinite(a)) return a;
  while (a > pi) a -= 2 * pi;
  while (a <= -pi) a += 2 * pi;
  return a;
}

}  // namespace

ExperienceMap::ExperienceMap(const ExperienceMapParams& params, int dim_xy, int dim_th)
    : p_(params), dim_xy_(dim_xy), dim_th_(dim_th) {
  RatSlamParams all;
  all.experience_map = params;
  validate(all);
  if (dim_xy < 1 || dim_th < 1) throw std::invalid_argument("experience map: pose-cell dimensions must be >= 1");
  start_.th = p_.initial_heading_deg * std::numbers::pi / 180.0;
}

const Pose2& ExperienceMap::base() const { return current_ ? exps_[*current_].map : start_; }

// The dead reckoning is kept in the current experience's own frame, so when relaxation moves or
// turns that experience the robot moves with it. (OpenRatSLAM keeps it in the map frame, where it
// goes stale whenever the current experience is relaxed, and the next link inherits the error.)
void ExperienceMap::on_odo(const OdometryStep& s) {
  const double c = std::cos(acc_th_), sn = std::sin(acc_th_);
  acc_x_ += c * s.forward_m - sn * s.lateral_m;
  acc_y_ += sn * s.forward_m + c * s.lateral_m;
  acc_th_ = wrap_pi(acc_th_ + s.dtheta_rad);
  acc_dt_ += s.dt_s;
}

Pose2 ExperienceMap::robot_pose() const {
  const Pose2& b = base();
  const double c = std::cos(b.th), s = std::sin(b.th);
  return {b.x + c * acc_x_ - s * acc_y_, b.y + s * acc_x_ + c * acc_y_, wrap_pi(b.th + acc_th_)};
}

Pose2 ExperienceMap::offset_in_current() const { return {acc_x_, acc_y_, acc_th_}; }

bool ExperienceMap::linked(std::size_t a, std::size_t b) const {
  for (std::size_t l : links_of_[a]) {
    const ExperienceLink& k = links_[l];
    if ((k.from == a && k.to == b) || (k.from == b && k.to == a)) return true;
  }
  return false;
}

// A link from the current experience to `to` at the robot's pose now (the dead reckoning since
// the current one, already in its frame); the target faces the robot's heading turned back by rel_rad.
void ExperienceMap::add_link(std::size_t to, double rel_rad) {
  const std::size_t from = *current_;
  ExperienceLink l;
  l.from = from;
  l.to = to;
  l.d_m = std::hypot(acc_x_, acc_y_);
  l.heading_rad = (acc_x_ == 0 && acc_y_ == 0) ? 0.0 : std::atan2(acc_y_, acc_x_);
  l.facing_rad = wrap_pi(acc_th_ - rel_rad);
  l.dt_s = acc_dt_;
  links_of_[from].push_back(links_.size());
  links_of_[to].push_back(links_.size());
  links_.push_back(l);
}

void ExperienceMap::set_current(std::size_t id, double rel_rad) {
  current_ = id;
  acc_x_ = acc_y_ = 0.0;
  acc_dt_ = 0.0;
  acc_th_ = wrap_pi(rel_rad);  // the robot faces rel_rad from the experience's heading
}

void ExperienceMap::create(const PoseCellPose& pc, std::size_t template_id, double rel_rad, double t_s, std::size_t step) {
  const Pose2 robot = robot_pose();
  Experience e;
  e.pc = pc;
  e.template_id = template_id;
  e.map = {robot.x, robot.y, wrap_pi(robot.th - rel_rad)};
  e.t_s = t_s;
  e.step = step;
  const std::size_t id = exps_.size();
  exps_.push_back(e);
  links_of_.emplace_back();
  if (template_id >= by_template_.size()) by_template_.resize(template_id + 1);
  by_template_[template_id].push_back(id);
  if (current_) add_link(id, rel_rad);
  set_current(id, rel_rad);
}

ExperienceAction ExperienceMap::on_view(const PoseCellPose& pc_in, std::size_t template_id, double rel_rad, double t_s,
                                        std::size_t step) {
  if (!std::isfinite(rel_rad)) throw std::invalid_argument("experience map: relative angle must be finite");
  // Compare the pose-cell heading as it was when the template was seen.
  PoseCellPose pc = pc_in;
  pc.th -= rel_rad * dim_th_ / (2 * std::numbers::pi);
  ExperienceAction action = ExperienceAction::None;
  const bool known_template = template_id < by_template_.size() && !by_template_[template_id].empty();
  if (!current_ || !known_template) {
    create(pc, template_id, rel_rad, t_s, step);
    action = ExperienceAction::CreateNode;
  } else {
    const Experience& cur = exps_[*current_];
    const double delta = pose_cell_distance(pc, cur.pc, dim_xy_, dim_th_);
    if (delta > p_.delta_pc_threshold || template_id != cur.template_id) {
      std::size_t best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t id : by_template_[template_id]) {
        const double d = pose_cell_distance(pc, exps_[id].pc, dim_xy_, dim_th_);
        if (d < best_d) {
          best_d = d;
          best = id;
        }
      }
      if (best_d < p_.delta_pc_threshold && best != *current_) {
        ++revisits_;
        if (!linked(*current_, best)) {
          add_link(best, rel_rad);
          ++loop_closures_;
          action = ExperienceAction::CreateEdge;
        } else {
          action = ExperienceAction::SetNode;
        }
        set_current(best, rel_rad);
      } else if (best_d >= p_.delta_pc_threshold) {
        create(pc, template_id, rel_rad, t_s, step);
        action = ExperienceAction::CreateNode;
      }
    }
  }
  if (action != ExperienceAction::None) relax(p_.loops);
  return action;
}

void ExperienceMap::relax(int loops) {
  const double c = p_.correction;
  for (int pass = 0; pass < loops; ++pass) {
    for (const ExperienceLink& l : links_) {
      Pose2& f = exps_[l.from].map;
      Pose2& t = exps_[l.to].map;
      const double px = f.x + l.d_m * std::cos(f.th + l.heading_rad);
      const double py = f.y + l.d_m * std::sin(f.th + l.heading_rad);
      const double ex = t.x - px, ey = t.y - py;
      f.x += c * ex;
      f.y += c * ey;
      t.x -= c * ex;
      t.y -= c * ey;
      const double dth = wrap_pi(t.th - (f.th + l.facing_rad));
      f.th = wrap_pi(f.th + c * dth);
      t.th = wrap_pi(t.th - c * dth);
    }
  }
}

double ExperienceMap::link_error() const {
  double sum = 0;
  for (const ExperienceLink& l : links_) {
    const Pose2& f = exps_[l.from].map;
    const Pose2& t = exps_[l.to].map;
    const double ex = t.x - (f.x + l.d_m * std::cos(f.th + l.heading_rad));
    const double ey = t.y - (f.y + l.d_m * std::sin(f.th + l.heading_rad));
    sum += ex * ex + ey * ey;
  }
  return sum;
}

}  // namespace lodestone
