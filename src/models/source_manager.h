// SourceManager: the application's one active sensor. The Sensor page connects it; the survey,
// calibration, localize and SLAM pages borrow it and listen to its samples, so every page sees the
// same device, the same state and the same statistics. It owns the source it is given.
#pragma once

#include <deque>
#include <memory>

#include <QObject>
#include <QString>

#include "sample_source.h"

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

 public slots:
  void start();
  void stop();

 signals:
  void sourceChanged(lodestone::sensors::SampleSource* source);
  void sampleReceived(const lodestone::RawSample& sample);
  void stateChanged(lodestone::sensors::SampleSource::State state);
  void errorOccurred(const QString& message);

 private:
  void onSample(const lodestone::RawSample& sample);
  double now() const;

  std::unique_ptr<sensors::SampleSource> source_;
  quint64 received_ = 0;
  std::deque<double> arrivals_;  // host times of the recent samples, for the rate
  lodestone::RawSample last_{};
  bool has_last_ = false;
  double last_arrival_ = -1.0;
  qint64 epoch_ms_ = 0;
};

}  // namespace lodestone::models
