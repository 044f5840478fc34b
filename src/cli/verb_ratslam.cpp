// `ratslam WALK` / `ratslam --stream FILE`: geomagnetic RatSLAM over a recorded walk or a stream of
// odometry and template ids; prints counts and trajectory errors, -o writes the map and diagrams.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_inputs.h"
#include "cli_odometry.h"
#include "io/file_access.h"
#include "io/json_writer.h"
#include "ratslam/magnetic_local_view.h"
#include "ratslam/ratslam.h"
#include "ratslam/ratslam_export.h"
#include "ratslam/ratslam_stream.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

// --params FILE, then the command-line overrides of the most used settings.
RatSlamParams ratslam_params(const Args& args) {
  RatSlamParams p;
  if (const auto file = args.get("params")) p = params_from_json(read_text_file(*file), *file);
  if (const auto v = args.get("view")) {
    const auto c = view_components_from_key(*v);
    if (!c) throw UsageError("--view must be xyz, hz, fhz or f");
    p.local_view.components = *c;
  }
  p.local_view.sequence_length = static_cast<int>(args.number("sequence", p.local_view.sequence_length));
  p.local_view.sequence_spacing_m = args.number("spacing", p.local_view.sequence_spacing_m);
  p.pose_cells.cell_size_m = args.number("cell-size", p.pose_cells.cell_size_m);
  if (const auto s = args.get("seed")) {
    const double n = args.number("seed", 0);
    if (n < 0 || n != std::floor(n) || n > 9007199254740992.0) throw UsageError("--seed must be a non-negative integer");
    p.odometry.seed = static_cast<std::uint64_t>(n);
  }
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return p;
}

struct Prepared {
  std::vector<double> t;
  Odometry odometry;
  const std::vector<RawSample>* samples = nullptr;
  std::unique_ptr<LocalView> view;
  std::vector<std::optional<Point2>> truth;
  RunProvenance prov;
};

int run(const Args& args) {
  const RatSlamParams params = ratslam_params(args);
  const auto stream_path = args.get("stream");
  if (stream_path && !args.positionals().empty()) throw UsageError("give either WALK or --stream FILE, not both");
  if (!stream_path && args.positionals().empty()) throw UsageError("missing WALK (or --stream FILE)");

  Prepared in;
  Walk walk;
  RatSlamStream stream;
  if (stream_path) {
    if (args.get("odometry")) throw UsageError("--odometry does not apply to --stream (the stream holds v, w)");
    stream = read_ratslam_stream(*stream_path);
    in.t = stream.t;
    in.odometry = stream.odometry;
    in.view = std::make_unique<TemplateStreamLocalView>(stream.views);
    in.prov = {*stream_path, "stream", stream.odometry.note, "stream"};
  } else {
    const std::string& path = args.positionals().front();
    std::vector<Walk> walks = load_walks(path, args.get("columns"), args.get("walk-name"));
    if (walks.size() > 1) {
      std::string names;
      for (const auto& w : walks) names += (names.empty() ? "" : ", ") + w.name;
      throw UsageError(path + " holds " + std::to_string(walks.size()) + " walks; pick one with --walk-name (" + names + ")");
    }
    walk = std::move(walks.front());
    // Default: measured odometry when the walk CSV has v, w columns, else simulated (and labelled).
    const std::string fallback(odometry_source_key(default_odometry_source(path, OdometrySource::TruthNoise)));
    const std::string source_key = args.get_or("odometry", fallback);
    const auto source = odometry_source_from_key(source_key);
    if (!source) throw UsageError("--odometry must be columns, pdr or truth-noise");
    if (*source == OdometrySource::Columns && !(path.size() >= 4 && path.substr(path.size() - 4) == ".csv"))
      throw UsageError("--odometry columns reads v, w from a walk CSV");
    in.odometry = walk_odometry(path, walk, *source, params.odometry);
    for (const auto& s : walk.samples) in.t.push_back(s.t);
    in.samples = &walk.samples;
    for (size_t i = 0; i < walk.samples.size(); ++i) in.truth.push_back(walk.position_of_sample(i));
    const ViewComponents vc = params.local_view.components;
    if (vc == ViewComponents::TiltHz || vc == ViewComponents::TiltFhz) {
      // Samples without gravity give no view that step; a walk that mostly lacks it is an error.
      std::size_t with_up = 0;
      for (const auto& smp : walk.samples) with_up += smp.up_in_sensor() ? 1 : 0;
      if (2 * with_up < walk.samples.size())
        throw std::invalid_argument("--view " + std::string(view_components_key(vc)) +
                                    " needs gravity (an orientation or an accelerometer); " + walk.name + " has it on " +
                                    std::to_string(with_up) + " of " + std::to_string(walk.samples.size()) + " samples");
    }
    in.view = make_magnetic_local_view(params.local_view);
    in.prov = {walk.name, std::string(odometry_source_key(*source)), in.odometry.note, in.view->name()};
  }

  RatSlam slam(params, std::move(in.view));
  const auto t0 = std::chrono::steady_clock::now();
  run_ratslam(slam, in.t, in.odometry.steps, in.samples);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rate = elapsed > 0 ? static_cast<double>(in.t.size()) / elapsed : 0.0;
  const RatSlamReport report = make_report(slam, in.truth);

  if (const auto dir = args.get("output")) export_ratslam_run(*dir, slam, in.truth, in.prov, rate);
  if (args.flag("json")) {
    JsonWriter w;
    write_report_json(w, report, in.prov, rate);
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("RatSLAM on %s: %zu steps, view %s, odometry %s\n", in.prov.input.c_str(), report.steps,
              in.prov.view.c_str(), in.prov.odometry_source.c_str());
  if (!in.prov.odometry_note.empty()) std::printf("  %s\n", in.prov.odometry_note.c_str());
  std::printf("  templates %zu, experiences %zu, links %zu, loop closures %zu, revisits %zu\n", report.templates,
              report.experiences, report.links, report.loop_closures, report.revisits);
  if (report.has_truth) {
    std::printf("  false template matches %.1f %% of %zu (> %.0f m apart), false experience revisits %.1f %%\n",
                report.false_match_pct, report.template_matches, kFalseMatchDistanceM, report.false_experience_pct);
    std::printf("  ATE after rigid alignment: odometry %.3f m, RatSLAM %.3f m (online %.3f m)\n", report.ate_odometry_m,
                report.ate_ratslam_m, report.ate_ratslam_online_m);
  } else {
    std::printf("  no ground truth: no trajectory error\n");
  }
  if (report.fast_steps) std::printf("  warning: %llu steps moved the packet more than one cell (cell size too small?)\n",
                                     static_cast<unsigned long long>(report.fast_steps));
  if (report.recoveries) std::printf("  warning: activity vanished %llu times and was re-seeded\n",
                                     static_cast<unsigned long long>(report.recoveries));
  std::printf("  %.0f iterations/s\n", rate);
  return 0;
}

Verb ratslam_verb() {
  VerbSpec s;
  s.name = "ratslam";
  s.synopsis = "WALK [options] | --stream FILE [options]";
  s.summary = "Geomagnetic RatSLAM over a walk: experience map, loop closures, trajectory error.";
  s.options = {
      {"stream", "FILE", "drive the back end from t,v,w,template_id,rel_rad lines instead of a walk"},
      {"params", "FILE", "RatSLAM parameters (JSON; a params.json from -o works); default: the paper's Table XII"},
      {"odometry", "SOURCE", "columns (v,w in the walk CSV; default when present), pdr, or truth-noise (simulated from ground truth)"},
      {"seed", "N", "seed of the truth-noise odometry (default 1)"},
      {"view", "SET", "local view components: xyz (paper), hz, fhz (heading-invariant, tilt-compensated), f"},
      {"sequence", "N", "sequence templates of N readings resampled by distance (1 = the paper)"},
      {"spacing", "METRES", "distance between the readings of a sequence template (default 0.25)"},
      {"cell-size", "METRES", "pose cell size (default 0.5)"},
      {"columns", "MAP", "column map for walk CSVs, e.g. t=t_s,mx=mx_uT,..."},
      {"walk-name", "NAME", "the walk of that name in a project or floor folder"},
      {"output", "DIR", "write the experience map, trajectories, ids over time, params and summary (-o)"},
      {"json", "", "print one JSON object"},
  };
  s.min_positionals = 0;
  s.max_positionals = 1;
  return {s, run, 80};
}

const bool registered = register_verb(ratslam_verb());

}  // namespace

}  // namespace lodestone::cli
