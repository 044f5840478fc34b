// SensorConnectPanel: source type, device lists and options, turned into a source URI.
#include "sensor_connect_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "bluetooth_scanner.h"
#include "serial_source.h"

namespace lodestone::app {

namespace {

constexpr int kScanMs = 10000;

QComboBox* protocolCombo(QWidget* parent, bool withShimmer) {
  auto* c = new QComboBox(parent);
  c->addItem(QObject::tr("Auto (detect from the first lines)"), QStringLiteral("auto"));
  if (withShimmer) c->addItem(QObject::tr("Shimmer3 (BtStream)"), QStringLiteral("shimmer3"));
  c->addItem(QObject::tr("MotionCal / Adafruit (Raw:, Uni:)"), QStringLiteral("motioncal"));
  c->addItem(QObject::tr("VectorNav $VNYMR"), QStringLiteral("vectornav"));
  c->addItem(QObject::tr("Labelled X: Y: Z: lines"), QStringLiteral("xyz"));
  c->addItem(QObject::tr("Numeric columns (uT)"), QStringLiteral("numeric"));
  return c;
}

QPushButton* button(const QString& text, const QString& name, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setObjectName(name);
  return b;
}

}  // namespace

SensorConnectPanel::SensorConnectPanel(QWidget* parent) : QWidget(parent) {
  type_ = new QComboBox(this);
  type_->setObjectName(QStringLiteral("sourceType"));
  type_->addItem(tr("Serial port (USB)"), static_cast<int>(SourceType::Serial));
  type_->addItem(tr("Bluetooth classic (SPP)"), static_cast<int>(SourceType::BluetoothClassic));
  type_->addItem(tr("Bluetooth Low Energy"), static_cast<int>(SourceType::BluetoothLe));
  type_->addItem(tr("Replay a recording"), static_cast<int>(SourceType::Replay));
  type_->addItem(tr("Simulator (demo house)"), static_cast<int>(SourceType::Simulator));
  stack_ = new QStackedWidget(this);
  stack_->addWidget(buildSerial());
  stack_->addWidget(buildBluetooth(false));
  stack_->addWidget(buildBluetooth(true));
  stack_->addWidget(buildReplay());
  stack_->addWidget(buildSimulator());

  uri_ = new QLineEdit(this);
  uri_->setObjectName(QStringLiteral("sourceUri"));
  uri_->setToolTip(tr("The source as lodestone-cli --source takes it; you may edit it before connecting."));
  connect_ = button(tr("Connect"), QStringLiteral("connectButton"), this);
  connect_->setDefault(true);
  disconnect_ = button(tr("Disconnect"), QStringLiteral("disconnectButton"), this);
  disconnect_->setEnabled(false);

  auto* form = new QFormLayout;
  form->addRow(tr("Source"), type_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(connect_);
  buttons->addWidget(disconnect_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(form);
  layout->addWidget(stack_);
  layout->addWidget(new QLabel(tr("Source URI"), this));
  layout->addWidget(uri_);
  layout->addLayout(buttons);

  connect(type_, &QComboBox::currentIndexChanged, this, [this](int i) {
    stack_->setCurrentIndex(i);
    updateUri();
  });
  connect(connect_, &QPushButton::clicked, this, [this] {
    const QString uri = uri_->text().trimmed();
    if (uri.isEmpty()) emit message(tr("Choose a device first."), true);
    else emit connectRequested(uri);
  });
  connect(disconnect_, &QPushButton::clicked, this, &SensorConnectPanel::disconnectRequested);
  setSourceType(SourceType::Simulator);  // works on every machine; a real sensor is one click away
  updateUri();
}

QWidget* SensorConnectPanel::buildSerial() {
  auto* w = new QWidget(this);
  port_ = new QComboBox(w);
  port_->setObjectName(QStringLiteral("serialPort"));
  port_->setEditable(true);  // pseudo-terminals (socat, a simulator) are not listed: type the path
  port_->setInsertPolicy(QComboBox::NoInsert);
  port_->lineEdit()->setPlaceholderText(QStringLiteral("/dev/ttyUSB0"));
  port_->setToolTip(tr("Pick a listed port or type any device path, e.g. /dev/pts/3."));
  auto* refresh = button(tr("Refresh"), QStringLiteral("serialRefresh"), w);
  baud_ = new QComboBox(w);
  baud_->setObjectName(QStringLiteral("serialBaud"));
  baud_->setEditable(true);
  for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600}) baud_->addItem(QString::number(b));
  baud_->setCurrentText(QStringLiteral("115200"));
  serialProtocol_ = protocolCombo(w, false);
  serialProtocol_->setObjectName(QStringLiteral("serialProtocol"));
  auto* portRow = new QHBoxLayout;
  portRow->addWidget(port_, 1);
  portRow->addWidget(refresh);
  auto* form = new QFormLayout(w);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Port"), portRow);
  form->addRow(tr("Baud"), baud_);
  form->addRow(tr("Protocol"), serialProtocol_);
  connect(refresh, &QPushButton::clicked, this, &SensorConnectPanel::refreshSerialPorts);
  connect(port_, &QComboBox::currentTextChanged, this, &SensorConnectPanel::updateUri);
  connect(baud_, &QComboBox::currentTextChanged, this, &SensorConnectPanel::updateUri);
  connect(serialProtocol_, &QComboBox::currentIndexChanged, this, &SensorConnectPanel::updateUri);
  refreshSerialPorts();
  return w;
}

QWidget* SensorConnectPanel::buildBluetooth(bool le) {
  auto* w = new QWidget(this);
  auto* list = new QListWidget(w);
  list->setObjectName(le ? QStringLiteral("bleDevices") : QStringLiteral("btDevices"));
  list->setMinimumHeight(70);
  auto* address = new QLineEdit(w);
  address->setPlaceholderText(QStringLiteral("00:11:22:33:44:55"));
  auto* scan = button(tr("Scan"), le ? QStringLiteral("bleScan") : QStringLiteral("btScan"), w);
  scan->setToolTip(tr("Looks for Bluetooth devices for %1 s.").arg(kScanMs / 1000));
  auto* form = new QFormLayout(w);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(scan, new QLabel(tr("devices found:"), w));
  form->addRow(list);
  form->addRow(tr("Address"), address);
  QComboBox* option;
  if (le) {
    option = new QComboBox(w);
    option->addItem(tr("Nordic Thingy:52 (motion service)"), QStringLiteral("thingy52"));
    option->addItem(tr("Nordic UART (text lines)"), QStringLiteral("nus"));
    form->addRow(tr("Profile"), option);
    bleDevices_ = list;
    bleAddress_ = address;
    bleProfile_ = option;
    bleScan_ = scan;
  } else {
    option = protocolCombo(w, true);
    form->addRow(tr("Protocol"), option);
    btDevices_ = list;
    btAddress_ = address;
    btProtocol_ = option;
    btScan_ = scan;
  }
  connect(scan, &QPushButton::clicked, this, &SensorConnectPanel::scanBluetooth);
  connect(address, &QLineEdit::textChanged, this, &SensorConnectPanel::updateUri);
  connect(option, &QComboBox::currentIndexChanged, this, &SensorConnectPanel::updateUri);
  connect(list, &QListWidget::currentRowChanged, this, [this, list, address](int row) {
    if (row < 0 || !scanner_) return;
    const int i = list->item(row)->data(Qt::UserRole).toInt();
    if (i >= 0 && i < scanner_->devices().size()) {
      address->setText(scanner_->devices()[i].address);
      const QString uri = scanner_->devices()[i].suggestedUri();
      if (!uri.isEmpty()) uri_->setText(uri);  // the scanner's best guess of profile/protocol
    }
  });
  return w;
}

QWidget* SensorConnectPanel::buildReplay() {
  auto* w = new QWidget(this);
  replayFile_ = new QLineEdit(w);
  replayFile_->setObjectName(QStringLiteral("replayFile"));
  replayFile_->setPlaceholderText(tr("a raw log or walk CSV"));
  auto* browse = button(tr("Browse\u2026"), QStringLiteral("replayBrowse"), w);
  replaySpeed_ = new QComboBox(w);
  replaySpeed_->addItem(tr("real time"), 1.0);
  replaySpeed_->addItem(tr("4 \u00d7 faster"), 4.0);
  replaySpeed_->addItem(tr("as fast as possible"), 0.0);
  auto* row = new QHBoxLayout;
  row->addWidget(replayFile_, 1);
  row->addWidget(browse);
  auto* form = new QFormLayout(w);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("File"), row);
  form->addRow(tr("Speed"), replaySpeed_);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Replay a recording"), QString(),
                                                   tr("Recordings (*.log *.csv *.txt);;All files (*)"));
    if (!f.isEmpty()) replayFile_->setText(f);
  });
  connect(replayFile_, &QLineEdit::textChanged, this, &SensorConnectPanel::updateUri);
  connect(replaySpeed_, &QComboBox::currentIndexChanged, this, &SensorConnectPanel::updateUri);
  return w;
}

QWidget* SensorConnectPanel::buildSimulator() {
  auto* w = new QWidget(this);
  simRate_ = new QDoubleSpinBox(w);
  simRate_->setObjectName(QStringLiteral("simRate"));
  simRate_->setRange(1.0, 1000.0);
  simRate_->setDecimals(0);
  simRate_->setValue(50.0);
  simRate_->setSuffix(tr(" Hz"));
  simNoise_ = new QDoubleSpinBox(w);
  simNoise_->setRange(0.0, 10.0);
  simNoise_->setDecimals(2);
  simNoise_->setValue(0.5);  // the paper's Table III spread
  simNoise_->setSuffix(QStringLiteral(" \u00b5T"));
  auto* form = new QFormLayout(w);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Rate"), simRate_);
  form->addRow(tr("Noise (\u03c3)"), simNoise_);
  form->addRow(new QLabel(tr("A still sensor in the demo house's field."), w));
  connect(simRate_, &QDoubleSpinBox::valueChanged, this, &SensorConnectPanel::updateUri);
  connect(simNoise_, &QDoubleSpinBox::valueChanged, this, &SensorConnectPanel::updateUri);
  return w;
}

SensorConnectPanel::SourceType SensorConnectPanel::sourceType() const {
  return static_cast<SourceType>(type_->currentData().toInt());
}

void SensorConnectPanel::setSourceType(SourceType t) {
  const int i = type_->findData(static_cast<int>(t));
  if (i >= 0) type_->setCurrentIndex(i);
}

QString SensorConnectPanel::sourceUri() const {
  switch (sourceType()) {
    case SourceType::Serial: {
      const QString path = port_->currentText().trimmed();
      const QString listed = port_->currentData().toString();  // a listed port shows its label
      const QString device = !listed.isEmpty() && port_->itemText(port_->currentIndex()) == port_->currentText()
                                 ? listed : path;
      if (device.isEmpty()) return {};
      return QStringLiteral("serial:%1?baud=%2&protocol=%3")
          .arg(device, baud_->currentText().trimmed(), serialProtocol_->currentData().toString());
    }
    case SourceType::BluetoothClassic: {
      const QString a = btAddress_->text().trimmed();
      return a.isEmpty() ? QString() : QStringLiteral("bt:%1?protocol=%2").arg(a, btProtocol_->currentData().toString());
    }
    case SourceType::BluetoothLe: {
      const QString a = bleAddress_->text().trimmed();
      return a.isEmpty() ? QString() : QStringLiteral("ble:%1?profile=%2").arg(a, bleProfile_->currentData().toString());
    }
    case SourceType::Replay: {
      const QString f = replayFile_->text().trimmed();
      return f.isEmpty() ? QString()
                         : QStringLiteral("replay:%1?speed=%2").arg(f).arg(replaySpeed_->currentData().toDouble());
    }
    case SourceType::Simulator:
      return QStringLiteral("sim:demo?rate=%1&noise=%2").arg(simRate_->value()).arg(simNoise_->value());
  }
  return {};
}

void SensorConnectPanel::updateUri() {
  if (uri_) uri_->setText(sourceUri());
}

void SensorConnectPanel::setSerialPath(const QString& path) {
  setSourceType(SourceType::Serial);
  port_->setCurrentIndex(-1);
  port_->setEditText(path);
  updateUri();
}

void SensorConnectPanel::setReplayFile(const QString& path) {
  setSourceType(SourceType::Replay);
  replayFile_->setText(path);
}

void SensorConnectPanel::setSimulatorRate(double hz) {
  setSourceType(SourceType::Simulator);
  simRate_->setValue(hz);
}

void SensorConnectPanel::setConnected(bool connected) {
  connect_->setEnabled(!connected);
  disconnect_->setEnabled(connected);
  type_->setEnabled(!connected);
  stack_->setEnabled(!connected);
  uri_->setReadOnly(connected);
}

void SensorConnectPanel::refreshSerialPorts() {
  const QString typed = port_->currentText();
  port_->clear();
  for (const auto& p : sensors::SerialSource::availablePorts()) port_->addItem(p.label(), p.path);
  if (port_->count() == 0) port_->setEditText(typed);  // nothing listed: keep what was typed
  else if (!typed.isEmpty()) port_->setEditText(typed);
}

void SensorConnectPanel::scanBluetooth() {
  if (!scanner_) {
    scanner_ = new sensors::BluetoothScanner(this);
    connect(scanner_, &sensors::BluetoothScanner::deviceFound, this, &SensorConnectPanel::fillBluetoothLists);
    connect(scanner_, &sensors::BluetoothScanner::deviceUpdated, this, &SensorConnectPanel::fillBluetoothLists);
    connect(scanner_, &sensors::BluetoothScanner::errorOccurred, this, [this](const QString& m) { emit message(m, true); });
    connect(scanner_, &sensors::BluetoothScanner::finished, this, [this] {
      btScan_->setEnabled(true);
      bleScan_->setEnabled(true);
      emit message(tr("Bluetooth scan finished: %n device(s).", nullptr, static_cast<int>(scanner_->devices().size())),
                   false);
    });
  }
  btScan_->setEnabled(false);
  bleScan_->setEnabled(false);
  btDevices_->clear();
  bleDevices_->clear();
  emit message(tr("Scanning for Bluetooth devices\u2026"), false);
  scanner_->start(kScanMs);
}

void SensorConnectPanel::fillBluetoothLists() {
  btDevices_->clear();
  bleDevices_->clear();
  const auto& devices = scanner_->devices();
  for (int i = 0; i < devices.size(); ++i) {
    const auto& d = devices[i];
    QString text = d.name.isEmpty() ? d.address : QStringLiteral("%1  (%2)").arg(d.name, d.address);
    if (d.rssi) text += tr("  %1 dBm").arg(*d.rssi);
    if (d.classic) {
      auto* item = new QListWidgetItem(text, btDevices_);
      item->setData(Qt::UserRole, i);
      if (!d.serialPort) item->setForeground(Qt::gray);
    }
    if (d.lowEnergy) {
      auto* item = new QListWidgetItem(text, bleDevices_);
      item->setData(Qt::UserRole, i);
      if (!d.thingyMotion && !d.nordicUart) item->setForeground(Qt::gray);
    }
  }
}

}  // namespace lodestone::app
