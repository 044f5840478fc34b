// BluetoothScanner: one QBluetoothDeviceDiscoveryAgent per scan (created at start, so an adapter
// plugged in or powered on since the last scan is found), bounded by our own timer because BlueZ
// runs classic inquiry until it is told to stop.
#include "bluetooth_scanner.h"

#include <QBluetoothDeviceInfo>
#include <QBluetoothLocalDevice>
#include <QBluetoothUuid>

#include "protocols/ble_uuids.h"

namespace lodestone::sensors {

namespace {

QBluetoothUuid uuidOf(std::string_view text) {
  return QBluetoothUuid(QString::fromLatin1(text.data(), static_cast<qsizetype>(text.size())));
}

}  // namespace

BluetoothDeviceEntry BluetoothDeviceEntry::fromInfo(const QBluetoothDeviceInfo& info) {
  BluetoothDeviceEntry e;
  e.name = info.name();
  e.address = info.address().toString();
  if (info.rssi() != 0) e.rssi = info.rssi();  // Qt reports 0 for "not known"
  const auto config = info.coreConfigurations();
  e.lowEnergy = config.testFlag(QBluetoothDeviceInfo::LowEnergyCoreConfiguration);
  e.classic = config.testFlag(QBluetoothDeviceInfo::BaseRateCoreConfiguration);
  const QList<QBluetoothUuid> uuids = info.serviceUuids();
  e.serialPort = uuids.contains(QBluetoothUuid(QBluetoothUuid::ServiceClassUuid::SerialPort));
  e.thingyMotion = uuids.contains(uuidOf(ble::kThingyMotionService));
  e.nordicUart = uuids.contains(uuidOf(ble::kNordicUartService));
  e.scienceJournal = uuids.contains(uuidOf(ble::kScienceJournalService));
  return e;
}

QString BluetoothDeviceEntry::suggestedUri() const {
  if (thingyMotion) return QStringLiteral("ble:%1?profile=thingy52").arg(address);
  if (scienceJournal) return QStringLiteral("ble:%1?profile=sciencejournal").arg(address);
  if (nordicUart) return QStringLiteral("ble:%1?profile=nus").arg(address);
  if (serialPort) {
    if (name.contains(QLatin1String("shimmer"), Qt::CaseInsensitive))
      return QStringLiteral("bt:%1?protocol=shimmer3").arg(address);
    return QStringLiteral("bt:%1").arg(address);
  }
  return {};
}

BluetoothScanner::BluetoothScanner(QObject* parent) : QObject(parent) {
  timeout_.setSingleShot(true);
  connect(&timeout_, &QTimer::timeout, this, &BluetoothScanner::stop);
}

BluetoothScanner::~BluetoothScanner() {
  if (agent_) agent_->stop();
}

QString BluetoothScanner::errorMessage(QBluetoothDeviceDiscoveryAgent::Error error, const QString& qtText) {
  QString message;
  switch (error) {
    case QBluetoothDeviceDiscoveryAgent::PoweredOffError:
      message = tr("Bluetooth is off. Turn it on (system settings, or `bluetoothctl power on`) and scan again.");
      break;
    case QBluetoothDeviceDiscoveryAgent::InvalidBluetoothAdapterError:
      message = tr("No Bluetooth adapter found. Plug one in, or check that it is not blocked (`rfkill list`).");
      break;
    case QBluetoothDeviceDiscoveryAgent::InputOutputError:
      message = tr("Cannot talk to the Bluetooth service. Check that bluetoothd is running "
                   "(`systemctl status bluetooth`).");
      break;
    case QBluetoothDeviceDiscoveryAgent::MissingPermissionsError:
      message = tr("Lodestone is not allowed to use Bluetooth. Grant the Bluetooth permission and scan again.");
      break;
    case QBluetoothDeviceDiscoveryAgent::LocationServiceTurnedOffError:
      message = tr("Bluetooth scanning needs the location service, which is off.");
      break;
    case QBluetoothDeviceDiscoveryAgent::UnsupportedPlatformError:
    case QBluetoothDeviceDiscoveryAgent::UnsupportedDiscoveryMethod:
      message = tr("Bluetooth discovery is not supported on this system.");
      break;
    case QBluetoothDeviceDiscoveryAgent::NoError:
    case QBluetoothDeviceDiscoveryAgent::UnknownError:
    default:
      message = tr("Bluetooth discovery failed.");
      break;
  }
  if (!qtText.isEmpty()) message += QLatin1Char(' ') + tr("(Detail: %1)").arg(qtText);
  return message;
}

void BluetoothScanner::start(int timeoutMs) {
  stop();
  devices_.clear();
  if (QBluetoothLocalDevice::allDevices().isEmpty()) {
    emit errorOccurred(errorMessage(QBluetoothDeviceDiscoveryAgent::InvalidBluetoothAdapterError, {}));
    emit finished();
    return;
  }
  agent_ = new QBluetoothDeviceDiscoveryAgent(this);
  agent_->setLowEnergyDiscoveryTimeout(timeoutMs);
  connect(agent_, &QBluetoothDeviceDiscoveryAgent::deviceDiscovered, this, &BluetoothScanner::onDiscovered);
  connect(agent_, &QBluetoothDeviceDiscoveryAgent::deviceUpdated, this,
          [this](const QBluetoothDeviceInfo& info, QBluetoothDeviceInfo::Fields) { onDiscovered(info); });
  connect(agent_, &QBluetoothDeviceDiscoveryAgent::errorOccurred, this, &BluetoothScanner::onAgentError);
  connect(agent_, &QBluetoothDeviceDiscoveryAgent::finished, this, &BluetoothScanner::finish);
  connect(agent_, &QBluetoothDeviceDiscoveryAgent::canceled, this, &BluetoothScanner::finish);
  timeout_.start(timeoutMs);
  agent_->start(QBluetoothDeviceDiscoveryAgent::ClassicMethod | QBluetoothDeviceDiscoveryAgent::LowEnergyMethod);
}

void BluetoothScanner::stop() {
  timeout_.stop();
  if (!agent_) return;
  if (agent_->isActive())
    agent_->stop();  // emits canceled() -> finish()
  else
    finish();
}

void BluetoothScanner::onDiscovered(const QBluetoothDeviceInfo& info) {
  BluetoothDeviceEntry entry = BluetoothDeviceEntry::fromInfo(info);
  for (int i = 0; i < devices_.size(); ++i) {
    if (devices_[i].address != entry.address) continue;
    if (!entry.rssi) entry.rssi = devices_[i].rssi;
    if (entry.name.isEmpty()) entry.name = devices_[i].name;
    devices_[i] = entry;
    emit deviceUpdated(i);
    return;
  }
  devices_.append(entry);
  emit deviceFound(static_cast<int>(devices_.size() - 1));
}

void BluetoothScanner::onAgentError(QBluetoothDeviceDiscoveryAgent::Error error) {
  const QString text = agent_ ? agent_->errorString() : QString();
  emit errorOccurred(errorMessage(error, text));
  finish();
}

void BluetoothScanner::finish() {
  if (!agent_) return;
  timeout_.stop();
  agent_->disconnect(this);
  agent_->deleteLater();
  agent_ = nullptr;
  emit finished();
}

}  // namespace lodestone::sensors
