// A magnetometer over Bluetooth Classic RFCOMM (the Serial Port Profile): a Shimmer3 running
// BtStream, or any SPP serial bridge carrying a line protocol. A signal-driven state machine (no
// nested event loops): connect, for the Shimmer3 the start-up exchange (stop, inquiry, set sensors
// and rate, inquiry, calibration read-out, start streaming) with a timeout on every answer, stop
// streaming on stop(), and after an unexpected disconnect the Disconnected state and reconnection.
#pragma once

#include <cstdint>
#include <optional>

#include <QBluetoothSocket>
#include <QPointer>
#include <QTimer>

#include "parsed_stream_source.h"
#include "protocols/shimmer3_commands.h"

namespace lodestone::sensors {

struct BluetoothClassicOptions {
  QString address;                                  // "AA:BB:CC:DD:EE:FF", paired beforehand
  std::optional<lodestone::ProtocolOptions> protocol;  // nullopt: detect a line protocol
  // Shimmer3 only. 0 keeps what the device is configured for.
  std::uint32_t shimmerSensors = lodestone::shimmer3::kSensorLsm303dlhcMag;
  double shimmerRateHz = 51.2;
  bool shimmerReadCalibration = true;   // apply the device's stored magnetometer calibration
  int connectTimeoutMs = 15000;         // SDP lookup and RFCOMM connect of a device in range
  int commandTimeoutMs = 3000;          // BtStream answers within milliseconds
  int reconnectDelayMs = 2000;
  int maxReconnectAttempts = 30;        // then the Error state; a negative value retries forever
};

class BluetoothClassicSource : public ParsedStreamSource {
  Q_OBJECT

 public:
  explicit BluetoothClassicSource(BluetoothClassicOptions options, QObject* parent = nullptr);
  ~BluetoothClassicSource() override;

  QString id() const override;  // "bt:AA:BB:CC:DD:EE:FF"
  void start() override;
  void stop() override;
  bool sendToDevice(const QByteArray& bytes) override;

  const BluetoothClassicOptions& options() const { return options_; }
  static QString socketErrorMessage(QBluetoothSocket::SocketError error, const QString& address,
                                    const QString& qtText);

 signals:
  // The socket is gone and a new attempt is scheduled in delayMs (attempt counts from 1).
  void reconnectScheduled(int attempt, int delayMs);

 protected:
  void handleDeviceEvent(const lodestone::DeviceEvent& event) override;

 private:
  // Where the Shimmer3 exchange stands; each step waits for one answer.
  enum class Step { None, StopFirst, Inquiry, SetSensors, SetRate, Layout, Calibration, Start, Streaming, Stopping };

  bool isShimmer() const;
  void openSocket();
  void closeSocket();
  void onConnected();
  void onDisconnected();
  void onSocketError(QBluetoothSocket::SocketError error);
  void onReadyRead();
  void onConnectTimeout();
  void onCommandTimeout();
  void send(Step step, const lodestone::shimmer3::Command& command);
  void beginStreaming();
  void connectionLost(const QString& message);
  static QString stepName(Step step);

  BluetoothClassicOptions options_;
  QPointer<QBluetoothSocket> socket_;
  QTimer connectTimer_;
  QTimer commandTimer_;
  QTimer reconnectTimer_;
  Step step_ = Step::None;
  bool running_ = false;      // between start() and stop()
  bool everConnected_ = false;  // the first connection of this start() succeeded
  int attempts_ = 0;          // reconnect attempts since the connection was lost
};

}  // namespace lodestone::sensors
