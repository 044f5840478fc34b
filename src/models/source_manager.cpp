// SourceManager: forwards the active source's signals and keeps the counters every page shows.
#include "source_manager.h"

#include <algorithm>

#include <QDateTime>

#include "calibration/calibration_error.h"
#include "calibration/calibration_record.h"

namespace lodestone::models {

namespace {
constexpr double kRateWindowS = 2.0;  // long enough to smooth jitter, short enough to show a stall
}

SourceManager::SourceManager(QObject* parent) : QObject(parent) {}

SourceManager::~SourceManager() {
  if (source_) {
    source_->disconnect(this);
    source_->stop();
  }
}

void SourceManager::setSource(std::unique_ptr<sensors::SampleSource> source) {
  if (source_) {
    source_->disconnect(this);
    source_->stop();
  }
  source_ = std::move(source);
  received_ = 0;
  arrivals_.clear();
  has_last_ = false;
  last_arrival_ = -1.0;
  epoch_ms_ = QDateTime::currentMSecsSinceEpoch();
  if (source_) {
    connect(source_.get(), &sensors::SampleSource::sampleReceived, this, &SourceManager::onSample);
    connect(source_.get(), &sensors::SampleSource::stateChanged, this, &SourceManager::stateChanged);
    connect(source_.get(), &sensors::SampleSource::errorOccurred, this, &SourceManager::errorOccurred);
  }
  reloadCalibration();
  emit sourceChanged(source_.get());
  emit stateChanged(state());
}

QString SourceManager::sourceId() const { return source_ ? source_->id() : QString(); }

sensors::SampleSource::State SourceManager::state() const {
  return source_ ? source_->state() : sensors::SampleSource::State::Disconnected;
}

void SourceManager::start() {
  if (source_) source_->start();
}

void SourceManager::stop() {
  if (source_) source_->stop();
}

double SourceManager::now() const {
  return static_cast<double>(QDateTime::currentMSecsSinceEpoch() - epoch_ms_) / 1000.0;
}

void SourceManager::reloadCalibration() {
  setCalibration(lookup_ && source_ ? lookup_(sourceId()) : std::nullopt);
}

void SourceManager::setCalibration(std::optional<lodestone::CalibrationRecord> record) {
  if (record) {
    try {
      calibration_ = lodestone::record_calibration(*record);
    } catch (const lodestone::CalibrationError& e) {
      record.reset();
      emit errorOccurred(tr("The stored calibration of %1 cannot be used: %2").arg(sourceId(), QString::fromStdString(e.what())));
    }
  }
  record_ = std::move(record);
  if (!record_) calibration_ = lodestone::Calibration{};
  emit calibrationChanged();
}

bool SourceManager::headingUsesSoftIron() const {
  return record_ && lodestone::heading_correction(*record_) == lodestone::Correction::HeadingOnly;
}

void SourceManager::onSample(const lodestone::RawSample& raw) {
  emit rawSampleReceived(raw);
  const lodestone::RawSample sample =
      record_ ? lodestone::apply_calibration(calibration_, raw, lodestone::Correction::HardIron) : raw;
  const double t = now();
  ++received_;
  last_ = sample;
  has_last_ = true;
  last_arrival_ = t;
  arrivals_.push_back(t);
  while (!arrivals_.empty() && arrivals_.front() < t - kRateWindowS) arrivals_.pop_front();
  emit sampleReceived(sample);
  emit headingSampleReceived(
      headingUsesSoftIron() ? lodestone::apply_calibration(calibration_, raw, lodestone::Correction::HeadingOnly) : sample);
}

double SourceManager::rateHz() const {
  if (arrivals_.size() < 2) return 0.0;
  const double t = now();
  if (t - arrivals_.back() > kRateWindowS) return 0.0;  // stalled
  const double span = arrivals_.back() - arrivals_.front();
  // Replayed sources may deliver a batch within one millisecond; count them over the window then.
  return static_cast<double>(arrivals_.size() - 1) / std::max(span, 1e-3);
}

double SourceManager::lastSampleAge() const { return last_arrival_ < 0.0 ? -1.0 : now() - last_arrival_; }

}  // namespace lodestone::models
