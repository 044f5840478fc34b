// CaptureSession: sample collection for one cell, with the sensor-loss rules of the Survey page.
#include "capture_session.h"

#include <QDateTime>

#include "source_manager.h"
#include "survey/capture_statistics.h"

namespace lodestone::models {

namespace {
// SourceManager gains currentCalibration() with the calibration work; until then (or for a source
// without one) captures are stored uncalibrated. Accepts an optional, a pointer or a plain record.
template <typename Manager>
std::optional<lodestone::CalibrationRecord> calibration_of(const Manager& m) {
  if constexpr (requires { m.currentCalibration(); }) {
    using R = std::decay_t<decltype(m.currentCalibration())>;
    if constexpr (std::is_convertible_v<R, std::optional<lodestone::CalibrationRecord>>) {
      return m.currentCalibration();
    } else if constexpr (std::is_pointer_v<R>) {
      const auto* p = m.currentCalibration();
      if constexpr (std::is_convertible_v<decltype(*p), const lodestone::CalibrationRecord&>) {
        if (p) return *p;
      }
      return std::nullopt;
    } else {
      return std::nullopt;
    }
  } else {
    return std::nullopt;
  }
}

// The raw stream when SourceManager offers one (then the capture keeps the samples as the sensor
// sent them and applies the calibration itself), else the corrected stream with no further
// correction. Returns whether the raw stream is used.
template <typename Manager, typename Session, typename Slot>
bool connect_samples(Manager* m, Session* session, Slot slot) {
  if constexpr (requires { &Manager::rawSampleReceived; }) {
    QObject::connect(m, &Manager::rawSampleReceived, session, slot);
    return true;
  } else {
    QObject::connect(m, &Manager::sampleReceived, session, slot);
    return false;
  }
}
}  // namespace

CaptureSession::CaptureSession(SourceManager* sources, QObject* parent) : QObject(parent), sources_(sources) {
  stall_.setSingleShot(true);
  stall_.setInterval(5000);
  connect(&stall_, &QTimer::timeout, this,
          [this] { abandon(tr("The sensor stopped sending samples.")); });
  raw_ = connect_samples(sources_, this, &CaptureSession::onSample);
  connect(sources_, &SourceManager::stateChanged, this, &CaptureSession::onState);
  connect(sources_, &SourceManager::sourceChanged, this,
          [this] { abandon(tr("The sensor was replaced.")); });
}

std::optional<lodestone::CalibrationRecord> CaptureSession::calibrationInForce() const { return calibration_of(*sources_); }

bool CaptureSession::start(const QPointF& cell_centre, int samples, QString* why) {
  auto fail = [why](const QString& m) {
    if (why) *why = m;
    return false;
  };
  if (active_) return fail(tr("A capture is already running."));
  if (!sources_->hasSource() || sources_->state() != sensors::SampleSource::State::Streaming)
    return fail(tr("No sensor is streaming: connect one on the Sensor page."));
  if (samples < 1) return fail(tr("A capture needs at least one sample."));
  active_ = true;
  centre_ = cell_centre;
  wanted_ = samples;
  samples_.clear();
  samples_.reserve(static_cast<size_t>(samples));
  stall_.start();
  emit progress(0, wanted_);
  return true;
}

void CaptureSession::cancel() {
  active_ = false;
  stall_.stop();
  samples_.clear();
}

std::optional<double> CaptureSession::secondsLeft() const {
  const double rate = sources_->rateHz();
  if (!active_ || !(rate > 0.0)) return std::nullopt;
  return (wanted_ - collected()) / rate;
}

void CaptureSession::onSample(const lodestone::RawSample& s) {
  if (!active_) return;
  samples_.push_back(s);
  stall_.start();
  emit progress(collected(), wanted_);
  if (collected() < wanted_) return;
  active_ = false;
  stall_.stop();
  const std::optional<lodestone::CalibrationRecord> cal = calibrationInForce();
  // From the corrected stream the samples already carry the calibration: do not apply it twice.
  const lodestone::CalibrationRecord* apply = raw_ && cal ? &*cal : nullptr;
  lodestone::Fingerprint fp = lodestone::make_capture(std::move(samples_), apply,
                                                      {centre_.x(), centre_.y()}, sources_->sourceId().toStdString(),
                                                      static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0);
  samples_.clear();
  emit completed(fp, cal);
}

void CaptureSession::onState(sensors::SampleSource::State st) {
  if (st == sensors::SampleSource::State::Streaming) return;
  abandon(st == sensors::SampleSource::State::Error ? tr("The sensor reported an error.") : tr("The sensor disconnected."));
}

void CaptureSession::abandon(const QString& reason) {
  if (!active_) return;
  cancel();
  emit abandoned(reason);
}

}  // namespace lodestone::models
