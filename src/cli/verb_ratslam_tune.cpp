// `ratslam-tune WALK WALK [WALK...]`: the paper's tuning protocol, a parameter grid run over walks
// with ground truth, chosen on all walks but one and checked on that one, each walk in turn.
#include <cstdio>
#include <iostream>

#include "cli_inputs.h"
#include "io/file_access.h"
#include "io/json_writer.h"
#include "ratslam/ratslam_tuning.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  RatSlamParams base;
  if (const auto file = args.get("params")) base = params_from_json(read_text_file(*file), *file);
  const std::vector<GridAxis> grid =
      args.get("grid") ? parse_grid_json(read_text_file(*args.get("grid")), *args.get("grid")) : default_grid();
  const double seeds_d = args.number("seeds", 3);
  if (seeds_d < 1 || seeds_d > 100 || seeds_d != static_cast<int>(seeds_d)) throw UsageError("--seeds must be 1..100");
  const int seeds = static_cast<int>(seeds_d);
  const std::string source_key = args.get_or("odometry", "truth-noise");
  const auto source = odometry_source_from_key(source_key);
  if (!source || *source == OdometrySource::Columns) throw UsageError("--odometry must be truth-noise or pdr");

  std::vector<Walk> walks;
  for (const auto& path : args.positionals()) {
    std::vector<Walk> w = load_walks(path, args.get("columns"));
    for (auto& x : w) walks.push_back(std::move(x));
  }
  if (walks.size() < 2) throw UsageError("ratslam-tune needs at least two walks");
  std::vector<TuningWalk> tw;
  for (const auto& w : walks) tw.push_back({w.name, &w});
  const OdometryFactory factory = [&](const Walk& w, const RatSlamParams& p, std::uint64_t seed) {
    OdometryParams o = p.odometry;
    o.seed = seed;
    return *source == OdometrySource::TruthNoise ? truth_noise_odometry(w, o) : pdr_odometry(w, o);
  };
  const TuningResult r = tune_ratslam(base, grid, tw, factory, *source == OdometrySource::TruthNoise ? seeds : 1);

  if (const auto out = args.get("output"))
    write_file_atomically(*out, [&](std::ostream& o) { o << params_to_json(r.candidates[r.chosen]); });
  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("odometry").value(odometry_source_key(*source));
    w.key("seeds").value(seeds);
    w.key("walks").begin_array();
    for (const auto& x : tw) w.value(x.name);
    w.end_array();
    w.key("candidates").begin_array();
    for (std::size_t c = 0; c < r.candidates.size(); ++c) {
      w.begin_object();
      w.key("label").value(r.labels[c]);
      w.key("score").begin_array();
      for (double s : r.score[c]) w.value(s);
      w.end_array();
      w.key("ate_ratslam_m").begin_array();
      for (double s : r.ate_ratslam_m[c]) w.value(s);
      w.end_array();
      w.key("ate_odometry_m").begin_array();
      for (double s : r.ate_odometry_m[c]) w.value(s);
      w.end_array();
      w.end_object();
    }
    w.end_array();
    w.key("folds").begin_array();
    for (const auto& f : r.folds) {
      w.begin_object();
      w.key("held_out").value(tw[f.held_out].name);
      w.key("chosen").value(r.labels[f.chosen]);
      w.key("train_score").value(f.train_score);
      w.key("check_score").value(f.check_score);
      w.end_object();
    }
    w.end_array();
    w.key("chosen").value(r.labels[r.chosen]);
    w.key("cross_validated_score").value(r.cross_validated_score);
    w.key("params");
    write_params(w, r.candidates[r.chosen]);
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("ratslam-tune: %zu candidates x %zu walks x %d seed(s), odometry %s\n", r.candidates.size(), tw.size(),
              seeds, std::string(odometry_source_key(*source)).c_str());
  std::printf("score = ATE(RatSLAM) / ATE(odometry), mean over seeds; below 1 is better than odometry\n\n");
  std::printf("%-64s", "candidate");
  for (const auto& x : tw) std::printf(" %9s", x.name.c_str());
  std::printf("\n");
  for (std::size_t c = 0; c < r.candidates.size(); ++c) {
    std::printf("%-64s", r.labels[c].c_str());
    for (double s : r.score[c]) std::printf(" %9.3f", s);
    std::printf("%s\n", c == r.chosen ? "  <- chosen" : "");
  }
  std::printf("\n");
  for (const auto& f : r.folds)
    std::printf("check on %-10s chosen on the others: %-44s train %.3f  check %.3f\n", tw[f.held_out].name.c_str(),
                r.labels[f.chosen].c_str(), f.train_score, f.check_score);
  std::printf("cross-validated score %.3f; chosen on all walks: %s\n", r.cross_validated_score, r.labels[r.chosen].c_str());
  return 0;
}

Verb tune_verb() {
  VerbSpec s;
  s.name = "ratslam-tune";
  s.synopsis = "WALK WALK [WALK...] [options]";
  s.summary = "Tune RatSLAM as the paper did: a parameter grid, train on all walks but one, check on it.";
  s.options = {
      {"grid", "FILE", "JSON {\"section.key\": [values], ...}; default: view x sequence length x cell size"},
      {"params", "FILE", "base parameters the grid is applied to (default: the paper's Table XII)"},
      {"seeds", "N", "truth-noise odometry realisations averaged per walk (default 3)"},
      {"odometry", "SOURCE", "truth-noise (default) or pdr"},
      {"columns", "MAP", "column map for walk CSVs"},
      {"output", "FILE", "write the chosen parameters as a params JSON (-o)"},
      {"json", "", "print one JSON object"},
  };
  s.min_positionals = 1;  // a project may hold several walks
  s.max_positionals = -1;
  return {s, run, 81};
}

const bool registered = register_verb(tune_verb());

}  // namespace

}  // namespace lodestone::cli
