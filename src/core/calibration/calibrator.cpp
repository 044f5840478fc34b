// Model selection and the one-call calibration. Auto prefers the simplest model the data support:
// a circle for a planar rotation, else a sphere, upgraded to an ellipsoid only on clear evidence.
#include "calibration/calibrator.h"

#include <cstdio>

#include "calibration/ellipsoid_fit.h"
#include "calibration/sample_checks.h"
#include "calibration/sphere_fit.h"

namespace lodestone {

std::string_view model_choice_key(ModelChoice m) {
  switch (m) {
    case ModelChoice::Auto: return "auto";
    case ModelChoice::Circle: return "circle";
    case ModelChoice::Sphere: return "sphere";
    case ModelChoice::AxisEllipsoid: return "axis-ellipsoid";
    case ModelChoice::Ellipsoid: return "ellipsoid";
  }
  return "auto";
}

std::optional<ModelChoice> model_choice_from_key(std::string_view key) {
  for (auto m : {ModelChoice::Auto, ModelChoice::Circle, ModelChoice::Sphere, ModelChoice::AxisEllipsoid,
                 ModelChoice::Ellipsoid})
    if (model_choice_key(m) == key) return m;
  return std::nullopt;
}

namespace {

std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

FitResult fit_model(CalibrationModel m, std::span<const Vec3> points, const FitOptions& options) {
  switch (m) {
    case CalibrationModel::AxisEllipsoid: return fit_axis_ellipsoid(points, options);
    case CalibrationModel::Ellipsoid: return fit_ellipsoid(points, options);
    default: return fit_sphere(points, options);
  }
}

std::size_t min_samples(CalibrationModel m) {
  switch (m) {
    case CalibrationModel::Circle: return kCircleMinSamples;
    case CalibrationModel::Sphere: return kSphereMinSamples;
    case CalibrationModel::AxisEllipsoid: return kAxisEllipsoidMinSamples;
    case CalibrationModel::Ellipsoid: return kEllipsoidMinSamples;
  }
  return kSphereMinSamples;
}

ModelCandidate candidate_of(const FitResult& f) {
  return {f.calibration.model, true, "", f.fit_error_pct, f.calibration.field_ut};
}

void finish(CalibrationResult& r, std::span<const Vec3> points, const CalibrationParams& params) {
  r.samples = points.size();
  if (r.circle) {
    r.calibration = r.circle->calibration();
    r.quality = circle_quality(points, *r.circle, params.quality);
  } else {
    r.calibration = r.fit.calibration;
    r.quality = sphere_quality(points, r.calibration, params.quality);
  }
  AcceptanceGate gate(params.acceptance);
  r.accepted = gate.update(r.quality);
  if (!r.accepted) {
    r.shortfall_messages = gate.shortfall_messages(r.quality);
    for (const Message& m : r.shortfall_messages) r.shortfalls.push_back(m.text());
  }
  r.reason = r.reason_message.text();
}

void fit_circle_into(CalibrationResult& r, std::span<const Vec3> points, const CalibrationParams& params) {
  r.circle = fit_circle(points, params.circle);
  r.candidates.push_back({CalibrationModel::Circle, true, "", r.circle->fit_error_pct, r.circle->radius_ut});
}

}  // namespace

CalibrationResult calibrate(std::span<const Vec3> mag, const CalibrationParams& params) {
  std::vector<Vec3> kept;
  std::size_t skipped = 0;
  if (params.skip_non_finite) {
    for (const auto& p : mag) {
      if (p.allFinite()) kept.push_back(p);
      else ++skipped;
    }
    mag = kept;
  }
  require_finite(mag);

  CalibrationResult r;
  r.skipped_non_finite = skipped;
  const std::size_t n = mag.size();
  switch (params.model) {
    case ModelChoice::Circle:
      fit_circle_into(r, mag, params);
      r.reason_message =
          Message(LODESTONE_TR_NOOP("lodestone::core", "requested: circle fit in the %1 plane (rotation about %2')"))
              .arg(std::string(plane_key(r.circle->plane)))
              .arg("xyz"[rotation_axis(r.circle->plane)]);
      break;
    case ModelChoice::Sphere:
    case ModelChoice::AxisEllipsoid:
    case ModelChoice::Ellipsoid: {
      const CalibrationModel m = params.model == ModelChoice::Sphere          ? CalibrationModel::Sphere
                                 : params.model == ModelChoice::AxisEllipsoid ? CalibrationModel::AxisEllipsoid
                                                                              : CalibrationModel::Ellipsoid;
      r.fit = fit_model(m, mag, params.fit);
      r.candidates.push_back(candidate_of(r.fit));
      r.reason_message = Message(LODESTONE_TR_NOOP("lodestone::core", "requested: %1 (%2-parameter fit)"))
                             .arg(std::string(model_key(m)))
                             .arg(algebraic_parameters(m));
      break;
    }
    case ModelChoice::Auto: {
      require_samples(n, kCircleMinSamples, "a calibration");
      // Before the planar test: a frozen axis also makes the cloud flat, but it is no planar rotation.
      require_live_axes(mag);
      const PointSpread spread = point_spread(mag);
      if (spread.thickness < params.planar_thickness) {
        fit_circle_into(r, mag, params);
        r.reason_message = Message(LODESTONE_TR_NOOP("lodestone::core",
                                                     "auto: the samples lie in a plane (thickness %1 < %2): a planar "
                                                     "rotation about %3', circle fit in the %4 plane; the %3' offset "
                                                     "is not observable"))
                               .arg(spread.thickness, 3)
                               .arg(params.planar_thickness, 2)
                               .arg("xyz"[rotation_axis(r.circle->plane)])
                               .arg(std::string(plane_key(r.circle->plane)));
        break;
      }
      r.fit = fit_sphere(mag, params.fit);
      r.candidates.push_back(candidate_of(r.fit));
      const double gaps = sphere_quality(mag, r.fit.calibration, params.quality).gaps_pct;
      r.reason_message = Message(LODESTONE_TR_NOOP("lodestone::core", "auto: sphere (hard iron only)"));
      for (const auto m : {CalibrationModel::AxisEllipsoid, CalibrationModel::Ellipsoid}) {
        ModelCandidate c{m, false, "", 0.0, 0.0};
        if (n < min_samples(m)) {
          c.note = format("not tried: %zu samples < %zu", n, min_samples(m));
        } else if (gaps >= params.ellipsoid_max_gaps_pct) {
          c.note = format("not tried: gaps %.1f %% >= %.1f %%; soft iron needs the whole sphere covered", gaps,
                          params.ellipsoid_max_gaps_pct);
        } else {
          try {
            const FitResult f = fit_model(m, mag, params.fit);
            c = candidate_of(f);
            const double old_err = r.fit.fit_error_pct;
            if (f.fit_error_pct <= old_err - params.ellipsoid_min_gain_pct &&
                f.fit_error_pct <= params.ellipsoid_max_ratio * old_err) {
              r.reason_message = Message(LODESTONE_TR_NOOP("lodestone::core",
                                                           "auto: %1: fit error %2 % against %3 % for the %4 (%5 "
                                                           "samples, gaps %6 %)"))
                                     .arg(std::string(model_key(m)))
                                     .arg(f.fit_error_pct, 2)
                                     .arg(old_err, 2)
                                     .arg(std::string(model_key(r.fit.calibration.model)))
                                     .arg(n)
                                     .arg(gaps, 1);
              c.note = "chosen";
              r.fit = f;
            } else {
              c.note = format("not better: fit error %.2f %% vs %.2f %% (needs %.1f points and x%.2f)", f.fit_error_pct,
                              old_err, params.ellipsoid_min_gain_pct, params.ellipsoid_max_ratio);
            }
          } catch (const CalibrationError& e) {
            c.note = e.what();
          }
        }
        r.candidates.push_back(c);
      }
      if (r.fit.calibration.model == CalibrationModel::Sphere) {
        const ModelCandidate& last = r.candidates.back();
        r.reason_message =
            last.fitted
                ? Message(LODESTONE_TR_NOOP("lodestone::core",
                                            "auto: sphere (hard iron only); the ellipsoids did not improve "
                                            "the fit by the margin"))
                : Message(LODESTONE_TR_NOOP("lodestone::core", "auto: sphere (hard iron only); %1")).arg(last.note);
      }
      break;
    }
  }
  finish(r, mag, params);
  return r;
}

CalibrationResult calibrate(std::span<const RawSample> samples, const CalibrationParams& params) {
  std::size_t skipped = 0;
  const std::vector<Vec3> points = magnetometer_points(samples, params.skip_non_finite, &skipped);
  CalibrationResult r = calibrate(std::span<const Vec3>(points), params);
  r.skipped_non_finite = skipped;
  return r;
}

CalibrationAttempt try_calibrate(std::span<const RawSample> samples, const CalibrationParams& params) {
  CalibrationAttempt a;
  try {
    a.result = calibrate(samples, params);
  } catch (const CalibrationError& e) {
    a.code = e.code();
    a.error = e.what();
  }
  return a;
}

}  // namespace lodestone
