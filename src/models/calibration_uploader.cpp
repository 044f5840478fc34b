// CalibrationUploader: packet, send, echo comparison and timeout.
#include "calibration_uploader.h"

#include <stdexcept>

#include <QByteArray>
#include <QMetaMethod>

#include "calibration/device_calibration.h"
#include "parsed_stream_source.h"

namespace lodestone::models {

namespace {
// The echo signal of parsing sources (sensors/ParsedStreamSource). Looked up by name so any source
// that carries echoes, and only such a source, can confirm an upload.
constexpr const char* kEchoSignal = "calibrationEchoReceived(lodestone::CalibrationEcho)";
}  // namespace

CalibrationUploader::CalibrationUploader(QObject* parent) : QObject(parent) {
  timeout_.setSingleShot(true);
  timeout_.setInterval(kDefaultTimeoutMs);
  connect(&timeout_, &QTimer::timeout, this, &CalibrationUploader::onTimeout);
}

bool CalibrationUploader::canConfirm(const sensors::SampleSource* source) {
  if (!source || source->metaObject()->indexOfSignal(kEchoSignal) < 0) return false;
  // A byte transport echoes only when it speaks MotionCal's protocol (not a Shimmer or a VectorNav).
  if (const auto* parsed = qobject_cast<const sensors::ParsedStreamSource*>(source))
    return parsed->activeProtocol() == lodestone::ProtocolKind::MotionCal;
  return true;
}

void CalibrationUploader::detach() {
  if (echo_) disconnect(echo_);
  echo_ = {};
  source_ = nullptr;
  timeout_.stop();
}

bool CalibrationUploader::send(sensors::SampleSource* source, const lodestone::Calibration& calibration) {
  detach();
  offsets_ok_ = soft_iron_ok_ = offsets_seen_ = soft_iron_seen_ = false;
  if (!canConfirm(source)) {
    setStatus(Status::Failed, tr("This sensor does not report its calibration back (it is no MotionCal-firmware "
                                 "device), so a calibration sent to it could not be confirmed."));
    return false;
  }
  sent_ = lodestone::to_motioncal(calibration);
  QByteArray bytes;
  try {
    const auto packet = lodestone::build_motioncal_calibration_packet(sent_);
    bytes = QByteArray(reinterpret_cast<const char*>(packet.data()), static_cast<qsizetype>(packet.size()));
  } catch (const std::invalid_argument& e) {
    setStatus(Status::Failed, tr("The calibration cannot be sent: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  const QMetaMethod signal = source->metaObject()->method(source->metaObject()->indexOfSignal(kEchoSignal));
  const QMetaMethod slot = metaObject()->method(metaObject()->indexOfSlot("onCalibrationEcho(lodestone::CalibrationEcho)"));
  source_ = source;
  echo_ = connect(source, signal, this, slot);
  // Listen first: a fast device may echo before sendToDevice returns.
  if (!source->sendToDevice(bytes)) {
    detach();
    setStatus(Status::Failed, tr("The calibration could not be written to %1 (is it connected?).").arg(source->id()));
    return false;
  }
  timeout_.start();
  setStatus(Status::Waiting, tr("Sent %1 bytes; waiting for the device to echo its new calibration\u2026")
                                 .arg(bytes.size()));
  return true;
}

void CalibrationUploader::cancel() {
  if (status_ != Status::Waiting) return;
  detach();
  setStatus(Status::Idle, tr("Sending cancelled."));
}

void CalibrationUploader::onCalibrationEcho(const lodestone::CalibrationEcho& echo) {
  if (status_ != Status::Waiting) return;
  if (echo.kind == lodestone::CalibrationEcho::Kind::Offsets) {
    offsets_seen_ = true;
    offsets_ok_ = lodestone::offsets_echo_matches(sent_, echo);
  } else {
    soft_iron_seen_ = true;
    soft_iron_ok_ = lodestone::soft_iron_echo_matches(sent_, echo);
  }
  if (offsets_ok_ && soft_iron_ok_) {
    detach();
    setStatus(Status::Confirmed, tr("The device confirmed the calibration (its Cal1 and Cal2 echo match what was sent)."));
  }
}

void CalibrationUploader::onTimeout() {
  if (status_ != Status::Waiting) return;
  detach();
  if (offsets_seen_ || soft_iron_seen_) {
    QString which;
    if (!offsets_ok_) which = tr("offsets (Cal1)");
    if (!soft_iron_ok_) which += (which.isEmpty() ? QString() : tr(" and ")) + tr("soft-iron matrix (Cal2)");
    setStatus(Status::Mismatch, tr("The device echoed a different calibration: its %1 do not match what was sent. "
                                   "The device may not have stored it; send again.").arg(which));
  } else {
    setStatus(Status::TimedOut, tr("No calibration echo from the device within %1 s; it may not have stored "
                                   "the calibration.").arg(timeout_.interval() / 1000.0));
  }
}

void CalibrationUploader::setStatus(Status s, const QString& message) {
  status_ = s;
  message_ = message;
  emit statusChanged(s);
}

}  // namespace lodestone::models
