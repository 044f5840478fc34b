// Writing a RatSLAM run: the experience map (nodes, links) as JSON and CSV, the trajectories, the
// template and experience ids over time (the paper's Figure 18) with false matches, the summary.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "ratslam/ratslam.h"

namespace lodestone {

class JsonWriter;

// Where the odometry came from, written into every output so that simulated odometry
// ("truth-noise") can never pass for measured odometry.
struct RunProvenance {
  std::string input;            // walk name or stream file
  std::string odometry_source;  // "columns", "pdr", "truth-noise", "stream"
  std::string odometry_note;
  std::string view;             // local view name
};

std::string_view experience_action_key(ExperienceAction a);  // "none", "create_node", "create_edge", "set_node"

// {"odometry_source":..,"experiences":[{"id","x_m","y_m","th_rad","template_id","pc_x","pc_y","pc_th","t_s","step"}],
//  "links":[{"from","to","d_m","heading_rad","facing_rad","dt_s"}],"current":id|null}
void write_experience_map_json(JsonWriter& w, const ExperienceMap& map, const RunProvenance& prov);
void write_experiences_csv(std::ostream& out, const ExperienceMap& map, const RunProvenance& prov);
void write_links_csv(std::ostream& out, const ExperienceMap& map, const RunProvenance& prov);
// step,t_s,odometry_x_m,odometry_y_m,odometry_th_rad,ratslam_x_m,ratslam_y_m,ratslam_th_rad (final map),
// online_x_m,online_y_m,truth_x_m,truth_y_m,odometry_source (truth empty when unknown).
void write_trajectories_csv(std::ostream& out, const RatSlam& slam, const std::vector<std::optional<Point2>>& truth,
                            const RunProvenance& prov);
// step,t_s,template_id,template_created,view_weight,template_false,injected,experience_id,action,
// experience_false,pc_x,pc_y,pc_th,odometry_source: the two matching diagrams of Figure 18.
void write_matches_csv(std::ostream& out, const RatSlam& slam, const FalseMatchMarks& marks, const RunProvenance& prov);

// The summary object: templates, experiences, links, loop_closures, false_match_pct,
// ate_odometry_m, ate_ratslam_m, iterations_per_s, and the other counts and provenance.
void write_report_json(JsonWriter& w, const RatSlamReport& r, const RunProvenance& prov, double iterations_per_s);

// Writes experience_map.json, experiences.csv, links.csv, trajectories.csv, matches.csv,
// params.json and summary.json into `dir` (created if missing; each file replaced atomically).
// Returns the paths written. IoError Write on failure.
std::vector<std::filesystem::path> export_ratslam_run(const std::filesystem::path& dir, const RatSlam& slam,
                                                      const std::vector<std::optional<Point2>>& truth,
                                                      const RunProvenance& prov, double iterations_per_s);

}  // namespace lodestone
