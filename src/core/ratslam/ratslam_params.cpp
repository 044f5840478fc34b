// Validation and JSON save/load of the RatSLAM parameters. One field list per struct drives both
// the writer and the reader, so a new parameter cannot be saved without also being loadable.
#include "ratslam/ratslam_params.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/io_error.h"
#include "io/json_reader.h"
#include "io/json_writer.h"

namespace lodestone {

std::string_view view_components_key(ViewComponents c) {
  switch (c) {
    case ViewComponents::SensorXyz: return "xyz";
    case ViewComponents::TiltHz: return "hz";
    case ViewComponents::TiltFhz: return "fhz";
    case ViewComponents::F: return "f";
  }
  return "xyz";
}

std::optional<ViewComponents> view_components_from_key(std::string_view key) {
  for (auto c : {ViewComponents::SensorXyz, ViewComponents::TiltHz, ViewComponents::TiltFhz, ViewComponents::F})
    if (view_components_key(c) == key) return c;
  return std::nullopt;
}

int view_components_size(ViewComponents c) {
  switch (c) {
    case ViewComponents::SensorXyz: return 3;
    case ViewComponents::TiltHz: return 2;
    case ViewComponents::TiltFhz: return 3;
    case ViewComponents::F: return 1;
  }
  return 3;
}

namespace {

// The field lists. `f(name, field)` is called for every parameter in file order.
template <class P, class F> void pose_cell_fields(P& p, F&& f) {
  f("dim_xy", p.dim_xy);
  f("dim_th", p.dim_th);
  f("cell_size_m", p.cell_size_m);
  f("exc_dim", p.exc_dim);
  f("exc_sd", p.exc_sd);
  f("inh_dim", p.inh_dim);
  f("inh_sd", p.inh_sd);
  f("global_inhib", p.global_inhib);
  f("cells_to_avg", p.cells_to_avg);
  f("vt_inject_energy", p.vt_inject_energy);
  f("vt_active_decay", p.vt_active_decay);
  f("vt_restore", p.vt_restore);
  f("vt_decay_ceiling", p.vt_decay_ceiling);
  f("vt_decay_gain", p.vt_decay_gain);
  f("vt_inject_min_age", p.vt_inject_min_age);
}
template <class P, class F> void local_view_fields(P& p, F&& f) {
  f("components", p.components);
  f("sigma_ut", p.sigma_ut);
  f("match_threshold", p.match_threshold);
  f("recency_samples", p.recency_samples);
  f("sequence_length", p.sequence_length);
  f("sequence_spacing_m", p.sequence_spacing_m);
}
template <class P, class F> void experience_map_fields(P& p, F&& f) {
  f("delta_pc_threshold", p.delta_pc_threshold);
  f("correction", p.correction);
  f("loops", p.loops);
  f("initial_heading_deg", p.initial_heading_deg);
}
template <class P, class F> void odometry_fields(P& p, F&& f) {
  f("pos_noise_var_m2", p.pos_noise_var_m2);
  f("heading_noise_var_rad2", p.heading_noise_var_rad2);
  f("heading_bias_rad_s", p.heading_bias_rad_s);
  f("seed", p.seed);
  f("step_length_m", p.step_length_m);
  f("step_accel_threshold", p.step_accel_threshold);
  f("step_min_interval_s", p.step_min_interval_s);
}

struct Writer {
  JsonWriter& w;
  void operator()(const char* name, const int& v) const { w.key(name).value(v); }
  void operator()(const char* name, const double& v) const { w.key(name).value(v); }
  void operator()(const char* name, const std::uint64_t& v) const { w.key(name).value(v); }
  void operator()(const char* name, const ViewComponents& v) const { w.key(name).value(view_components_key(v)); }
};

[[noreturn]] void bad(std::string_view source, const std::string& what) {
  throw IoError(IoError::Kind::BadFormat, std::string(source) + ": " + what);
}

// Reads the members of one section object into a struct through its field list.
struct Reader {
  const JsonValue::Object& members;
  std::string_view source;
  std::string section;

  const JsonValue* find(const char* name) const {
    for (const auto& m : members)
      if (m.key == name) return &m.value;
    return nullptr;
  }
  double number(const char* name, const JsonValue& v) const {
    const auto n = v.number();
    if (!n || !std::isfinite(*n)) bad(source, section + "." + name + " must be a number");
    return *n;
  }
  void operator()(const char* name, int& field) const {
    if (const JsonValue* v = find(name)) {
      const double n = number(name, *v);
      if (n != std::floor(n) || std::abs(n) > std::numeric_limits<int>::max())
        bad(source, section + "." + name + " must be an integer");
      field = static_cast<int>(n);
    }
  }
  void operator()(const char* name, double& field) const {
    if (const JsonValue* v = find(name)) field = number(name, *v);
  }
  void operator()(const char* name, std::uint64_t& field) const {
    if (const JsonValue* v = find(name)) {
      const double n = number(name, *v);
      // Seeds above 2^53 do not survive a JSON number; refuse them instead of rounding.
      if (n < 0 || n != std::floor(n) || n > 9007199254740992.0)
        bad(source, section + "." + name + " must be an integer in [0, 2^53]");
      field = static_cast<std::uint64_t>(n);
    }
  }
  void operator()(const char* name, ViewComponents& field) const {
    if (const JsonValue* v = find(name)) {
      const std::string* s = v->string();
      const auto c = s ? view_components_from_key(*s) : std::nullopt;
      if (!c) bad(source, section + "." + name + " must be one of \"xyz\", \"hz\", \"fhz\", \"f\"");
      field = *c;
    }
  }
};

// Every key of a section must be a known field.
template <class P, class Fields> void check_keys(const JsonValue::Object& members, P& p, Fields fields,
                                                 std::string_view source, const std::string& section) {
  for (const auto& m : members) {
    bool known = false;
    fields(p, [&](const char* name, auto&) { known = known || m.key == name; });
    if (!known) bad(source, "unknown parameter " + section + "." + m.key);
  }
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RatSLAM parameter " + what);
}

}  // namespace

void validate(const RatSlamParams& params) {
  const auto& pc = params.pose_cells;
  require(pc.dim_xy >= 1 && pc.dim_xy <= 1024, "pose_cells.dim_xy must be in [1, 1024]");
  require(pc.dim_th >= 1 && pc.dim_th <= 1024, "pose_cells.dim_th must be in [1, 1024]");
  require(std::isfinite(pc.cell_size_m) && pc.cell_size_m > 0, "pose_cells.cell_size_m must be > 0");
  require(pc.exc_dim >= 1 && pc.exc_dim % 2 == 1 && pc.exc_dim <= 31, "pose_cells.exc_dim must be odd, 1..31");
  require(pc.inh_dim >= 1 && pc.inh_dim % 2 == 1 && pc.inh_dim <= 31, "pose_cells.inh_dim must be odd, 1..31");
  require(pc.exc_sd > 0 && pc.inh_sd > 0, "pose_cells.exc_sd and inh_sd must be > 0");
  require(pc.global_inhib >= 0 && pc.global_inhib < 1, "pose_cells.global_inhib must be in [0, 1)");
  require(pc.cells_to_avg >= 0, "pose_cells.cells_to_avg must be >= 0");
  require(pc.vt_inject_energy >= 0, "pose_cells.vt_inject_energy must be >= 0");
  require(pc.vt_active_decay >= 0 && pc.vt_restore >= 0, "pose_cells.vt_active_decay and vt_restore must be >= 0");
  require(pc.vt_decay_ceiling > 0, "pose_cells.vt_decay_ceiling must be > 0");
  require(pc.vt_inject_min_age >= 0, "pose_cells.vt_inject_min_age must be >= 0");
  const auto& lv = params.local_view;
  require(lv.sigma_ut > 0, "local_view.sigma_ut must be > 0");
  require(lv.match_threshold > 0 && lv.match_threshold <= 1, "local_view.match_threshold must be in (0, 1]");
  require(lv.recency_samples >= 0, "local_view.recency_samples must be >= 0");
  require(lv.sequence_length >= 1 && lv.sequence_length <= 256, "local_view.sequence_length must be in [1, 256]");
  require(lv.sequence_spacing_m > 0, "local_view.sequence_spacing_m must be > 0");
  const auto& em = params.experience_map;
  require(em.delta_pc_threshold > 0, "experience_map.delta_pc_threshold must be > 0");
  require(em.correction >= 0 && em.correction <= 1, "experience_map.correction must be in [0, 1]");
  require(em.loops >= 0, "experience_map.loops must be >= 0");
  const auto& od = params.odometry;
  require(od.pos_noise_var_m2 >= 0 && od.heading_noise_var_rad2 >= 0, "odometry noise variances must be >= 0");
  require(od.step_length_m > 0 && od.step_min_interval_s >= 0 && od.step_accel_threshold > 0,
          "odometry step parameters must be positive");
}

void write_params(JsonWriter& w, const RatSlamParams& params) {
  w.begin_object();
  write_param_sections(w, params);
  w.end_object();
}

void write_param_sections(JsonWriter& w, const RatSlamParams& params) {
  RatSlamParams p = params;  // the field lists take non-const references
  const Writer out{w};
  w.key("pose_cells").begin_object();
  pose_cell_fields(p.pose_cells, out);
  w.end_object();
  w.key("local_view").begin_object();
  local_view_fields(p.local_view, out);
  w.end_object();
  w.key("experience_map").begin_object();
  experience_map_fields(p.experience_map, out);
  w.end_object();
  w.key("odometry").begin_object();
  odometry_fields(p.odometry, out);
  w.end_object();
}

std::string params_to_json(const RatSlamParams& params, int indent) {
  JsonWriter w(indent);
  write_params(w, params);
  return w.str() + "\n";
}

RatSlamParams params_from_json(const JsonValue& doc, std::string_view source, const RatSlamParams& base) {
  RatSlamParams p = base;
  const JsonValue::Object* root = doc.object();
  if (!root) bad(source, "RatSLAM parameters must be a JSON object");
  for (const auto& section : *root) {
    if (section.key == "provenance") continue;
    const JsonValue::Object* members = section.value.object();
    if (!members) bad(source, "section " + section.key + " must be an object");
    const Reader r{*members, source, section.key};
    if (section.key == "pose_cells") {
      check_keys(*members, p.pose_cells, [](auto& s, auto&& f) { pose_cell_fields(s, f); }, source, section.key);
      pose_cell_fields(p.pose_cells, r);
    } else if (section.key == "local_view") {
      check_keys(*members, p.local_view, [](auto& s, auto&& f) { local_view_fields(s, f); }, source, section.key);
      local_view_fields(p.local_view, r);
    } else if (section.key == "experience_map") {
      check_keys(*members, p.experience_map, [](auto& s, auto&& f) { experience_map_fields(s, f); }, source,
                 section.key);
      experience_map_fields(p.experience_map, r);
    } else if (section.key == "odometry") {
      check_keys(*members, p.odometry, [](auto& s, auto&& f) { odometry_fields(s, f); }, source, section.key);
      odometry_fields(p.odometry, r);
    } else {
      bad(source, "unknown section " + section.key + " (known: pose_cells, local_view, experience_map, odometry)");
    }
  }
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    bad(source, e.what());
  }
  return p;
}

RatSlamParams params_from_json(std::string_view text, std::string_view source) {
  return params_from_json(parse_json(text, source), source);
}

}  // namespace lodestone
