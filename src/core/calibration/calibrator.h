// One call from raw samples to a calibration: input checks, model selection (auto, circle, sphere,
// ellipsoid) with the reason for the choice, quality metrics and the acceptance decision.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "calibration/acceptance_gate.h"
#include "calibration/calibration_error.h"
#include "calibration/circle_fit.h"
#include "calibration/fit_result.h"
#include "calibration/quality_metrics.h"
#include "field/raw_sample.h"

namespace lodestone {

enum class ModelChoice { Auto, Circle, Sphere, AxisEllipsoid, Ellipsoid };
std::string_view model_choice_key(ModelChoice m);  // "auto", "circle", "sphere", "axis-ellipsoid", "ellipsoid"
std::optional<ModelChoice> model_choice_from_key(std::string_view key);

struct CalibrationParams {
  ModelChoice model = ModelChoice::Auto;
  // Auto: below this thickness (sqrt of smallest / largest covariance eigenvalue) the samples are a
  // planar rotation and get a circle; sphere and ellipsoid fits refuse them (FitOptions::min_thickness).
  double planar_thickness = 0.15;  // ours, see FitOptions::min_thickness
  // Auto upgrades sphere -> axis-aligned -> full ellipsoid only when the samples cover the sphere
  // (gaps below the acceptance limit, so soft iron is not fitted to a hemisphere) and the richer
  // model's fit error beats the current one by both margins (ours: noise alone gives < 0.1 points).
  double ellipsoid_max_gaps_pct = 15.0;    // = AcceptanceThresholds::accept_gaps_pct
  double ellipsoid_min_gain_pct = 0.5;     // absolute, percentage points of fit error
  double ellipsoid_max_ratio = 0.75;       // relative: new error <= 0.75 x old error
  bool skip_non_finite = false;            // false: a NaN sample is an error (DESIGN: never clamp silently)
  FitOptions fit;
  CircleFitOptions circle;
  QualityParams quality;
  AcceptanceThresholds acceptance;
};

// One model tried on the way to the choice.
struct ModelCandidate {
  CalibrationModel model = CalibrationModel::Sphere;
  bool fitted = false;
  std::string note;             // the error, or why it was not tried
  double fit_error_pct = 0.0;
  double field_ut = 0.0;
};

struct CalibrationResult {
  Calibration calibration;
  FitResult fit;                       // residuals and standard errors of the chosen 3-D model
  std::optional<CircleFit> circle;     // set for the circle model
  QualityMetrics quality;
  bool accepted = false;               // a fresh AcceptanceGate's verdict on `quality`
  std::vector<std::string> shortfalls;      // why not accepted (empty when accepted), English
  std::string reason;                       // why this model was chosen, English (CLI, JSON, project file)
  std::vector<Message> shortfall_messages;  // the same two as keyed messages, for the GUI to translate
  Message reason_message;
  std::vector<ModelCandidate> candidates;
  std::size_t samples = 0;             // used in the fit
  std::size_t skipped_non_finite = 0;
};

// Throws CalibrationError when no trustworthy calibration can be made from the samples.
CalibrationResult calibrate(std::span<const Vec3> mag, const CalibrationParams& params = {});
CalibrationResult calibrate(std::span<const RawSample> samples, const CalibrationParams& params = {});

// The non-throwing form for live use (a wizard refitting as samples arrive).
struct CalibrationAttempt {
  std::optional<CalibrationResult> result;
  CalibrationError::Code code = CalibrationError::Code::TooFewSamples;  // meaningful when !result
  std::string error;
  explicit operator bool() const { return result.has_value(); }
};
CalibrationAttempt try_calibrate(std::span<const RawSample> samples, const CalibrationParams& params = {});

}  // namespace lodestone
