// RatSLAM run export in the project's CSV and JSON conventions (csv_writer.h, json_writer.h);
// every table carries the odometry source so simulated odometry is always labelled.
#include "ratslam/ratslam_export.h"

#include <functional>
#include <ostream>
#include <system_error>

#include "io/csv_writer.h"
#include "io/file_access.h"
#include "io/io_error.h"
#include "io/json_writer.h"

namespace lodestone {

namespace {

std::string num(double v) { return csv_number(v); }
std::string num(std::size_t v) { return std::to_string(v); }
std::string opt(const std::optional<std::size_t>& v) { return v ? std::to_string(*v) : std::string(); }

}  // namespace

std::string_view experience_action_key(ExperienceAction a) {
  switch (a) {
    case ExperienceAction::None: return "none";
    case ExperienceAction::CreateNode: return "create_node";
    case ExperienceAction::CreateEdge: return "create_edge";
    case ExperienceAction::SetNode: return "set_node";
  }
  return "none";
}

void write_experience_map_json(JsonWriter& w, const ExperienceMap& map, const RunProvenance& prov) {
  w.begin_object();
  w.key("input").value(prov.input);
  w.key("odometry_source").value(prov.odometry_source);
  w.key("odometry_note").value(prov.odometry_note);
  w.key("experiences").begin_array();
  for (std::size_t i = 0; i < map.experiences().size(); ++i) {
    const Experience& e = map.experiences()[i];
    w.begin_object();
    w.key("id").value(i);
    w.key("x_m").value(e.map.x);
    w.key("y_m").value(e.map.y);
    w.key("th_rad").value(e.map.th);
    w.key("template_id").value(e.template_id);
    w.key("pc_x").value(e.pc.x);
    w.key("pc_y").value(e.pc.y);
    w.key("pc_th").value(e.pc.th);
    w.key("t_s").value(e.t_s);
    w.key("step").value(e.step);
    w.end_object();
  }
  w.end_array();
  w.key("links").begin_array();
  for (const ExperienceLink& l : map.links()) {
    w.begin_object();
    w.key("from").value(l.from);
    w.key("to").value(l.to);
    w.key("d_m").value(l.d_m);
    w.key("heading_rad").value(l.heading_rad);
    w.key("facing_rad").value(l.facing_rad);
    w.key("dt_s").value(l.dt_s);
    w.end_object();
  }
  w.end_array();
  w.key("current");
  if (map.current()) w.value(*map.current());
  else w.null();
  w.end_object();
}

void write_experiences_csv(std::ostream& out, const ExperienceMap& map, const RunProvenance& prov) {
  write_csv_row(out, {"id", "x_m", "y_m", "th_rad", "template_id", "pc_x", "pc_y", "pc_th", "t_s", "step", "odometry_source"});
  for (std::size_t i = 0; i < map.experiences().size(); ++i) {
    const Experience& e = map.experiences()[i];
    write_csv_row(out, {num(i), num(e.map.x), num(e.map.y), num(e.map.th), num(e.template_id), num(e.pc.x), num(e.pc.y),
                        num(e.pc.th), num(e.t_s), num(e.step), csv_field(prov.odometry_source)});
  }
}

void write_links_csv(std::ostream& out, const ExperienceMap& map, const RunProvenance& prov) {
  write_csv_row(out, {"from", "to", "d_m", "heading_rad", "facing_rad", "dt_s", "odometry_source"});
  for (const ExperienceLink& l : map.links())
    write_csv_row(out, {num(l.from), num(l.to), num(l.d_m), num(l.heading_rad), num(l.facing_rad), num(l.dt_s),
                        csv_field(prov.odometry_source)});
}

void write_trajectories_csv(std::ostream& out, const RatSlam& slam, const std::vector<std::optional<Point2>>& truth,
                            const RunProvenance& prov) {
  write_csv_row(out, {"step", "t_s", "odometry_x_m", "odometry_y_m", "odometry_th_rad", "ratslam_x_m", "ratslam_y_m",
                      "ratslam_th_rad", "online_x_m", "online_y_m", "truth_x_m", "truth_y_m", "odometry_source"});
  const std::vector<Pose2> fin = slam.final_trajectory();
  const auto& tr = slam.trace();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const bool t = k < truth.size() && truth[k];
    write_csv_row(out, {num(k), num(tr[k].t_s), num(tr[k].odometry.x), num(tr[k].odometry.y), num(tr[k].odometry.th),
                        num(fin[k].x), num(fin[k].y), num(fin[k].th), num(tr[k].ratslam.x), num(tr[k].ratslam.y),
                        t ? num(truth[k]->x) : "", t ? num(truth[k]->y) : "", csv_field(prov.odometry_source)});
  }
}

void write_matches_csv(std::ostream& out, const RatSlam& slam, const FalseMatchMarks& marks, const RunProvenance& prov) {
  write_csv_row(out, {"step", "t_s", "template_id", "template_created", "view_weight", "template_false", "injected",
                      "experience_id", "action", "experience_false", "pc_x", "pc_y", "pc_th", "odometry_source"});
  const auto& tr = slam.trace();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const RatSlamStep& s = tr[k];
    const bool tf = k < marks.template_false.size() && marks.template_false[k];
    const bool ef = k < marks.experience_false.size() && marks.experience_false[k];
    write_csv_row(out, {num(k), num(s.t_s), opt(s.template_id), s.template_created ? "1" : "0",
                        s.template_id ? num(s.view_weight) : "", tf ? "1" : "0", s.injected ? "1" : "0",
                        opt(s.experience_id), std::string(experience_action_key(s.action)), ef ? "1" : "0",
                        num(s.pose_cells.x), num(s.pose_cells.y), num(s.pose_cells.th), csv_field(prov.odometry_source)});
  }
}

void write_report_json(JsonWriter& w, const RatSlamReport& r, const RunProvenance& prov, double iterations_per_s) {
  w.begin_object();
  w.key("input").value(prov.input);
  w.key("odometry").value(prov.odometry_source);
  w.key("odometry_note").value(prov.odometry_note);
  w.key("truth_noise").value(prov.odometry_source == "truth-noise");
  w.key("view").value(prov.view);
  w.key("steps").value(r.steps);
  w.key("templates").value(r.templates);
  w.key("experiences").value(r.experiences);
  w.key("links").value(r.links);
  w.key("loop_closures").value(r.loop_closures);
  w.key("revisits").value(r.revisits);
  w.key("template_matches").value(r.template_matches);
  w.key("false_template_matches").value(r.false_template_matches);
  w.key("false_match_pct").value(r.false_match_pct);
  w.key("false_experience_pct").value(r.false_experience_pct);
  w.key("ate_odometry_m").value(r.ate_odometry_m);
  w.key("ate_ratslam_m").value(r.ate_ratslam_m);
  w.key("ate_ratslam_online_m").value(r.ate_ratslam_online_m);
  w.key("injections").value(r.injections);
  w.key("fast_steps").value(r.fast_steps);
  w.key("recoveries").value(r.recoveries);
  w.key("iterations_per_s").value(iterations_per_s);
  w.end_object();
}

std::vector<std::filesystem::path> export_ratslam_run(const std::filesystem::path& dir, const RatSlam& slam,
                                                      const std::vector<std::optional<Point2>>& truth,
                                                      const RunProvenance& prov, double iterations_per_s) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(IoError::Kind::Write, display_path(dir) + ": cannot create the folder: " + ec.message());
  std::vector<std::filesystem::path> written;
  auto put = [&](const char* name, const std::function<void(std::ostream&)>& f) {
    const std::filesystem::path p = dir / name;
    write_file_atomically(p, f);
    written.push_back(p);
  };
  const FalseMatchMarks marks = false_matches(slam, truth);
  const RatSlamReport report = make_report(slam, truth);
  put("experience_map.json", [&](std::ostream& o) {
    JsonWriter w(1);
    write_experience_map_json(w, slam.experience_map(), prov);
    o << w.str() << "\n";
  });
  put("experiences.csv", [&](std::ostream& o) { write_experiences_csv(o, slam.experience_map(), prov); });
  put("links.csv", [&](std::ostream& o) { write_links_csv(o, slam.experience_map(), prov); });
  put("trajectories.csv", [&](std::ostream& o) { write_trajectories_csv(o, slam, truth, prov); });
  put("matches.csv", [&](std::ostream& o) { write_matches_csv(o, slam, marks, prov); });
  put("params.json", [&](std::ostream& o) {
    // Loadable with --params as it is: params_from_json skips the "provenance" section.
    JsonWriter w(2);
    w.begin_object();
    write_param_sections(w, slam.params());
    w.key("provenance").begin_object();
    w.key("input").value(prov.input);
    w.key("odometry_source").value(prov.odometry_source);
    w.key("odometry_note").value(prov.odometry_note);
    w.key("view").value(prov.view);
    w.end_object();
    w.end_object();
    o << w.str() << "\n";
  });
  put("summary.json", [&](std::ostream& o) {
    JsonWriter w(2);
    write_report_json(w, report, prov, iterations_per_s);
    o << w.str() << "\n";
  });
  return written;
}

}  // namespace lodestone
