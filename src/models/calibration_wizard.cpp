// CalibrationWizard: steps, live refits with the acceptance gate, motion hints, save and send.
#include "calibration_wizard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QDateTime>
#include <QLocale>

#include "calibration/calibration_record.h"
#include "core_text.h"
#include "source_manager.h"

namespace lodestone::models {

namespace {
// ours: refit after 10 new samples (5 a second at 50 Hz) while the set is small, then after 1/8 of
// the set, so the total refit work stays ~N log N as the user keeps rotating.
constexpr std::size_t kRefitEvery = 10;
constexpr std::size_t kRefitFraction = 8;
constexpr double kMotionWindowS = 1.0;      // ours: long enough to average the 0.5 uT noise out
constexpr double kStillDegPerS = 5.0;       // ours: below this the sensor is not being rotated
constexpr double kTooFastDegPerS = 180.0;   // ours: faster smears samples and shakes the accelerometer
constexpr double kSteadyDegPerS = 15.0;     // ours: the live check wants the sensor held still
constexpr double kShakeMs2 = 2.0;           // ours: | |a| - g | above this means the hand is moving fast
constexpr double kGravity = 9.80665;
}  // namespace

CalibrationWizard::CalibrationWizard(SourceManager* sources, ProjectModel* project, QObject* parent)
    : QObject(parent), sources_(sources), store_(project, sources), uploader_(this),
      live_field_ut_(std::numeric_limits<double>::quiet_NaN()) {
  gate_ = lodestone::AcceptanceGate(params_.acceptance);
  if (sources_) {
    connect(sources_, &SourceManager::rawSampleReceived, this, &CalibrationWizard::onRawSample);
    connect(sources_, &SourceManager::sourceChanged, this, [this] {
      if (step_ == Step::LiveCheck || step_ == Step::Rotate || step_ == Step::Review) {
        cancel();
        fail(tr("The sensor changed, so the calibration was restarted."));
      }
    });
  }
  updateHint();
}

QString CalibrationWizard::stepName(Step s) {
  switch (s) {
    case Step::Connect: return tr("Connect");
    case Step::LiveCheck: return tr("Live check");
    case Step::Rotate: return tr("Rotate");
    case Step::Review: return tr("Review");
    case Step::Saved: return tr("Save");
  }
  return {};
}

void CalibrationWizard::setStep(Step s) {
  if (s == step_) return;
  step_ = s;
  error_.clear();
  updateHint();
  emit stepChanged(s);
  emit liveChanged();
}

void CalibrationWizard::fail(const QString& message) {
  error_ = message;
  emit errorOccurred(message);
}

bool CalibrationWizard::liveFieldInRange() const {
  return std::isfinite(live_field_ut_) && live_field_ut_ >= params_.quality.min_field_ut &&
         live_field_ut_ <= params_.quality.max_field_ut;
}

QString CalibrationWizard::fieldMessage() const {
  const double lo = params_.quality.min_field_ut, hi = params_.quality.max_field_ut;
  if (!std::isfinite(live_field_ut_)) return tr("Waiting for samples from the sensor\u2026");
  const QString b = QLocale().toString(live_field_ut_, 'f', 1);
  if (liveFieldInRange())
    return tr("Uncalibrated |B| = %1 \u00b5T, within the Earth's field range (%2\u2013%3 \u00b5T).").arg(b).arg(lo).arg(hi);
  return tr("Uncalibrated |B| = %1 \u00b5T is outside the Earth's field range (%2\u2013%3 \u00b5T): check the sensor's unit and "
            "scale, and keep it away from magnets, steel and electronics.").arg(b).arg(lo).arg(hi);
}

void CalibrationWizard::begin() {
  if (step_ != Step::Connect && step_ != Step::Saved) return;
  if (!sources_ || !sources_->hasSource()) {
    fail(tr("Connect a sensor on the Sensor page first."));
    return;
  }
  recent_.clear();
  live_field_ut_ = std::numeric_limits<double>::quiet_NaN();
  saved_.reset();
  setStep(Step::LiveCheck);
  if (sources_->state() != sensors::SampleSource::State::Streaming) sources_->start();
}

void CalibrationWizard::startRotation() {
  if (step_ != Step::LiveCheck) return;
  samples_.clear();
  points_.clear();
  live_.reset();
  result_.reset();
  live_error_.clear();
  since_fit_ = 0;
  gate_ = lodestone::AcceptanceGate(params_.acceptance);
  setStep(Step::Rotate);
}

void CalibrationWizard::finishRotation() {
  if (step_ != Step::Rotate) return;
  refit();
  if (!live_) {
    fail(tr("No calibration can be made from these samples yet: %1").arg(live_error_));
    return;
  }
  result_ = live_;
  result_->accepted = gate_.accepted();
  setStep(Step::Review);
  emit resultChanged();
}

void CalibrationWizard::backToRotation() {
  if (step_ != Step::Review) return;
  result_.reset();
  setStep(Step::Rotate);
  emit resultChanged();
}

bool CalibrationWizard::canSave() const {
  return step_ == Step::Review && result_ && result_->accepted && sources_ && !sources_->sourceId().isEmpty();
}

QStringList CalibrationWizard::shortfalls() const {
  QStringList out;
  if (!result_ || result_->accepted) return out;
  out = translated(gate_.shortfall_messages(result_->quality));
  if (out.isEmpty()) out << tr("the metrics have not yet been good together");
  return out;
}

void CalibrationWizard::save() {
  if (!canSave()) {
    fail(result_ && !result_->accepted ? tr("This calibration is not acceptable yet: %1.").arg(shortfalls().join(tr("; ")))
                                       : tr("There is no calibration to save."));
    return;
  }
  const double now = static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0;
  lodestone::CalibrationRecord record =
      lodestone::make_calibration_record(*result_, sources_->sourceId().toStdString(), now, heading_only_);
  QString error;
  if (!store_.save(record, &error)) {
    fail(error);
    return;
  }
  saved_ = record;
  setStep(Step::Saved);
}

bool CalibrationWizard::canSendToDevice() const {
  return (step_ == Step::Review || step_ == Step::Saved) && result_ && result_->accepted && sources_ &&
         CalibrationUploader::canConfirm(sources_->source());
}

void CalibrationWizard::sendToDevice() {
  if (!result_ || !(step_ == Step::Review || step_ == Step::Saved) || !sources_) return;
  if (!result_->accepted) {
    fail(tr("Only an acceptable calibration can be sent to the device."));
    return;
  }
  uploader_.send(sources_->source(), result_->calibration);
}

void CalibrationWizard::cancel() {
  uploader_.cancel();
  samples_.clear();
  points_.clear();
  recent_.clear();
  live_.reset();
  result_.reset();
  live_error_.clear();
  saved_.reset();
  live_field_ut_ = std::numeric_limits<double>::quiet_NaN();
  gate_ = lodestone::AcceptanceGate(params_.acceptance);
  const bool changed = step_ != Step::Connect;
  setStep(Step::Connect);
  if (changed) emit resultChanged();
}

void CalibrationWizard::onRawSample(const lodestone::RawSample& sample) {
  if (step_ == Step::Connect || step_ == Step::Saved) return;
  updateMotion(sample);
  if (step_ == Step::Rotate && samples_.size() < kMaxPoints && sample.mag.allFinite()) {
    samples_.push_back(sample);
    points_.push_back(sample.mag);
    if (++since_fit_ >= std::max(kRefitEvery, samples_.size() / kRefitFraction)) {
      refit();
      return;  // refit() signals
    }
  }
  updateHint();
  emit liveChanged();
}

void CalibrationWizard::updateMotion(const lodestone::RawSample& sample) {
  if (!sample.mag.allFinite()) return;
  recent_.push_back(sample);
  std::size_t drop = 0;
  while (drop < recent_.size() && recent_[drop].t < sample.t - kMotionWindowS) ++drop;
  recent_.erase(recent_.begin(), recent_.begin() + static_cast<std::ptrdiff_t>(drop));
  double sum = 0.0;
  for (const lodestone::RawSample& s : recent_) sum += s.mag.norm();
  live_field_ut_ = sum / static_cast<double>(recent_.size());
  shaking_ = sample.accel && std::abs(sample.accel->norm() - kGravity) > kShakeMs2;
  // The angle between the mean directions of the window's first and last quarters: averaging
  // keeps noise from looking like rotation. (Raw values: the offset only shrinks the angle.)
  const std::size_t n = recent_.size(), q = std::max<std::size_t>(1, n / 4);
  if (n < 4) {
    motion_deg_s_ = 0.0;
    return;
  }
  lodestone::Vec3 a = lodestone::Vec3::Zero(), b = lodestone::Vec3::Zero();
  double ta = 0.0, tb = 0.0;
  for (std::size_t i = 0; i < q; ++i) {
    a += recent_[i].mag;
    ta += recent_[i].t;
    b += recent_[n - 1 - i].mag;
    tb += recent_[n - 1 - i].t;
  }
  const double dt = (tb - ta) / static_cast<double>(q);
  const double cosang = a.normalized().dot(b.normalized());
  const double deg = std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
  motion_deg_s_ = dt > 1e-6 ? deg / dt : 0.0;
}

void CalibrationWizard::refit() {
  since_fit_ = 0;
  lodestone::CalibrationAttempt attempt = lodestone::try_calibrate(samples_, params_);
  if (attempt) {
    live_ = std::move(attempt.result);
    gate_.update(live_->quality);
    live_error_.clear();
  } else {
    live_.reset();
    gate_ = lodestone::AcceptanceGate(params_.acceptance);
    live_error_ = QString::fromStdString(attempt.error);
  }
  updateHint();
  emit liveChanged();
}

void CalibrationWizard::updateHint() {
  switch (step_) {
    case Step::Connect:
      hint_ = sources_ && sources_->hasSource() ? tr("Press Start to read the sensor's field.")
                                                : tr("Connect a sensor on the Sensor page, then press Start.");
      return;
    case Step::LiveCheck:
      if (shaking_ || motion_deg_s_ > kSteadyDegPerS) hint_ = tr("Hold the sensor still while its field is read.");
      else if (!liveFieldInRange()) hint_ = fieldMessage();
      else hint_ = tr("The field reads well. Press Rotate and turn the sensor slowly through every orientation.");
      return;
    case Step::Rotate: {
      if (samples_.size() >= kMaxPoints) hint_ = tr("Enough samples: press Review.");
      else if (gate_.accepted()) hint_ = tr("Coverage and fit are good: press Review.");
      else if (shaking_ || motion_deg_s_ > kTooFastDegPerS)
        hint_ = tr("Too fast: hold still a moment, then turn the sensor slowly and smoothly.");
      else if (samples_.size() > kRefitEvery && motion_deg_s_ < kStillDegPerS)
        hint_ = tr("Rotate the sensor: tumble it slowly through every orientation (or one full turn flat on a table).");
      else if (live_) {
        const CoverageMap map = coverage();
        hint_ = tr("Keep rotating: %1 of %2 regions still empty.").arg(map.empty()).arg(map.cells.size());
      } else hint_ = tr("Keep rotating: %1 samples so far.").arg(samples_.size());
      return;
    }
    case Step::Review:
      hint_ = result_ && result_->accepted ? tr("Check the circles, then Save.")
                                           : tr("Not acceptable yet: go back and rotate more.");
      return;
    case Step::Saved: hint_ = tr("Saved. Later samples of this sensor are corrected."); return;
  }
}

std::array<MetricLight, 4> CalibrationWizard::lights() const {
  const lodestone::AcceptanceThresholds& t = params_.acceptance;
  std::array<MetricLight, 4> out = {{
      {tr("Gaps"), 0.0, t.accept_gaps_pct, t.withdraw_gaps_pct, MetricLight::Colour::None},
      {tr("Variance"), 0.0, t.accept_variance_pct, t.withdraw_variance_pct, MetricLight::Colour::None},
      {tr("Wobble"), 0.0, t.accept_wobble_pct, t.withdraw_wobble_pct, MetricLight::Colour::None},
      {tr("Fit error"), 0.0, t.accept_fit_error_pct, t.withdraw_fit_error_pct, MetricLight::Colour::None},
  }};
  const auto& fit = step_ == Step::Review || step_ == Step::Saved ? result_ : live_;
  if (!fit) return out;
  const lodestone::QualityMetrics& q = fit->quality;
  const double values[4] = {q.gaps_pct, q.variance_pct, q.wobble_pct, q.fit_error_pct};
  for (std::size_t i = 0; i < 4; ++i) {
    MetricLight& m = out[i];
    m.value = values[i];
    m.colour = m.value < m.accept ? MetricLight::Colour::Green
               : m.value > m.withdraw ? MetricLight::Colour::Red
                                      : MetricLight::Colour::Amber;
  }
  return out;
}

ProjectionPlot CalibrationWizard::projection(lodestone::RotationPlane plane) const {
  const auto& fit = result_ ? result_ : live_;
  return make_projection(points_, fit ? &*fit : nullptr, plane);
}

CoverageMap CalibrationWizard::coverage() const {
  const auto& fit = result_ ? result_ : live_;
  return make_coverage(fit ? &*fit : nullptr, params_.quality.regions);
}

}  // namespace lodestone::models
