// BluetoothClassicSource: one QBluetoothSocket per connection attempt (a socket that failed is
// deleted, never reused), the Shimmer3 exchange driven by the device events the parser reports
// (acks, inquiry response, calibration read-out), so no code waits in a loop for an answer.
#include "bluetooth_classic_source.h"

#include <QBluetoothAddress>
#include <QBluetoothUuid>

namespace lodestone::sensors {

namespace sh = lodestone::shimmer3;
using lodestone::DeviceEventKind;

BluetoothClassicSource::BluetoothClassicSource(BluetoothClassicOptions options, QObject* parent)
    : ParsedStreamSource(parent), options_(std::move(options)) {
  setProtocol(options_.protocol);
  for (QTimer* t : {&connectTimer_, &commandTimer_, &reconnectTimer_}) t->setSingleShot(true);
  connect(&connectTimer_, &QTimer::timeout, this, &BluetoothClassicSource::onConnectTimeout);
  connect(&commandTimer_, &QTimer::timeout, this, &BluetoothClassicSource::onCommandTimeout);
  connect(&reconnectTimer_, &QTimer::timeout, this, [this] {
    if (!running_) return;
    setState(State::Connecting);
    openSocket();
  });
}

BluetoothClassicSource::~BluetoothClassicSource() {
  running_ = false;
  if (socket_) {
    socket_->disconnect(this);
    socket_->abort();
    delete socket_;
  }
}

QString BluetoothClassicSource::id() const { return QStringLiteral("bt:%1").arg(options_.address); }

bool BluetoothClassicSource::isShimmer() const {
  return options_.protocol && options_.protocol->kind == lodestone::ProtocolKind::Shimmer3;
}

QString BluetoothClassicSource::socketErrorMessage(QBluetoothSocket::SocketError error, const QString& address,
                                                   const QString& qtText) {
  QString m;
  switch (error) {
    case QBluetoothSocket::SocketError::HostNotFoundError:
      m = tr("Bluetooth device %1 is not known to this computer. Pair it first (`bluetoothctl pair %1`) or "
             "scan for it.").arg(address);
      break;
    case QBluetoothSocket::SocketError::ServiceNotFoundError:
      m = tr("%1 offers no serial port (SPP) service.").arg(address);
      break;
    case QBluetoothSocket::SocketError::RemoteHostClosedError:
      m = tr("%1 closed the connection.").arg(address);
      break;
    case QBluetoothSocket::SocketError::NetworkError:
      m = tr("The Bluetooth link to %1 failed (out of range or switched off?).").arg(address);
      break;
    case QBluetoothSocket::SocketError::MissingPermissionsError:
      m = tr("Lodestone is not allowed to use Bluetooth.");
      break;
    case QBluetoothSocket::SocketError::UnsupportedProtocolError:
      m = tr("This system does not support RFCOMM connections.");
      break;
    default:
      m = tr("Could not connect to %1 over Bluetooth.").arg(address);
      break;
  }
  if (!qtText.isEmpty()) m += QLatin1Char(' ') + tr("(Detail: %1)").arg(qtText);
  return m;
}

QString BluetoothClassicSource::stepName(Step step) {
  switch (step) {
    case Step::StopFirst:
    case Step::Stopping: return tr("stop streaming");
    case Step::Inquiry:
    case Step::Layout: return tr("inquiry");
    case Step::SetSensors: return tr("set sensors");
    case Step::SetRate: return tr("set sampling rate");
    case Step::Calibration: return tr("calibration read-out");
    case Step::Start: return tr("start streaming");
    case Step::None:
    case Step::Streaming: break;
  }
  return {};
}

void BluetoothClassicSource::start() {
  if (running_) return;
  if (QBluetoothAddress(options_.address).isNull()) {
    fail(tr("\"%1\" is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).").arg(options_.address));
    return;
  }
  running_ = true;
  everConnected_ = false;
  attempts_ = 0;
  setState(State::Connecting);
  openSocket();
}

void BluetoothClassicSource::stop() {
  running_ = false;
  reconnectTimer_.stop();
  if (socket_ && socket_->state() == QBluetoothSocket::SocketState::ConnectedState && isShimmer() &&
      step_ != Step::Stopping) {
    send(Step::Stopping, sh::stop_streaming_command());  // closed when the device acks
    return;
  }
  closeSocket();
  step_ = Step::None;
  if (state() != State::Error) setState(State::Disconnected);
}

bool BluetoothClassicSource::sendToDevice(const QByteArray& bytes) {
  if (!socket_ || socket_->state() != QBluetoothSocket::SocketState::ConnectedState) return false;
  return socket_->write(bytes) == bytes.size();
}

void BluetoothClassicSource::openSocket() {
  closeSocket();
  resetStream();
  step_ = Step::None;
  socket_ = new QBluetoothSocket(QBluetoothServiceInfo::RfcommProtocol, this);
  connect(socket_, &QBluetoothSocket::connected, this, &BluetoothClassicSource::onConnected);
  connect(socket_, &QBluetoothSocket::disconnected, this, &BluetoothClassicSource::onDisconnected);
  connect(socket_, &QBluetoothSocket::errorOccurred, this, &BluetoothClassicSource::onSocketError);
  connect(socket_, &QBluetoothSocket::readyRead, this, &BluetoothClassicSource::onReadyRead);
  connectTimer_.start(options_.connectTimeoutMs);
  // Qt's BlueZ backend registers a client profile and asks bluetoothd to connect it; the socket
  // becomes connected when bluetoothd hands over the RFCOMM file descriptor.
  socket_->connectToService(QBluetoothAddress(options_.address),
                            QBluetoothUuid(QBluetoothUuid::ServiceClassUuid::SerialPort), QIODevice::ReadWrite);
}

void BluetoothClassicSource::closeSocket() {
  connectTimer_.stop();
  commandTimer_.stop();
  if (!socket_) return;
  QBluetoothSocket* s = socket_;
  socket_ = nullptr;
  s->disconnect(this);
  s->abort();
  s->deleteLater();
}

void BluetoothClassicSource::onConnected() {
  connectTimer_.stop();
  if (everConnected_) countReconnect();
  everConnected_ = true;
  attempts_ = 0;
  if (isShimmer()) {
    // A device that kept streaming since an earlier session is stopped first, so the start-up
    // answers are not buried in data packets.
    send(Step::StopFirst, sh::stop_streaming_command());
  } else {
    step_ = Step::Streaming;
    setState(State::Streaming);
  }
}

void BluetoothClassicSource::onReadyRead() {
  if (socket_) ingest(socket_->readAll());
}

void BluetoothClassicSource::send(Step step, const sh::Command& command) {
  if (!socket_) return;
  step_ = step;
  socket_->write(reinterpret_cast<const char*>(command.data()), static_cast<qint64>(command.size()));
  commandTimer_.start(options_.commandTimeoutMs);
}

void BluetoothClassicSource::handleDeviceEvent(const lodestone::DeviceEvent& event) {
  const bool ack = event.kind == DeviceEventKind::Ack;
  const bool inquiry = event.kind == DeviceEventKind::InquiryResponse;
  switch (step_) {
    case Step::StopFirst:
      if (!ack) return;
      resetStream();  // drop whatever half packet preceded the ack
      send(Step::Inquiry, sh::inquiry_command());
      return;
    case Step::Inquiry:
      if (!inquiry) return;  // its ack comes first
      if (options_.shimmerSensors != 0)
        send(Step::SetSensors, sh::set_sensors_command(options_.shimmerSensors));
      else if (options_.shimmerRateHz > 0)
        send(Step::SetRate, sh::set_sampling_rate_command(options_.shimmerRateHz));
      else
        beginStreaming();
      return;
    case Step::SetSensors:
      if (!ack) return;
      if (options_.shimmerRateHz > 0)
        send(Step::SetRate, sh::set_sampling_rate_command(options_.shimmerRateHz));
      else
        send(Step::Layout, sh::inquiry_command());
      return;
    case Step::SetRate:
      if (ack) send(Step::Layout, sh::inquiry_command());  // the channel layout may have changed
      return;
    case Step::Layout:
      if (inquiry) beginStreaming();
      return;
    case Step::Calibration:
      if (event.kind == DeviceEventKind::CalibrationReadout) send(Step::Start, sh::start_streaming_command());
      return;
    case Step::Start:
      if (!ack) return;
      commandTimer_.stop();
      step_ = Step::Streaming;
      setState(State::Streaming);
      return;
    case Step::Stopping:
      if (!ack) return;
      closeSocket();
      step_ = Step::None;
      setState(State::Disconnected);
      return;
    case Step::None:
    case Step::Streaming:
      return;
  }
}

void BluetoothClassicSource::beginStreaming() {
  if (options_.shimmerReadCalibration)
    send(Step::Calibration, sh::get_all_calibration_command());
  else
    send(Step::Start, sh::start_streaming_command());
}

void BluetoothClassicSource::onCommandTimeout() {
  const Step step = step_;
  closeSocket();
  step_ = Step::None;
  if (step == Step::Stopping) {
    setState(State::Disconnected);
    return;
  }
  running_ = false;
  fail(tr("%1 did not answer the Shimmer3 \"%2\" command within %3 s. Is it a Shimmer3 with BtStream "
          "firmware (protocol=shimmer3)?")
           .arg(options_.address, stepName(step))
           .arg(options_.commandTimeoutMs / 1000.0));
}

void BluetoothClassicSource::onConnectTimeout() {
  const QString m = tr("No connection to %1 within %2 s. Is it switched on, in range and paired?")
                        .arg(options_.address)
                        .arg(options_.connectTimeoutMs / 1000.0);
  if (!everConnected_) {
    closeSocket();
    running_ = false;
    fail(m);
    return;
  }
  connectionLost(m);
}

void BluetoothClassicSource::onSocketError(QBluetoothSocket::SocketError error) {
  const QString m = socketErrorMessage(error, options_.address, socket_ ? socket_->errorString() : QString());
  if (!everConnected_ || !running_) {
    closeSocket();
    step_ = Step::None;
    running_ = false;
    fail(m);
    return;
  }
  connectionLost(m);
}

void BluetoothClassicSource::onDisconnected() {
  if (!running_ || step_ == Step::Stopping) {
    closeSocket();
    step_ = Step::None;
    if (state() != State::Error) setState(State::Disconnected);
    return;
  }
  connectionLost(tr("Lost the Bluetooth connection to %1.").arg(options_.address));
}

void BluetoothClassicSource::connectionLost(const QString& message) {
  closeSocket();
  step_ = Step::None;
  if (!running_) return;
  if (options_.maxReconnectAttempts >= 0 && attempts_ >= options_.maxReconnectAttempts) {
    running_ = false;
    fail(message + QLatin1Char(' ') + tr("Gave up after %n reconnection attempt(s).", nullptr, attempts_));
    return;
  }
  ++attempts_;
  setState(State::Disconnected);
  emit errorOccurred(message + QLatin1Char(' ') +
                     tr("Reconnecting in %1 s (attempt %2).").arg(options_.reconnectDelayMs / 1000.0).arg(attempts_));
  emit reconnectScheduled(attempts_, options_.reconnectDelayMs);
  reconnectTimer_.start(options_.reconnectDelayMs);
}

}  // namespace lodestone::sensors
