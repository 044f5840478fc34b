// CalibrationUploader: sends a calibration to a MotionCal-firmware device (the 68-byte packet with
// CRC-16 through SampleSource::sendToDevice) and confirms it only when the device's Cal1 and Cal2
// echoes both match what was sent, within a timeout. The device may keep printing its old
// calibration for a while, so a non-matching echo is not final: it becomes "Mismatch" only when the
// timeout passes without a matching pair.
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include "calibration/calibration.h"
#include "protocols/motioncal_calibration_packet.h"
#include "protocols/parse_output.h"
#include "sample_source.h"

namespace lodestone::models {

class CalibrationUploader : public QObject {
  Q_OBJECT

 public:
  enum class Status { Idle, Waiting, Confirmed, Mismatch, TimedOut, Failed };
  Q_ENUM(Status)

  explicit CalibrationUploader(QObject* parent = nullptr);

  // ours: MotionCal-compatible sketches print Cal1/Cal2 about once a second after a packet.
  static constexpr int kDefaultTimeoutMs = 5000;
  void setTimeoutMs(int ms) { timeout_.setInterval(ms); }
  int timeoutMs() const { return timeout_.interval(); }

  // True when `source` can carry the echo back: it has the calibrationEchoReceived signal and, for
  // a byte transport, its protocol is MotionCal's (set or detected).
  static bool canConfirm(const sensors::SampleSource* source);

  // Builds the packet and sends it; false (status Failed, message says why) when the values do not
  // fit the packet, the source cannot echo or the write fails.
  bool send(sensors::SampleSource* source, const lodestone::Calibration& calibration);
  void cancel();  // stops waiting (status Idle)

  Status status() const { return status_; }
  QString message() const { return message_; }
  const lodestone::MotionCalCalibration& sent() const { return sent_; }

 public slots:
  void onCalibrationEcho(const lodestone::CalibrationEcho& echo);

 signals:
  void statusChanged(lodestone::models::CalibrationUploader::Status status);

 private:
  void setStatus(Status s, const QString& message);
  void onTimeout();
  void detach();

  QTimer timeout_;
  QPointer<sensors::SampleSource> source_;
  QMetaObject::Connection echo_;
  lodestone::MotionCalCalibration sent_;
  Status status_ = Status::Idle;
  QString message_;
  bool offsets_ok_ = false, soft_iron_ok_ = false;
  bool offsets_seen_ = false, soft_iron_seen_ = false;
};

}  // namespace lodestone::models
