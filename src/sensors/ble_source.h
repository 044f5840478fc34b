// A magnetometer over Bluetooth Low Energy, as a GATT central: the Nordic Thingy:52 motion raw
// data, the Nordic UART Service carrying any line protocol (lines are reassembled across the
// ~20-byte notifications by the line parser), or a generic notify characteristic of N values
// named by UUIDs. Signal-driven: connect, discover services, discover the chosen service, enable
// notifications through the CCCD, stream; an unexpected disconnect goes to Disconnected and
// reconnects.
#pragma once

#include <optional>

#include <QBluetoothUuid>
#include <QLowEnergyController>
#include <QLowEnergyService>
#include <QPointer>
#include <QTimer>

#include "parsed_stream_source.h"

namespace lodestone::sensors {

enum class BleProfile { Thingy52, NordicUart, GattValues };

struct BleOptions {
  QString address;
  BleProfile profile = BleProfile::Thingy52;
  // NordicUart: the line protocol (nullopt: detected from the first lines). GattValues: ignored;
  // the characteristic and its layout are in `gatt` (an empty service UUID searches every service).
  std::optional<lodestone::ProtocolOptions> lineProtocol;
  lodestone::GattValuesOptions gatt;
  // Thingy52: the raw-data rate (motion processing frequency, 1..200 Hz) written to the motion
  // configuration before notifications are enabled; 0 leaves the device's setting.
  int thingyMotionHz = 0;
  bool randomAddress = false;    // many peripherals (a Thingy:52) advertise a random static address
  int connectTimeoutMs = 20000;  // connect + service discovery
  int reconnectDelayMs = 2000;
  int maxReconnectAttempts = 30;  // then the Error state; negative retries forever
};

class BleSource : public ParsedStreamSource {
  Q_OBJECT

 public:
  explicit BleSource(BleOptions options, QObject* parent = nullptr);
  ~BleSource() override;

  QString id() const override;  // "ble:AA:BB:CC:DD:EE:FF"
  void start() override;
  void stop() override;
  // Nordic UART only: writes to the RX characteristic (in ATT-sized pieces).
  bool sendToDevice(const QByteArray& bytes) override;

  const BleOptions& options() const { return options_; }
  QBluetoothUuid serviceUuid() const;  // null for GattValues without a service UUID
  QBluetoothUuid notifyUuid() const;
  static QString controllerErrorMessage(QLowEnergyController::Error error, const QString& address,
                                        const QString& qtText);

 signals:
  void reconnectScheduled(int attempt, int delayMs);
  // The CCCD write reported an error; notifications may still flow (BlueZ enables them with
  // StartNotify whatever the descriptor write does), so this is not fatal.
  void notificationWarning(const QString& message);

 private:
  void openController();
  void closeController();
  void onConnected();
  void onDisconnected();
  void onControllerError(QLowEnergyController::Error error);
  void onDiscoveryFinished();
  void inspectNextService();
  void onServiceState(QLowEnergyService::ServiceState s);
  void onServiceError(QLowEnergyService::ServiceError e);
  void onCharacteristicChanged(const QLowEnergyCharacteristic& c, const QByteArray& value);
  void configureThingy();
  void connectionLost(const QString& message);
  void giveUp(const QString& message);

  BleOptions options_;
  QPointer<QLowEnergyController> controller_;
  QPointer<QLowEnergyService> service_;
  QList<QBluetoothUuid> candidates_;  // services still to inspect for the characteristic
  QTimer connectTimer_;
  QTimer reconnectTimer_;
  bool running_ = false;
  bool everConnected_ = false;
  int attempts_ = 0;
};

}  // namespace lodestone::sensors
