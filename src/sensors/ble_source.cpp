// BleSource: one QLowEnergyController per connection attempt. Every step continues from a Qt
// signal (connected, discoveryFinished, service state RemoteServiceDiscovered), each notification
// goes to the parser as one packet (Thingy:52, GATT values) or as a chunk of a text stream (UART).
#include "ble_source.h"

#include <stdexcept>

#include <QBluetoothDeviceInfo>
#include <QLowEnergyCharacteristic>
#include <QLowEnergyDescriptor>

#include "protocols/ble_uuids.h"
#include "protocols/thingy52_decoder.h"

namespace lodestone::sensors {

namespace {

QBluetoothUuid uuidOf(std::string_view text) {
  return QBluetoothUuid(QString::fromLatin1(text.data(), static_cast<qsizetype>(text.size())));
}

lodestone::ProtocolOptions protocolFor(const BleOptions& o, bool* detect) {
  lodestone::ProtocolOptions p;
  *detect = false;
  switch (o.profile) {
    case BleProfile::Thingy52: p.kind = lodestone::ProtocolKind::Thingy52; break;
    case BleProfile::GattValues:
      p.kind = lodestone::ProtocolKind::GattValues;
      p.gatt = o.gatt;
      if (o.gatt.characteristic_uuid.empty())
        throw std::invalid_argument("the generic GATT profile needs a characteristic UUID");
      break;
    case BleProfile::NordicUart:
      if (!o.lineProtocol) {
        *detect = true;
        break;
      }
      if (!lodestone::is_line_protocol(o.lineProtocol->kind))
        throw std::invalid_argument("the Nordic UART Service carries text lines, not a binary protocol");
      p = *o.lineProtocol;
      break;
  }
  return p;
}

}  // namespace

BleSource::BleSource(BleOptions options, QObject* parent) : ParsedStreamSource(parent), options_(std::move(options)) {
  bool detect = false;
  const lodestone::ProtocolOptions p = protocolFor(options_, &detect);
  setProtocol(detect ? std::nullopt : std::optional(p));
  for (QTimer* t : {&connectTimer_, &reconnectTimer_}) t->setSingleShot(true);
  connect(&connectTimer_, &QTimer::timeout, this, [this] {
    const QString m = tr("No BLE connection to %1 within %2 s. Is it switched on and in range?")
                          .arg(options_.address)
                          .arg(options_.connectTimeoutMs / 1000.0);
    if (everConnected_)
      connectionLost(m);
    else
      giveUp(m);
  });
  connect(&reconnectTimer_, &QTimer::timeout, this, [this] {
    if (!running_) return;
    setState(State::Connecting);
    openController();
  });
}

BleSource::~BleSource() {
  running_ = false;
  closeController();  // a connected controller finishes disconnecting on its own
}

QString BleSource::id() const { return QStringLiteral("ble:%1").arg(options_.address); }

QBluetoothUuid BleSource::serviceUuid() const {
  switch (options_.profile) {
    case BleProfile::Thingy52: return uuidOf(ble::kThingyMotionService);
    case BleProfile::NordicUart: return uuidOf(ble::kNordicUartService);
    case BleProfile::GattValues:
      return options_.gatt.service_uuid.empty() ? QBluetoothUuid() : uuidOf(options_.gatt.service_uuid);
  }
  return {};
}

QBluetoothUuid BleSource::notifyUuid() const {
  switch (options_.profile) {
    case BleProfile::Thingy52: return uuidOf(ble::kThingyRawData);
    case BleProfile::NordicUart: return uuidOf(ble::kNordicUartTx);
    case BleProfile::GattValues: return uuidOf(options_.gatt.characteristic_uuid);
  }
  return {};
}

QString BleSource::controllerErrorMessage(QLowEnergyController::Error error, const QString& address,
                                          const QString& qtText) {
  QString m;
  switch (error) {
    case QLowEnergyController::UnknownRemoteDeviceError:
      m = tr("BLE device %1 is not known to this computer. Scan for it first.").arg(address);
      break;
    case QLowEnergyController::InvalidBluetoothAdapterError:
      m = tr("No usable Bluetooth adapter (is Bluetooth on?).");
      break;
    case QLowEnergyController::ConnectionError:
      m = tr("Could not connect to %1 (out of range, switched off, connected to another host, or Bluetooth "
             "is off).").arg(address);
      break;
    case QLowEnergyController::RemoteHostClosedError:
      m = tr("%1 closed the connection.").arg(address);
      break;
    case QLowEnergyController::AuthorizationError:
      m = tr("%1 refused access (pairing needed?).").arg(address);
      break;
    case QLowEnergyController::MissingPermissionsError:
      m = tr("Lodestone is not allowed to use Bluetooth.");
      break;
    default:
      m = tr("The BLE connection to %1 failed.").arg(address);
      break;
  }
  if (!qtText.isEmpty()) m += QLatin1Char(' ') + tr("(Detail: %1)").arg(qtText);
  return m;
}

void BleSource::start() {
  if (running_) return;
  if (QBluetoothAddress(options_.address).isNull()) {
    fail(tr("\"%1\" is not a Bluetooth address (expected AA:BB:CC:DD:EE:FF).").arg(options_.address));
    return;
  }
  running_ = true;
  everConnected_ = false;
  attempts_ = 0;
  setState(State::Connecting);
  openController();
}

void BleSource::stop() {
  running_ = false;
  reconnectTimer_.stop();
  closeController();
  if (state() != State::Error) setState(State::Disconnected);
}

bool BleSource::sendToDevice(const QByteArray& bytes) {
  if (options_.profile != BleProfile::NordicUart || !service_ || state() != State::Streaming) return false;
  const QLowEnergyCharacteristic rx = service_->characteristic(uuidOf(ble::kNordicUartRx));
  if (!rx.isValid()) return false;
  const auto mode = (rx.properties() & QLowEnergyCharacteristic::WriteNoResponse)
                        ? QLowEnergyService::WriteWithoutResponse
                        : QLowEnergyService::WriteWithResponse;
  constexpr qsizetype kChunk = 20;  // the ATT payload at the default MTU
  for (qsizetype i = 0; i < bytes.size(); i += kChunk) service_->writeCharacteristic(rx, bytes.mid(i, kChunk), mode);
  return true;
}

void BleSource::openController() {
  closeController();
  resetStream();
  QBluetoothDeviceInfo info(QBluetoothAddress(options_.address), QString(), 0);
  info.setCoreConfigurations(QBluetoothDeviceInfo::LowEnergyCoreConfiguration);
  controller_ = QLowEnergyController::createCentral(info, this);
  if (options_.randomAddress) controller_->setRemoteAddressType(QLowEnergyController::RandomAddress);
  connect(controller_, &QLowEnergyController::connected, this, &BleSource::onConnected);
  connect(controller_, &QLowEnergyController::disconnected, this, &BleSource::onDisconnected);
  connect(controller_, &QLowEnergyController::errorOccurred, this, &BleSource::onControllerError);
  connect(controller_, &QLowEnergyController::discoveryFinished, this, &BleSource::onDiscoveryFinished);
  connectTimer_.start(options_.connectTimeoutMs);
  controller_->connectToDevice();
}

void BleSource::closeController() {
  connectTimer_.stop();
  candidates_.clear();
  if (service_) {
    service_->disconnect(this);
    service_->deleteLater();
    service_ = nullptr;
  }
  if (!controller_) return;
  QLowEnergyController* c = controller_;
  controller_ = nullptr;
  c->disconnect(this);
  if (c->state() == QLowEnergyController::UnconnectedState) {
    c->deleteLater();
    return;
  }
  // Delete once BlueZ confirmed the disconnection (Qt warns about controllers deleted while
  // connected); unparented, so it may outlive this source.
  c->setParent(nullptr);
  connect(c, &QLowEnergyController::stateChanged, c, [c](QLowEnergyController::ControllerState s) {
    if (s == QLowEnergyController::UnconnectedState) c->deleteLater();
  });
  QTimer::singleShot(5000, c, &QObject::deleteLater);
  c->disconnectFromDevice();
}

void BleSource::onConnected() {
  if (controller_) controller_->discoverServices();
}

void BleSource::onDiscoveryFinished() {
  if (!controller_) return;
  const QList<QBluetoothUuid> services = controller_->services();
  const QBluetoothUuid target = serviceUuid();
  if (target.isNull()) {
    candidates_ = services;
  } else if (services.contains(target)) {
    candidates_ = {target};
  } else {
    giveUp(tr("%1 has no service %2. Is it the right device and profile?")
               .arg(options_.address, target.toString(QUuid::WithoutBraces)));
    return;
  }
  inspectNextService();
}

void BleSource::inspectNextService() {
  if (service_) {
    service_->disconnect(this);
    service_->deleteLater();
    service_ = nullptr;
  }
  if (candidates_.isEmpty()) {
    giveUp(tr("No service of %1 has the characteristic %2.")
               .arg(options_.address, notifyUuid().toString(QUuid::WithoutBraces)));
    return;
  }
  service_ = controller_->createServiceObject(candidates_.takeFirst(), this);
  if (!service_) {
    inspectNextService();
    return;
  }
  connect(service_, &QLowEnergyService::stateChanged, this, &BleSource::onServiceState);
  connect(service_, &QLowEnergyService::errorOccurred, this, &BleSource::onServiceError);
  connect(service_, &QLowEnergyService::characteristicChanged, this, &BleSource::onCharacteristicChanged);
  service_->discoverDetails();
}

void BleSource::onServiceState(QLowEnergyService::ServiceState s) {
  if (s != QLowEnergyService::RemoteServiceDiscovered || !service_) return;
  const QLowEnergyCharacteristic ch = service_->characteristic(notifyUuid());
  if (!ch.isValid()) {
    if (serviceUuid().isNull()) {
      inspectNextService();  // searching every service
      return;
    }
    giveUp(tr("The service %1 of %2 has no characteristic %3.")
               .arg(serviceUuid().toString(QUuid::WithoutBraces), options_.address,
                    notifyUuid().toString(QUuid::WithoutBraces)));
    return;
  }
  const bool notify = ch.properties().testFlag(QLowEnergyCharacteristic::Notify);
  const bool indicate = ch.properties().testFlag(QLowEnergyCharacteristic::Indicate);
  const QLowEnergyDescriptor cccd = ch.clientCharacteristicConfiguration();
  if ((!notify && !indicate) || !cccd.isValid()) {
    giveUp(tr("The characteristic %1 of %2 cannot notify.").arg(notifyUuid().toString(QUuid::WithoutBraces),
                                                                 options_.address));
    return;
  }
  candidates_.clear();
  if (options_.profile == BleProfile::Thingy52 && options_.thingyMotionHz > 0) configureThingy();
  service_->writeDescriptor(cccd, notify ? QLowEnergyCharacteristic::CCCDEnableNotification
                                         : QLowEnergyCharacteristic::CCCDEnableIndication);
  connectTimer_.stop();
  if (everConnected_) countReconnect();
  everConnected_ = true;
  attempts_ = 0;
  setState(State::Streaming);
}

void BleSource::configureThingy() {
  const QLowEnergyCharacteristic cfg = service_->characteristic(uuidOf(ble::kThingyMotionConfig));
  if (!cfg.isValid() || !(cfg.properties() & QLowEnergyCharacteristic::Write)) {
    emit notificationWarning(tr("%1 has no writable motion configuration; its raw-data rate is left as it is.")
                                 .arg(options_.address));
    return;
  }
  // Keep the device's other settings (read during service discovery); only the frequency changes.
  QByteArray value = cfg.value();
  if (value.size() != 9) {
    const auto defaults = thingy52_motion_config_bytes({});
    value = QByteArray(reinterpret_cast<const char*>(defaults.data()), static_cast<qsizetype>(defaults.size()));
  }
  const auto hz = static_cast<std::uint16_t>(options_.thingyMotionHz);
  value[6] = static_cast<char>(hz & 0xFF);
  value[7] = static_cast<char>(hz >> 8);
  service_->writeCharacteristic(cfg, value);
}

void BleSource::onServiceError(QLowEnergyService::ServiceError e) {
  if (e == QLowEnergyService::DescriptorWriteError) {
    emit notificationWarning(tr("Enabling notifications on %1 reported an error; waiting for data anyway.")
                                 .arg(options_.address));
    return;
  }
  if (e == QLowEnergyService::CharacteristicWriteError) {
    emit errorOccurred(tr("Writing to %1 failed.").arg(options_.address));
    return;
  }
  if (state() != State::Streaming) {
    const QString m = tr("Service discovery on %1 failed.").arg(options_.address);
    if (everConnected_)
      connectionLost(m);
    else
      giveUp(m);
  }
}

void BleSource::onCharacteristicChanged(const QLowEnergyCharacteristic& c, const QByteArray& value) {
  if (c.uuid() == notifyUuid()) ingest(value);
}

void BleSource::onControllerError(QLowEnergyController::Error error) {
  const QString m = controllerErrorMessage(error, options_.address, controller_ ? controller_->errorString() : QString());
  if (everConnected_ && running_)
    connectionLost(m);
  else
    giveUp(m);
}

void BleSource::onDisconnected() {
  if (!running_) {
    closeController();
    if (state() != State::Error) setState(State::Disconnected);
    return;
  }
  if (!everConnected_) {
    giveUp(tr("%1 disconnected during service discovery.").arg(options_.address));
    return;
  }
  connectionLost(tr("Lost the BLE connection to %1.").arg(options_.address));
}

void BleSource::giveUp(const QString& message) {
  closeController();
  running_ = false;
  fail(message);
}

void BleSource::connectionLost(const QString& message) {
  closeController();
  if (!running_) return;
  if (options_.maxReconnectAttempts >= 0 && attempts_ >= options_.maxReconnectAttempts) {
    giveUp(message + QLatin1Char(' ') + tr("Gave up after %n reconnection attempt(s).", nullptr, attempts_));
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
