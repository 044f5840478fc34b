// SensorConnectPanel: how the surveyor picks a sensor on the Sensor page: the source type (serial,
// Bluetooth classic, BLE, replay of a recorded file, simulator) and its options, with the serial
// port list (plus a free-text path, since pseudo-terminals are never listed), the Bluetooth device
// list from a scan, baud rate and protocol (Auto detects it from the first lines). Everything ends in
// one source URI (sensors/source_uri.h), shown and editable, so what the page opens is what
// `lodestone-cli --source` would open.
#pragma once

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QStackedWidget;

namespace lodestone::sensors {
class BluetoothScanner;
}

namespace lodestone::app {

class SensorConnectPanel : public QWidget {
  Q_OBJECT

 public:
  enum class SourceType { Serial, BluetoothClassic, BluetoothLe, Replay, Simulator };
  Q_ENUM(SourceType)

  explicit SensorConnectPanel(QWidget* parent = nullptr);

  SourceType sourceType() const;
  void setSourceType(SourceType t);
  // The URI the current options describe ("serial:/dev/ttyUSB0?baud=115200&protocol=auto").
  QString sourceUri() const;
  // Setters for tests and for reopening a known device.
  void setSerialPath(const QString& path);
  void setReplayFile(const QString& path);
  void setSimulatorRate(double hz);
  void setConnected(bool connected);  // swaps the Connect / Disconnect buttons

 public slots:
  void refreshSerialPorts();
  void scanBluetooth();

 signals:
  void connectRequested(const QString& uri);
  void disconnectRequested();
  void message(const QString& text, bool error);

 private:
  QWidget* buildSerial();
  QWidget* buildBluetooth(bool le);
  QWidget* buildReplay();
  QWidget* buildSimulator();
  void updateUri();
  void fillBluetoothLists();

  QComboBox* type_ = nullptr;
  QStackedWidget* stack_ = nullptr;
  // serial
  QComboBox* port_ = nullptr;
  QComboBox* baud_ = nullptr;
  QComboBox* serialProtocol_ = nullptr;
  // Bluetooth classic and LE
  QListWidget* btDevices_ = nullptr;
  QLineEdit* btAddress_ = nullptr;
  QComboBox* btProtocol_ = nullptr;
  QListWidget* bleDevices_ = nullptr;
  QLineEdit* bleAddress_ = nullptr;
  QComboBox* bleProfile_ = nullptr;
  QPushButton* btScan_ = nullptr;
  QPushButton* bleScan_ = nullptr;
  sensors::BluetoothScanner* scanner_ = nullptr;
  // replay
  QLineEdit* replayFile_ = nullptr;
  QComboBox* replaySpeed_ = nullptr;
  // simulator
  QDoubleSpinBox* simRate_ = nullptr;
  QDoubleSpinBox* simNoise_ = nullptr;
  // common
  QLineEdit* uri_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* disconnect_ = nullptr;
  bool uriEdited_ = false;
};

}  // namespace lodestone::app
