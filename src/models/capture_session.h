// CaptureSession: one static capture at a survey cell. Collects N samples from the active source
// (SourceManager), reports progress, and gives up cleanly when the sensor goes away: a disconnect,
// an error, another source, or no sample for a few seconds abandons the capture with a message and
// nothing is stored. The finished capture becomes a Fingerprint with the calibration in force:
// mean and sd over the hard-iron-corrected samples, the samples kept as the sensor sent them.
#pragma once

#include <optional>
#include <vector>

#include <QObject>
#include <QPointF>
#include <QTimer>

#include "fingerprint/fingerprint.h"
#include "sample_source.h"
#include "survey/project.h"

namespace lodestone::models {

class SourceManager;

class CaptureSession : public QObject {
  Q_OBJECT

 public:
  explicit CaptureSession(SourceManager* sources, QObject* parent = nullptr);

  // False (and *why set) when no source is streaming or a capture is running.
  bool start(const QPointF& cell_centre, int samples, QString* why = nullptr);
  void cancel();  // abandons without a message (the user asked)
  bool active() const { return active_; }
  QPointF position() const { return centre_; }
  int collected() const { return static_cast<int>(samples_.size()); }
  int wanted() const { return wanted_; }
  // Seconds until done at the source's current rate; nullopt while the rate is unknown.
  std::optional<double> secondsLeft() const;
  // Samples without a new one before the capture counts as lost (default 5 s).
  void setStallTimeout(int ms) { stall_.setInterval(ms); }

  // The calibration the source applies now, if the sensor has one (SourceManager::currentCalibration).
  std::optional<lodestone::CalibrationRecord> calibrationInForce() const;

 signals:
  void progress(int collected, int wanted);
  // The capture is complete: the fingerprint (mean/sd over the calibrated samples, raw samples,
  // sensor id, time) is ready for an undo command to store it.
  void completed(const lodestone::Fingerprint& fp, const std::optional<lodestone::CalibrationRecord>& calibration);
  void abandoned(const QString& reason);

 private:
  void onSample(const lodestone::RawSample& s);
  void onState(sensors::SampleSource::State st);
  void abandon(const QString& reason);

  SourceManager* sources_;
  QTimer stall_;
  bool active_ = false;
  QPointF centre_;
  int wanted_ = 0;
  std::vector<lodestone::RawSample> samples_;
  bool raw_ = false;  // samples come uncorrected (SourceManager::rawSampleReceived)
};

}  // namespace lodestone::models
