// Grid expansion through the params JSON loader (so grid values are validated exactly like a
// params file), runs over walks and seeds, and the leave-one-walk-out choice.
#include "ratslam/ratslam_tuning.h"

#include <limits>
#include <stdexcept>

#include "io/io_error.h"
#include "io/json_writer.h"

namespace lodestone {

namespace {

std::string value_text(const JsonValue& v) {
  if (const auto n = v.number()) return json_number(*n);
  if (const std::string* s = v.string()) return *s;
  if (const auto b = v.boolean()) return *b ? "true" : "false";
  return "null";
}

}  // namespace

std::vector<GridAxis> parse_grid_json(std::string_view text, std::string_view source) {
  const JsonValue doc = parse_json(text, source);
  const JsonValue::Object* root = doc.object();
  auto bad = [&](const std::string& what) { throw IoError(IoError::Kind::BadFormat, std::string(source) + ": " + what); };
  if (!root) bad("a parameter grid must be an object of \"section.key\": [values]");
  std::vector<GridAxis> grid;
  for (const auto& m : *root) {
    const size_t dot = m.key.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == m.key.size()) bad("grid key '" + m.key + "' is not section.key");
    const JsonValue::Array* values = m.value.array();
    if (!values || values->empty()) bad("grid key '" + m.key + "' needs a non-empty list of values");
    grid.push_back({m.key, *values});
  }
  // Validate every value now rather than halfway through a long run.
  expand_grid(RatSlamParams{}, grid);
  return grid;
}

std::vector<GridAxis> default_grid() {
  auto nums = [](std::initializer_list<double> v) {
    std::vector<JsonValue> out;
    for (double d : v) out.emplace_back(d);
    return out;
  };
  std::vector<JsonValue> views;
  for (const char* c : {"xyz", "hz", "fhz"}) views.emplace_back(std::string(c));
  return {{"local_view.components", views},
          {"local_view.sequence_length", nums({1, 4, 8})},
          {"pose_cells.cell_size_m", nums({0.25, 0.5, 1.0})}};
}

std::vector<RatSlamParams> expand_grid(const RatSlamParams& base, const std::vector<GridAxis>& grid,
                                       std::vector<std::string>* labels) {
  std::vector<RatSlamParams> out;
  std::vector<std::size_t> idx(grid.size(), 0);
  for (;;) {
    RatSlamParams p = base;
    std::string label;
    for (std::size_t a = 0; a < grid.size(); ++a) {
      const std::string& key = grid[a].key;
      const size_t dot = key.find('.');
      const JsonValue& v = grid[a].values[idx[a]];
      JsonValue doc(JsonValue::Object{
          {key.substr(0, dot), JsonValue(JsonValue::Object{{key.substr(dot + 1), v}})}});
      p = params_from_json(doc, "grid " + key + "=" + value_text(v), p);
      label += (label.empty() ? "" : " ") + key.substr(dot + 1) + "=" + value_text(v);
    }
    out.push_back(p);
    if (labels) labels->push_back(label.empty() ? "base" : label);
    // Odometer-style increment, last axis fastest.
    std::size_t a = grid.size();
    while (a > 0) {
      --a;
      if (++idx[a] < grid[a].values.size()) break;
      idx[a] = 0;
      if (a == 0) return out;
    }
    if (grid.empty()) return out;
  }
}

TuningResult tune_ratslam(const RatSlamParams& base, const std::vector<GridAxis>& grid,
                          const std::vector<TuningWalk>& walks, const OdometryFactory& odometry, int seeds) {
  if (walks.size() < 2) throw std::invalid_argument("tuning needs at least two walks (train on n-1, check on 1)");
  if (seeds < 1) throw std::invalid_argument("tuning needs at least one seed");
  TuningResult r;
  r.candidates = expand_grid(base, grid, &r.labels);
  const std::size_t nc = r.candidates.size(), nw = walks.size();
  r.score.assign(nc, std::vector<double>(nw, 0.0));
  r.ate_ratslam_m = r.ate_odometry_m = r.score;
  for (std::size_t w = 0; w < nw; ++w) {
    const Walk& walk = *walks[w].walk;
    std::vector<double> t;
    std::vector<std::optional<Point2>> truth;
    for (std::size_t i = 0; i < walk.samples.size(); ++i) {
      t.push_back(walk.samples[i].t);
      truth.push_back(walk.position_of_sample(i));
    }
    for (std::size_t c = 0; c < nc; ++c)
      for (int s = 1; s <= seeds; ++s) {
        const Odometry odo = odometry(walk, r.candidates[c], static_cast<std::uint64_t>(s));
        RatSlam slam(r.candidates[c], make_magnetic_local_view(r.candidates[c].local_view));
        run_ratslam(slam, t, odo.steps, &walk.samples);
        const RatSlamReport rep = make_report(slam, truth);
        if (!rep.has_truth) throw std::invalid_argument("tuning walk '" + walks[w].name + "' has no ground truth for every sample");
        r.ate_ratslam_m[c][w] += rep.ate_ratslam_m / seeds;
        r.ate_odometry_m[c][w] += rep.ate_odometry_m / seeds;
        r.score[c][w] += (rep.ate_odometry_m > 0 ? rep.ate_ratslam_m / rep.ate_odometry_m : 1.0) / seeds;
      }
  }
  auto mean_without = [&](std::size_t c, std::size_t skip) {
    double s = 0;
    for (std::size_t w = 0; w < nw; ++w)
      if (w != skip) s += r.score[c][w];
    return s / double(skip < nw ? nw - 1 : nw);
  };
  for (std::size_t h = 0; h < nw; ++h) {
    TuningResult::Fold f;
    f.held_out = h;
    f.train_score = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < nc; ++c) {
      const double m = mean_without(c, h);
      if (m < f.train_score) {
        f.train_score = m;
        f.chosen = c;
      }
    }
    f.check_score = r.score[f.chosen][h];
    r.cross_validated_score += f.check_score / double(nw);
    r.folds.push_back(f);
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < nc; ++c) {
    const double m = mean_without(c, nw);
    if (m < best) {
      best = m;
      r.chosen = c;
    }
  }
  return r;
}

}  // namespace lodestone
