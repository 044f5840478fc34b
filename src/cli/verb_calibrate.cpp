// `calibrate LOG`: hard-iron (and optionally soft-iron) calibration from a rotation log, with the
// model choice and its reason, the quality metrics and the acceptance decision.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "calibration/apply_calibration.h"
#include "calibration/calibrator.h"
#include "calibration/tilt_compensation.h"
#include "io/io_error.h"
#include "io/json_writer.h"
#include "io/raw_log.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

// A calibration log needs no positions, so walk_csv (which requires x, y) does not fit: a Lodestone
// raw log (what `record` writes) or any CSV with t, mx, my, mz (ax, ay, az read when present). A NaN
// or infinite value fails with its line unless `skip_non_finite`, which drops and counts the row;
// other bad lines always fail, and an unfinished last line of a raw log (a crash) is dropped.
std::vector<RawSample> load_calibration_log(const std::string& path, bool skip_non_finite, std::size_t& skipped) {
  RawLog log = read_raw_log(path);
  for (const auto& bad : log.bad_lines) {
    if (bad.non_finite && skip_non_finite) {
      ++skipped;
      continue;
    }
    throw IoError(IoError::Kind::BadFormat,
                  path + ":" + std::to_string(bad.line) + ": " + bad.reason +
                      (bad.non_finite ? " (--skip-non-finite drops such rows)" : ""));
  }
  return std::move(log.samples);
}

// Mean tilt-compensated V and H of the calibrated samples taken while the device was still.
struct TiltSummary {
  std::size_t with_accel = 0, still = 0;
  double v_ut = NAN, h_ut = NAN;
};

TiltSummary tilt_summary(const std::vector<RawSample>& samples, const Calibration& c) {
  TiltSummary t;
  double v = 0.0, h = 0.0;
  for (const auto& s : samples) {
    if (!s.accel) continue;
    ++t.with_accel;
    const auto r = tilt_compensate(apply_calibration(c, s.mag), *s.accel);
    if (!r) continue;
    ++t.still;
    v += value(r->components, Component::V);
    h += value(r->components, Component::H);
  }
  if (t.still > 0) {
    t.v_ut = v / static_cast<double>(t.still);
    t.h_ut = h / static_cast<double>(t.still);
  }
  return t;
}

void write_json(const CalibrationResult& r, const TiltSummary& tilt, const std::string& log) {
  const Calibration& c = r.calibration;
  const QualityMetrics& q = r.quality;
  JsonWriter w;
  w.begin_object();
  w.key("log").value(log);
  w.key("model").value(model_key(c.model));
  w.key("reason").value(r.reason);
  w.key("samples").value(r.samples);
  w.key("skipped_non_finite").value(r.skipped_non_finite);
  w.key("offset_ut").begin_array().value(c.offset.x()).value(c.offset.y()).value(c.offset.z()).end_array();
  w.key("offset_known").begin_array();
  for (bool k : c.offset_known) w.value(k);
  w.end_array();
  if (!r.circle) {
    w.key("offset_std_ut").begin_array();
    for (int k = 0; k < 3; ++k) w.value(r.fit.offset_std_ut[k]);
    w.end_array();
  }
  w.key("matrix").begin_array();
  for (int i = 0; i < 3; ++i) {
    w.begin_array();
    for (int j = 0; j < 3; ++j) w.value(c.matrix(i, j));
    w.end_array();
  }
  w.end_array();
  w.key("soft_iron").value(has_soft_iron(c.model));
  w.key("field_ut").value(c.field_ut);
  w.key("field_checked").value(q.field_checked);
  w.key("field_in_range").value(q.field_in_range);
  w.key("expected_field_ut");
  q.expected_field_ut ? w.value(*q.expected_field_ut) : w.null();
  w.key("field_deviation_pct");
  q.field_deviation_pct ? w.value(*q.field_deviation_pct) : w.null();
  w.key("fit_error_pct").value(q.fit_error_pct);
  w.key("residual_rms_ut").value(q.residual_rms_ut);
  w.key("gaps_pct").value(q.gaps_pct);
  w.key("variance_pct").value(q.variance_pct);
  w.key("wobble_pct").value(q.wobble_pct);
  w.key("coverage").value(q.coverage == CoverageKind::Sphere ? "sphere-regions" : "circle-sectors");
  w.key("accepted").value(r.accepted);
  w.key("shortfalls").begin_array();
  for (const auto& s : r.shortfalls) w.value(s);
  w.end_array();
  if (r.circle) {
    const CircleFit& f = *r.circle;
    w.key("circle").begin_object();
    w.key("plane").value(plane_key(f.plane));
    w.key("radius_ut").value(f.radius_ut);
    w.key("out_of_plane_mean_ut").value(f.out_of_plane_mean_ut);
    w.key("axis_tilt_deg").value(f.axis_tilt_deg);
    w.key("covered_pct").value(f.coverage.covered_pct);
    w.key("largest_gap_deg").value(f.coverage.largest_gap_deg);
    w.end_object();
  }
  w.key("candidates").begin_array();
  for (const auto& m : r.candidates) {
    w.begin_object().key("model").value(model_key(m.model)).key("fitted").value(m.fitted);
    if (m.fitted) w.key("fit_error_pct").value(m.fit_error_pct).key("field_ut").value(m.field_ut);
    w.key("note").value(m.note).end_object();
  }
  w.end_array();
  w.key("tilt").begin_object();
  w.key("samples_with_accel").value(tilt.with_accel).key("still_samples").value(tilt.still);
  w.key("mean_v_ut").value(tilt.v_ut).key("mean_h_ut").value(tilt.h_ut);
  w.end_object();
  w.end_object();
  std::cout << w.str() << "\n";
}

void print_text(const CalibrationResult& r, const TiltSummary& tilt, const std::string& log,
                const CalibrationParams& p) {
  const AcceptanceThresholds& t = p.acceptance;
  const Calibration& c = r.calibration;
  const QualityMetrics& q = r.quality;
  std::printf("Calibration of %s: %zu samples", log.c_str(), r.samples);
  if (r.skipped_non_finite) std::printf(" (%zu non-finite skipped)", r.skipped_non_finite);
  std::printf("\n  model       %s (%d-parameter fit)\n", std::string(model_key(c.model)).c_str(),
              algebraic_parameters(c.model));
  std::printf("  why         %s\n", r.reason.c_str());
  std::printf("  offset      ");
  for (int k = 0; k < 3; ++k) {
    if (c.offset_known[static_cast<std::size_t>(k)]) std::printf("%c' %8.3f  ", "xyz"[k], c.offset[k]);
    else std::printf("%c' %8s  ", "xyz"[k], "unknown");
  }
  std::printf("uT\n");
  if (!r.circle)
    std::printf("              +- %.3f %.3f %.3f uT (1 sigma)\n", r.fit.offset_std_ut.x(), r.fit.offset_std_ut.y(),
                r.fit.offset_std_ut.z());
  for (int i = 0; i < 3; ++i)
    std::printf("  %s  [%8.5f %8.5f %8.5f]%s\n", i == 0 ? "matrix    " : "          ", c.matrix(i, 0), c.matrix(i, 1),
                c.matrix(i, 2),
                i == 0 ? (has_soft_iron(c.model) ? "  soft iron: heading only, not for localization data"
                                                 : "  identity: hard iron only")
                       : "");
  if (r.circle) {
    const CircleFit& f = *r.circle;
    std::printf("  field       %.2f uT in the %s plane; %c' reads %.2f uT (its field + its unknown offset)\n",
                f.radius_ut, std::string(plane_key(f.plane)).c_str(), "xyz"[rotation_axis(f.plane)],
                f.out_of_plane_mean_ut);
    std::printf("  rotation    %.0f %% of the turn covered, largest gap %.0f deg, axis %.1f deg off %c'\n",
                f.coverage.covered_pct, f.coverage.largest_gap_deg, f.axis_tilt_deg, "xyz"[rotation_axis(f.plane)]);
  } else {
    std::printf("  field       %.2f uT", c.field_ut);
    std::printf(" (%s %.0f-%.0f uT", q.field_in_range ? "within" : "OUTSIDE", p.quality.min_field_ut,
                p.quality.max_field_ut);
    if (q.expected_field_ut && q.field_deviation_pct)
      std::printf("; expected %.2f uT: %+.1f %%%s", *q.expected_field_ut, *q.field_deviation_pct,
                  q.field_matches_expected ? "" : ", TOO FAR");
    std::printf(")\n");
  }
  const auto metric = [](const char* name, double v, double limit, const char* unit_note) {
    std::printf("  %-11s %6.2f %%  (accept < %.1f)%s %s\n", name, v, limit, unit_note, v < limit ? "ok" : "HIGH");
  };
  metric("fit error", q.fit_error_pct, t.accept_fit_error_pct, "");
  std::printf("              residual RMS %.3f uT\n", q.residual_rms_ut);
  metric("gaps", q.gaps_pct, t.accept_gaps_pct, "");
  metric("variance", q.variance_pct, t.accept_variance_pct, "");
  metric("wobble", q.wobble_pct, t.accept_wobble_pct, "");
  std::printf("  accepted    %s\n", r.accepted ? "yes" : "no");
  for (const auto& s : r.shortfalls) std::printf("              - %s\n", s.c_str());
  if (r.candidates.size() > 1) {
    std::printf("  models tried\n");
    for (const auto& m : r.candidates) {
      if (m.fitted)
        std::printf("    %-15s fit error %6.2f %%, field %6.2f uT  %s\n", std::string(model_key(m.model)).c_str(),
                    m.fit_error_pct, m.field_ut, m.note.c_str());
      else
        std::printf("    %-15s %s\n", std::string(model_key(m.model)).c_str(), m.note.c_str());
    }
  }
  if (tilt.with_accel > 0) {
    std::printf("  tilt        %zu of %zu samples still (||a| - g| < 0.5 m/s^2)", tilt.still, tilt.with_accel);
    if (tilt.still > 0)
      std::printf(": mean Z %.2f uT (down), H %.2f uT after hard-iron correction%s", tilt.v_ut, tilt.h_ut,
                  r.circle ? " (without the unknown axial offset)" : "");
    std::printf("\n");
  }
  std::printf("  apply       subtract the offset from every later sample of this sensor; the matrix is for heading only\n");
}

int run(const Args& args) {
  const std::string log = args.positionals()[0];
  CalibrationParams p;
  const std::string model = args.get_or("model", "auto");
  const auto choice = model_choice_from_key(model);
  if (!choice) throw UsageError("--model must be auto, sphere, ellipsoid, axis-ellipsoid or circle");
  p.model = *choice;
  if (const auto plane = args.get("plane")) {
    const auto pl = plane_from_key(*plane);
    if (!pl) throw UsageError("--plane must be xy, xz or yz");
    p.circle.plane = *pl;
  }
  if (args.get("expected-field")) {
    const double f = args.number("expected-field", 0.0);
    if (!(f > 0)) throw UsageError("--expected-field must be a positive field in uT");
    p.quality.expected_field_ut = f;
  }

  std::size_t skipped = 0;
  const std::vector<RawSample> samples = load_calibration_log(log, args.flag("skip-non-finite"), skipped);
  CalibrationResult r = calibrate(samples, p);
  r.skipped_non_finite += skipped;
  const TiltSummary tilt = tilt_summary(samples, r.calibration);
  if (args.flag("json")) write_json(r, tilt, log);
  else print_text(r, tilt, log, p);
  return 0;
}

Verb calibrate_verb() {
  VerbSpec s;
  s.name = "calibrate";
  s.synopsis = "LOG [options]";
  s.summary = "Hard-iron calibration from a rotation log (a raw log from record, or CSV t,mx,my,mz[,ax,ay,az]).";
  s.options = {
      {"model", "MODEL", "auto (default: the simplest the data support), sphere, ellipsoid, axis-ellipsoid or circle"},
      {"plane", "xy|xz|yz", "for a circle: the plane of the rotation (default: detected)"},
      {"expected-field", "UT", "local field strength to compare with (the demo site: 48.7)"},
      {"skip-non-finite", "", "drop NaN/inf samples instead of failing"},
      {"json", "", "print one JSON object"},
  };
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 75};
}

const bool registered = register_verb(calibrate_verb());

}  // namespace

}  // namespace lodestone::cli
