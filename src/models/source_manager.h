// SourceManager: the application's one active sensor. The Sensor page connects it; the survey,
// calibration, localize and SLAM pages borrow it and listen to its samples, so every page sees the
// same device, the same state and the same statistics. It owns the source it is given.
// It also applies the sensor's calibration (found through the lookup CalibrationStore installs) to
// every sample: sampleReceived carries hard-iron-corrected samples (never soft iron: localization
// needs the building's soft iron), headingSampleReceived also removes soft iron when the record
// allows heading-only use, and rawSampleReceived carries the samples as the sensor sent them
// (for the calibration wizard).
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "calibration/calibration.h"
#include "sample_source.h"
#include "survey/project.h"

namespace lodestone::models {

class SourceManager : public QObject {
  Q_OBJECT

 public:
  explicit SourceManager(QObject* parent = nullptr);
  ~SourceManager() override;

  // Replaces the active source (the old one is stopped and deleted); nullptr clears it. The new
  // source is not started: call start().
  void setSource(std::unique_ptr<sensors::SampleSource> source);
  sensors::SampleSource* source() const { return source_.get(); }
  bool hasSource() const { return source_ != nullptr; }
  QString sourceId() const;  // empty without a source
  sensors::SampleSource::State state() const;

  // Samples since the source was set, and the rate over the last ~2 s of host time (0 when idle).
  quint64 samplesReceived() const { return received_; }
  double rateHz() const;
  // Host time (s since the source was set) of the last sample, negative before the first.
  double lastSampleAge() const;
  const lodestone::RawSample* lastSample() const { return has_last_ ? &last_ : nullptr; }

  // Finds the calibration of a sensor id (nullopt: uncalibrated). Asked whenever the source changes
  // and on reloadCalibration().
  using CalibrationLookup = std::function<std::optional<lodestone::CalibrationRecord>(const QString& sensorId)>;
  void setCalibrationLookup(CalibrationLookup lookup) { lookup_ = std::move(lookup); }
  void reloadCalibration();
  // Puts `record` in force for the current source (nullopt: none). A record that cannot be used
  // (unknown model, NaN) is refused with errorOccurred(), leaving the source uncalibrated.
  void setCalibration(std::optional<lodestone::CalibrationRecord> record);
  // The calibration in force, stored with every fingerprint capture; nullopt when uncalibrated.
  const std::optional<lodestone::CalibrationRecord>& currentCalibration() const { return record_; }
  bool isCalibrated() const { return record_.has_value(); }
  // True when headingSampleReceived also removes soft iron.
  bool headingUsesSoftIron() const;

 public slots:
  void start();
  void stop();

 signals:
  void sourceChanged(lodestone::sensors::SampleSource* source);
  void sampleReceived(const lodestone::RawSample& sample);  // hard-iron corrected when calibrated
  void rawSampleReceived(const lodestone::RawSample& sample);      // as the sensor sent it
  void headingSampleReceived(const lodestone::RawSample& sample);  // for compass headings only
  void calibrationChanged();
  void stateChanged(lodestone::sensors::SampleSource::State state);
  void errorOccurred(const QString& message);

 private:
  void onSample(const lodestone::RawSample& sample);
  double now() const;

  std::unique_ptr<sensors::SampleSource> source_;
  CalibrationLookup lookup_;
  std::optional<lodestone::CalibrationRecord> record_;
  lodestone::Calibration calibration_;
  quint64 received_ = 0;
  std::deque<double> arrivals_;  // host times of the recent samples, for the rate
  lodestone::RawSample last_{};
  bool has_last_ = false;
  double last_arrival_ = -1.0;
  qint64 epoch_ms_ = 0;
};

}  // namespace lodestone::models
