// A magnetometer on a serial port (USB CDC/FTDI, or a pseudo-terminal): QSerialPort driven by
// readyRead only, bytes handed to ParsedStreamSource for parsing. Unplugging (ResourceError) moves
// to Disconnected and a QTimer retries with back-off until the device is back or stop() is called.
#pragma once

#include <optional>

#include <QList>
#include <QSerialPort>
#include <QTimer>

#include "parsed_stream_source.h"

namespace lodestone::sensors {

// One entry of the port list the Sensor page offers (pseudo-terminals are never listed: the user
// types their path instead).
struct SerialPortEntry {
  QString path;          // systemLocation(), the key ("/dev/ttyUSB0")
  QString name;          // portName() ("ttyUSB0")
  QString description;   // "CP2102 USB to UART Bridge Controller"
  QString manufacturer;
  QString serialNumber;
  std::optional<quint16> vendorId, productId;
  QString label() const;  // "ttyUSB0 - CP2102 ... (SN 0001)" for a combo box
};

class SerialSource : public ParsedStreamSource {
  Q_OBJECT

 public:
  explicit SerialSource(const QString& path, qint32 baud = 115200, QObject* parent = nullptr);
  ~SerialSource() override;

  QString id() const override { return QStringLiteral("serial:%1").arg(path_); }
  QString path() const { return path_; }
  qint32 baudRate() const { return baud_; }
  void setBaudRate(qint32 baud);  // applies at once when open

  // Back-off of the automatic reconnect: first delay, doubling up to the maximum.
  void setReconnectDelays(int first_ms, int max_ms);
  bool reconnectEnabled() const { return reconnect_; }
  void setReconnectEnabled(bool enabled) { reconnect_ = enabled; }

  // Queues bytes for the device; false when the port is not open or refused them.
  bool sendToDevice(const QByteArray& bytes) override;

  static QList<SerialPortEntry> availablePorts();

 public slots:
  // Opens the port; a failure on the first attempt is an Error with the reason (no such device,
  // permission denied: the user is not in the dialout group).
  void start() override;
  void stop() override;

 signals:
  // A reconnect attempt is scheduled in delay_ms (attempt counts from 1).
  void reconnectScheduled(int attempt, int delay_ms);

 private:
  bool openPort(QString* reason);
  void onReadyRead();
  void onPortError(QSerialPort::SerialPortError error);
  void onDisconnected(const QString& reason);
  void tryReconnect();

  QString path_;
  qint32 baud_;
  QSerialPort port_;
  QTimer retry_;
  bool wanted_ = false;    // start() was called and stop() was not
  bool opening_ = false;   // errors during open() are reported by openPort()
  bool reconnect_ = true;
  int attempt_ = 0;
  int first_delay_ms_ = 250;
  int max_delay_ms_ = 5000;
};

}  // namespace lodestone::sensors
