// Inputs of the GP-map verbs, shared so map-test and changes read the same database the same way.
#include "cli_map_inputs.h"

#include <filesystem>
#include <fstream>

#include "cli_inputs.h"
#include "io/csv_reader.h"

namespace lodestone::cli {

namespace fs = std::filesystem;

Component map_component(const std::string& key) {
  if (key == "F" || key == "f") return Component::F;
  if (key == "H" || key == "h") return Component::H;
  if (key == "Z" || key == "v" || key == "V") return Component::V;
  if (const auto c = component_from_key(key)) return *c;
  throw UsageError("--component must be F, H or Z (or a component key: x, y, z, f, hp, v, h)");
}

std::string map_component_name(Component c) {
  return c == Component::V ? "Z" : std::string(component_name(c));
}

std::pair<double, double> span_option(const Args& args, const std::string& name) {
  const auto v = args.get(name);
  if (!v) return {0.0, 1.0};
  const auto ab = number_pair(*v);
  if (!ab || !(ab->first >= 0 && ab->first < ab->second && ab->second <= 1))
    throw UsageError("--" + name + " expects A:B with 0 <= A < B <= 1, e.g. 0:0.5");
  return *ab;
}

std::vector<size_t> span_indices(const Walk& w, std::pair<double, double> span) {
  std::vector<size_t> out;
  const double t0 = w.samples.empty() ? 0 : w.samples.front().t, dur = w.duration();
  for (size_t i = 0; i < w.samples.size(); ++i) {
    const double f = dur > 0 ? (w.samples[i].t - t0) / dur : 0;
    if (f < span.first || (span.second >= 1 ? f > 1 : f >= span.second)) continue;
    out.push_back(i);
  }
  return out;
}

Walk walk_span(const Walk& w, std::pair<double, double> span) {
  if (span.first <= 0 && span.second >= 1) return w;
  Walk out = w;
  out.samples.clear();
  out.poses.clear();
  out.rooms.clear();
  for (size_t i : span_indices(w, span)) {
    out.samples.push_back(w.samples[i]);
    if (!w.poses.empty()) out.poses.push_back(w.poses[i]);
    if (!w.rooms.empty()) out.rooms.push_back(w.rooms[i]);
  }
  return out;
}

bool is_project(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".lodestone") return true;
  if (ext != ".csv") return false;
  std::ifstream f(path);
  std::string header;
  std::getline(f, header);
  const CsvTable t = parse_csv(header, path);
  return t.has_column("site") || t.has_column("n");
}

GpInput database_input(const Args& args, Component c, std::pair<double, double> db_span) {
  GpInput in;
  in.component = c;
  in.groups = 0;
  for (const auto& path : args.positionals()) {
    GpInput part;
    if (is_project(path)) {
      const Project p = load_input_project(path);
      part = gp_input_from_fingerprints(select_site(p, args.get("site")).fingerprints, c);
    } else {
      std::vector<Walk> walks;
      for (const auto& w : load_walks(path, args.get("columns"))) walks.push_back(walk_span(w, db_span));
      part = gp_input_from_walks(walks, c);
    }
    for (auto o : part.obs) {
      o.group += in.groups;
      in.obs.push_back(o);
    }
    in.groups += std::max(1, part.groups);
    in.reading_sd_ut = std::max(in.reading_sd_ut, part.reading_sd_ut);
  }
  validate_gp_input(in);
  return in;
}

void write_hyper_json(JsonWriter& w, const GpHyper& h) {
  w.begin_object();
  w.key("kernel").value(gp_kernel_key(h.kernel));
  w.key("mean_ut").value(h.mean_ut);
  w.key("signal_sd_ut").value(h.signal_sd_ut);
  w.key("length_scale_m").value(h.length_scale_m);
  w.key("noise_sd_ut").value(h.noise_sd_ut);
  w.key("calibration_sd_ut").value(h.calibration_sd_ut);
  w.key("reading_sd_ut").value(h.reading_sd_ut);
  w.key("position_sd_m").value(h.position_sd_m);
  w.end_object();
}

}  // namespace lodestone::cli
