// Bluetooth device discovery for the Sensor page: classic and LE devices with name, address, signal
// strength and the magnetometer services Lodestone can use (SPP, Thingy:52 motion, Nordic UART),
// plus the source URI to open each with. Discovery failures come back as sentences a surveyor can
// act on ("Bluetooth is off"), not Qt enum names.
#pragma once

#include <optional>

#include <QBluetoothDeviceDiscoveryAgent>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

class QBluetoothDeviceInfo;

namespace lodestone::sensors {

struct BluetoothDeviceEntry {
  QString name;
  QString address;               // "AA:BB:CC:DD:EE:FF"
  std::optional<int> rssi;       // dBm, when the adapter reported one
  bool classic = false;          // Bluetooth Classic (BR/EDR)
  bool lowEnergy = false;
  bool serialPort = false;       // offers SPP (00001101-...): Shimmer3 and serial bridges
  bool thingyMotion = false;     // Nordic Thingy:52 motion service
  bool nordicUart = false;       // Nordic UART Service: text lines over BLE
  bool scienceJournal = false;   // Arduino Science Journal (3 x float32 uT)

  // The source URI that opens this device with the best guess of its protocol: a Thingy:52 as
  // "ble:ADDR?profile=thingy52", a UART peripheral as "ble:ADDR?profile=nus", an SPP device as
  // "bt:ADDR?protocol=shimmer3" when its name says Shimmer, else "bt:ADDR" (protocol detected);
  // empty when the device offers nothing Lodestone reads.
  QString suggestedUri() const;
  static BluetoothDeviceEntry fromInfo(const QBluetoothDeviceInfo& info);
};

class BluetoothScanner : public QObject {
  Q_OBJECT

 public:
  explicit BluetoothScanner(QObject* parent = nullptr);
  ~BluetoothScanner() override;

  // Scans classic and LE for timeoutMs, then emits finished(). The list is cleared first. An
  // error (no adapter, Bluetooth off) is emitted as errorOccurred() followed by finished().
  void start(int timeoutMs = 10000);
  void stop();
  bool isActive() const { return agent_ != nullptr; }
  const QList<BluetoothDeviceEntry>& devices() const { return devices_; }

  // A message for a discovery error; qtText is Qt's own error string, appended for detail.
  static QString errorMessage(QBluetoothDeviceDiscoveryAgent::Error error, const QString& qtText);

 signals:
  // A device seen for the first time (index in devices()) or seen again with new details.
  void deviceFound(int index);
  void deviceUpdated(int index);
  void finished();
  void errorOccurred(const QString& message);

 private:
  void onDiscovered(const QBluetoothDeviceInfo& info);
  void onAgentError(QBluetoothDeviceDiscoveryAgent::Error error);
  void finish();

  QPointer<QBluetoothDeviceDiscoveryAgent> agent_;
  QTimer timeout_;
  QList<BluetoothDeviceEntry> devices_;
};

}  // namespace lodestone::sensors
