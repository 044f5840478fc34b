// SerialSource: open, configure 8N1 without flow control, assert DTR (native-USB Arduinos send
// nothing without it), stream. On pseudo-terminals the modem-line ioctls fail with
// UnsupportedOperationError and the error sticks in QSerialPort, so it is cleared, not fatal.
#include "serial_source.h"

#include <algorithm>

#include <QCoreApplication>
#include <QSerialPortInfo>

namespace lodestone::sensors {

QString SerialPortEntry::label() const {
  QString s = name;
  if (!description.isEmpty()) s += QStringLiteral(" - ") + description;
  if (!serialNumber.isEmpty()) s += QCoreApplication::translate("lodestone::sensors::SerialSource", " (SN %1)").arg(serialNumber);
  return s;
}

SerialSource::SerialSource(const QString& path, qint32 baud, QObject* parent)
    : ParsedStreamSource(parent), path_(path), baud_(baud) {
  retry_.setSingleShot(true);
  connect(&retry_, &QTimer::timeout, this, &SerialSource::tryReconnect);
  connect(&port_, &QSerialPort::readyRead, this, &SerialSource::onReadyRead);
  connect(&port_, &QSerialPort::errorOccurred, this, &SerialSource::onPortError);
}

SerialSource::~SerialSource() {
  wanted_ = false;
  retry_.stop();
  if (port_.isOpen()) port_.close();
}

void SerialSource::setBaudRate(qint32 baud) {
  baud_ = baud;
  if (port_.isOpen() && !port_.setBaudRate(baud_))
    emit errorOccurred(tr("%1 does not accept %2 baud: %3").arg(path_).arg(baud_).arg(port_.errorString()));
}

void SerialSource::setReconnectDelays(int first_ms, int max_ms) {
  first_delay_ms_ = std::max(1, first_ms);
  max_delay_ms_ = std::max(first_delay_ms_, max_ms);
}

bool SerialSource::openPort(QString* reason) {
  port_.setPortName(path_);
  opening_ = true;
  const bool ok = port_.open(QIODevice::ReadWrite);
  opening_ = false;
  if (!ok) {
    *reason = port_.errorString();
    port_.clearError();
    return false;
  }
  const bool configured = port_.setBaudRate(baud_) && port_.setDataBits(QSerialPort::Data8) &&
                          port_.setParity(QSerialPort::NoParity) && port_.setStopBits(QSerialPort::OneStop) &&
                          port_.setFlowControl(QSerialPort::NoFlowControl);
  if (!configured) {
    *reason = tr("cannot set %1 baud 8N1: %2").arg(baud_).arg(port_.errorString());
    port_.close();
    port_.clearError();
    return false;
  }
  if (!port_.setDataTerminalReady(true)) port_.clearError();  // a pty has no modem lines
  return true;
}

void SerialSource::start() {
  if (wanted_ && port_.isOpen()) return;
  wanted_ = true;
  attempt_ = 0;
  retry_.stop();
  setState(State::Connecting);
  QString reason;
  if (!openPort(&reason)) {
    wanted_ = false;
    fail(tr("Cannot open %1: %2").arg(path_, reason));
    return;
  }
  resetStream();
  setState(State::Streaming);
}

void SerialSource::stop() {
  wanted_ = false;
  retry_.stop();
  if (port_.isOpen()) port_.close();
  port_.clearError();
  setState(State::Disconnected);
}

bool SerialSource::sendToDevice(const QByteArray& bytes) {
  if (!port_.isOpen()) return false;
  return port_.write(bytes) == bytes.size();
}

void SerialSource::onReadyRead() { ingest(port_.readAll()); }

void SerialSource::onPortError(QSerialPort::SerialPortError error) {
  if (opening_ || error == QSerialPort::NoError) return;
  if (error == QSerialPort::UnsupportedOperationError) {  // modem lines on a pty
    port_.clearError();
    return;
  }
  const QString reason = port_.errorString();
  port_.clearError();
  if (error == QSerialPort::ResourceError || error == QSerialPort::ReadError) {
    // Unplugged (ResourceError), or the far end of a pty closed, which reads as end-of-file and
    // comes as ReadError with a stale errno, again on every notification: the descriptor is dead.
    onDisconnected(error == QSerialPort::ReadError ? tr("the device stopped answering reads") : reason);
    return;
  }
  emit errorOccurred(tr("%1: %2").arg(path_, reason));
}

void SerialSource::onDisconnected(const QString& reason) {
  if (port_.isOpen()) port_.close();
  port_.clearError();
  resetStream();
  setState(State::Disconnected);
  if (!wanted_ || !reconnect_) {
    emit errorOccurred(tr("%1 disconnected: %2").arg(path_, reason));
    return;
  }
  emit errorOccurred(tr("%1 disconnected (%2); reconnecting.").arg(path_, reason));
  attempt_ = 0;
  tryReconnect();
}

void SerialSource::tryReconnect() {
  if (!wanted_) return;
  if (attempt_ > 0) {  // attempt 0 only schedules: the device needs a moment to come back
    QString reason;
    if (openPort(&reason)) {
      attempt_ = 0;
      countReconnect();
      setState(State::Streaming);
      return;
    }
  }
  ++attempt_;
  const int shift = std::min(attempt_ - 1, 16);
  const int delay = static_cast<int>(std::min<qint64>(static_cast<qint64>(first_delay_ms_) << shift, max_delay_ms_));
  retry_.start(delay);  // the state stays Disconnected while waiting
  emit reconnectScheduled(attempt_, delay);
}

QList<SerialPortEntry> SerialSource::availablePorts() {
  QList<SerialPortEntry> out;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    SerialPortEntry e;
    e.path = info.systemLocation();
    e.name = info.portName();
    e.description = info.description();
    e.manufacturer = info.manufacturer();
    e.serialNumber = info.serialNumber();
    if (info.hasVendorIdentifier()) e.vendorId = info.vendorIdentifier();
    if (info.hasProductIdentifier()) e.productId = info.productIdentifier();
    out.push_back(e);
  }
  return out;
}

}  // namespace lodestone::sensors
