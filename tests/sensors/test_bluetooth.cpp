// Bluetooth transports end to end against a mocked BlueZ (python-dbusmock bluez5 on a private
// D-Bus): discovery, BLE Thingy:52 / Nordic UART / generic GATT notification streams, and an RFCOMM
// Shimmer3 exchange through Profile1.NewConnection, including disconnects, reconnection and
// timeouts. Skipped, with the reason, where dbus-daemon or python3-dbusmock is missing.
#include <QCoreApplication>
#include <QSignalSpy>
#include <QtTest/QTest>

#include <cstring>
#include <vector>

#include "ble_source.h"
#include "bluetooth_classic_source.h"
#include "bluetooth_scanner.h"
#include "protocols/ble_uuids.h"
#include "test_bluetooth_mock.h"

using lodestone::RawSample;
using lodestone::sensors::BleOptions;
using lodestone::sensors::BleProfile;
using lodestone::sensors::BleSource;
using lodestone::sensors::BluetoothClassicOptions;
using lodestone::sensors::BluetoothClassicSource;
using lodestone::sensors::BluetoothScanner;
using lodestone::sensors::SampleSource;
using State = lodestone::sensors::SampleSource::State;

namespace {

lodestone::test::PrivateBus* g_bus = nullptr;

const QString kSpp = QStringLiteral("00001101-0000-1000-8000-00805f9b34fb");
QString str(std::string_view s) { return QString::fromLatin1(s.data(), static_cast<qsizetype>(s.size())); }

QString hexInt16(std::initializer_list<int> values) {
  QByteArray b;
  for (int v : values) {
    b.append(static_cast<char>(v & 0xFF));
    b.append(static_cast<char>((v >> 8) & 0xFF));
  }
  return QString::fromLatin1(b.toHex());
}

QString hexFloats(std::initializer_list<float> values) {
  QByteArray b;
  for (float v : values) {
    char raw[4];
    std::memcpy(raw, &v, 4);  // little-endian host (x86-64, arm64)
    b.append(raw, 4);
  }
  return QString::fromLatin1(b.toHex());
}

// Collects what a source emits.
struct Recorder {
  std::vector<RawSample> samples;
  std::vector<State> states;
  QStringList errors;
  explicit Recorder(SampleSource* s) {
    QObject::connect(s, &SampleSource::sampleReceived, s, [this](const RawSample& r) { samples.push_back(r); });
    QObject::connect(s, &SampleSource::stateChanged, s, [this](State st) { states.push_back(st); });
    QObject::connect(s, &SampleSource::errorOccurred, s, [this](const QString& e) { errors << e; });
  }
  bool waitSamples(std::size_t n, int ms = 5000) {
    return QTest::qWaitFor([&] { return samples.size() >= n; }, ms);
  }
};

bool waitState(SampleSource& s, State want, int ms = 5000) {
  return QTest::qWaitFor([&] { return s.state() == want; }, ms);
}

}  // namespace

class TestBluetooth : public QObject {
  Q_OBJECT

 private:
  lodestone::test::BluezMock* mock_ = nullptr;
  QString cmd(const QString& line) {
    const QString r = mock_->command(line);
    if (!r.startsWith(QLatin1String("ok"))) qWarning("mock: %s -> %s", qPrintable(line), qPrintable(r));
    return r;
  }
  bool ok(const QString& line) { return cmd(line).startsWith(QLatin1String("ok")); }

 private slots:
  void initTestCase() {
    if (!g_bus->ok()) QSKIP(qPrintable(g_bus->whyNot()));
    QString why;
    if (!lodestone::test::BluezMock::dbusmockInstalled(&why)) QSKIP(qPrintable(why));
    mock_ = new lodestone::test::BluezMock(*g_bus);
    QVERIFY2(mock_->start(QStringLiteral(LODESTONE_BLUEZ_PEER), &why), qPrintable(why));
  }

  void init() {
    if (mock_) mock_->discardEvents();
  }

  void cleanupTestCase() {
    delete mock_;  // stops the peer and dbusmock by PID
    mock_ = nullptr;
  }

  void scannerReportsMissingAdapter() {
    BluetoothScanner scanner;
    QSignalSpy errors(&scanner, &BluetoothScanner::errorOccurred);
    QSignalSpy finished(&scanner, &BluetoothScanner::finished);
    scanner.start(1000);
    QVERIFY(finished.count() == 1 || finished.wait(3000));  // emitted at once: nothing to scan with
    QCOMPARE(errors.count(), 1);
    QVERIFY2(errors[0][0].toString().contains(QLatin1String("No Bluetooth adapter")), qPrintable(errors[0][0].toString()));
    QVERIFY(ok(QStringLiteral("adapter hci0")));
  }

  void scannerReportsBluetoothOff() {
    QVERIFY(ok(QStringLiteral("power off")));
    BluetoothScanner scanner;
    QSignalSpy errors(&scanner, &BluetoothScanner::errorOccurred);
    QSignalSpy finished(&scanner, &BluetoothScanner::finished);
    scanner.start(1000);
    QVERIFY(finished.count() == 1 || finished.wait(3000));
    QVERIFY(ok(QStringLiteral("power on")));
    QCOMPARE(errors.count(), 1);
    QVERIFY2(errors[0][0].toString().contains(QLatin1String("Bluetooth is off")), qPrintable(errors[0][0].toString()));
  }

  void discoveryFindsDevicesAndServices() {
    QVERIFY(ok(QStringLiteral("device 00:11:22:33:44:01 Shimmer3-9F21 %1").arg(kSpp)));
    QVERIFY(ok(QStringLiteral("device C0:11:22:33:44:02 Thingy %1").arg(str(lodestone::ble::kThingyMotionService))));
    BluetoothScanner scanner;
    QSignalSpy finished(&scanner, &BluetoothScanner::finished);
    QSignalSpy errors(&scanner, &BluetoothScanner::errorOccurred);
    scanner.start(4000);
    QVERIFY(QTest::qWaitFor([&] { return scanner.devices().size() >= 2; }, 5000));
    scanner.stop();
    QVERIFY(finished.count() == 1 || finished.wait(2000));
    QCOMPARE(errors.count(), 0);
    const auto find = [&](const QString& a) {
      for (const auto& d : scanner.devices())
        if (d.address == a) return d;
      return lodestone::sensors::BluetoothDeviceEntry{};
    };
    const auto shimmer = find(QStringLiteral("00:11:22:33:44:01"));
    QCOMPARE(shimmer.name, QStringLiteral("Shimmer3-9F21"));
    QCOMPARE(shimmer.rssi.value_or(0), -79);  // the template's advertised RSSI
    QVERIFY(shimmer.serialPort);
    QVERIFY(!shimmer.thingyMotion);
    QCOMPARE(shimmer.suggestedUri(), QStringLiteral("bt:00:11:22:33:44:01?protocol=shimmer3"));
    const auto thingy = find(QStringLiteral("C0:11:22:33:44:02"));
    QVERIFY(thingy.thingyMotion);
    QCOMPARE(thingy.suggestedUri(), QStringLiteral("ble:C0:11:22:33:44:02?profile=thingy52"));
  }

  void bleThingyStreamDecodedAndReconnects() {
    const QString addr = QStringLiteral("C0:11:22:33:44:03");
    const QString raw = str(lodestone::ble::kThingyRawData);
    QVERIFY(ok(QStringLiteral("device %1 Thingy %2").arg(addr, str(lodestone::ble::kThingyMotionService))));
    QVERIFY(ok(QStringLiteral("service %1 %2 %3:read,write %4:notify")
                   .arg(addr, str(lodestone::ble::kThingyMotionService), str(lodestone::ble::kThingyMotionConfig),
                        raw)));
    // The motion configuration as the device reports it: 1000 ms, 1000 ms, 100 ms, 200 Hz, no wake.
    const QString config = str(lodestone::ble::kThingyMotionConfig);
    QVERIFY(ok(QStringLiteral("notify %1 %2 e803e8036400c80000").arg(addr, config)));
    BleOptions o;
    o.address = addr;
    o.profile = BleProfile::Thingy52;
    o.thingyMotionHz = 50;
    o.reconnectDelayMs = 100;
    BleSource source(o);
    Recorder rec(&source);
    QSignalSpy reconnects(&source, &BleSource::reconnectScheduled);
    source.start();
    QVERIFY2(waitState(source, State::Streaming), qPrintable(rec.errors.join('\n') + mock_->log()));
    QVERIFY(!mock_->takeEvent(QStringLiteral("start-notify ") + raw).isEmpty());
    // Only the frequency changed, to 50 Hz.
    QCOMPARE(mock_->takeEvent(QStringLiteral("char-write ") + config), QStringLiteral("char-write %1 e803e8036400320000").arg(config));
    // accel (0, 0, 1 g) Q6.10, gyro (1, 0, -2 deg/s) Q11.5, compass (20, -5, -40) uT Q12.4.
    const QString packet = hexInt16({0, 0, 1024, 32, 0, -64, 320, -80, -640});
    for (int i = 0; i < 5; ++i) QVERIFY(ok(QStringLiteral("notify %1 %2 %3").arg(addr, raw, packet)));
    QVERIFY(rec.waitSamples(5));
    QCOMPARE(rec.samples.size(), std::size_t{5});
    for (const RawSample& s : rec.samples) {
      QCOMPARE(s.mag.x(), 20.0);
      QCOMPARE(s.mag.y(), -5.0);
      QCOMPARE(s.mag.z(), -40.0);
      QVERIFY(s.accel && qAbs(s.accel->z() - 9.80665) < 1e-9);
      QVERIFY(s.gyro && qAbs(s.gyro->x() - 0.017453292519943295) < 1e-12);
    }
    // A truncated notification is counted, not decoded.
    QVERIFY(ok(QStringLiteral("notify %1 %2 0102").arg(addr, raw)));
    QVERIFY(QTest::qWaitFor([&] { return source.statistics().parse.count(lodestone::RejectReason::TruncatedPacket) == 1; }, 3000));

    // The peripheral goes away: Disconnected, then a new connection and notifications again.
    QVERIFY(ok(QStringLiteral("drop %1").arg(addr)));
    QVERIFY(reconnects.count() == 1 || reconnects.wait(3000));
    QVERIFY(std::find(rec.states.begin(), rec.states.end(), State::Disconnected) != rec.states.end());
    QVERIFY2(QTest::qWaitFor([&] { return source.state() == State::Streaming && rec.states.size() >= 4; }, 5000),
             qPrintable(rec.errors.join('\n')));
    QVERIFY(!mock_->takeEvent(QStringLiteral("start-notify ") + raw).isEmpty());
    QVERIFY(ok(QStringLiteral("notify %1 %2 %3").arg(addr, raw, hexInt16({0, 0, 1024, 0, 0, 0, 16, 32, 48}))));
    QVERIFY(rec.waitSamples(6));
    QCOMPARE(rec.samples.back().mag.x(), 1.0);
    QCOMPARE(rec.samples.back().mag.z(), 3.0);
    QCOMPARE(source.statistics().reconnects, std::uint64_t{1});

    source.stop();
    QCOMPARE(source.state(), State::Disconnected);
    QVERIFY(!mock_->takeEvent(QStringLiteral("disconnect ") + addr).isEmpty());
  }

  void bleNordicUartLinesReassembled() {
    const QString addr = QStringLiteral("C0:11:22:33:44:04");
    const QString tx = str(lodestone::ble::kNordicUartTx);
    QVERIFY(ok(QStringLiteral("device %1 Feather-UART %2").arg(addr, str(lodestone::ble::kNordicUartService))));
    QVERIFY(ok(QStringLiteral("service %1 %2 %3:write %4:notify")
                   .arg(addr, str(lodestone::ble::kNordicUartService), str(lodestone::ble::kNordicUartRx), tx)));
    BleOptions o;
    o.address = addr;
    o.profile = BleProfile::NordicUart;
    lodestone::ProtocolOptions p;
    p.kind = lodestone::ProtocolKind::MotionCal;
    o.lineProtocol = p;
    BleSource source(o);
    Recorder rec(&source);
    source.start();
    QVERIFY2(waitState(source, State::Streaming), qPrintable(rec.errors.join('\n')));
    QVERIFY(!mock_->takeEvent(QStringLiteral("start-notify ") + tx).isEmpty());
    // Two Uni: lines cut into 20-byte notifications, as a UART peripheral sends them.
    const QByteArray text = "Uni: 0.10,0.20,9.81,0.001,0.002,0.003,12.50,-3.25,-41.00\r\n"
                            "Uni: 0.10,0.20,9.81,0.001,0.002,0.003,13.50,-4.25,-42.00\r\n";
    for (qsizetype i = 0; i < text.size(); i += 20)
      QVERIFY(ok(QStringLiteral("notify %1 %2 %3").arg(addr, tx, QString::fromLatin1(text.mid(i, 20).toHex()))));
    QVERIFY(rec.waitSamples(2));
    QCOMPARE(rec.samples.size(), std::size_t{2});
    QCOMPARE(rec.samples[0].mag.x(), 12.5);
    QCOMPARE(rec.samples[0].mag.z(), -41.0);
    QCOMPARE(rec.samples[1].mag.y(), -4.25);
    QCOMPARE(source.statistics().parse.total_rejected(), std::uint64_t{0});
    source.stop();
    QVERIFY(!mock_->takeEvent(QStringLiteral("disconnect ") + addr).isEmpty());
  }

  void bleGenericFloatCharacteristic() {
    const QString addr = QStringLiteral("C0:11:22:33:44:05");
    const QString svc = QStringLiteral("12345678-0000-1000-8000-00805f9b34fb");
    const QString chr = QStringLiteral("12345679-0000-1000-8000-00805f9b34fb");
    QVERIFY(ok(QStringLiteral("device %1 Custom").arg(addr)));
    QVERIFY(ok(QStringLiteral("service %1 0000180f-0000-1000-8000-00805f9b34fb 00002a19-0000-1000-8000-00805f9b34fb:read")
                   .arg(addr)));
    // Without StartNotify the CCCD write fails in Qt (DescriptorWriteError); the source goes on.
    QVERIFY(ok(QStringLiteral("service %1 %2 %3:notify,nostartnotify").arg(addr, svc, chr)));
    BleOptions o;
    o.address = addr;
    o.profile = BleProfile::GattValues;
    o.gatt.characteristic_uuid = chr.toStdString();  // no service: every service is searched
    o.gatt.count = 4;
    o.gatt.mag_index = {1, 2, 3};
    BleSource source(o);
    Recorder rec(&source);
    QSignalSpy warnings(&source, &BleSource::notificationWarning);
    source.start();
    QVERIFY2(waitState(source, State::Streaming), qPrintable(rec.errors.join('\n')));
    QVERIFY(warnings.count() == 1 || warnings.wait(3000));
    QCOMPARE(source.state(), State::Streaming);
    QVERIFY(ok(QStringLiteral("notify %1 %2 %3").arg(addr, chr, hexFloats({99.0f, 21.5f, -4.25f, 38.0f}))));
    QVERIFY(rec.waitSamples(1));
    QCOMPARE(rec.samples[0].mag.x(), 21.5);
    QCOMPARE(rec.samples[0].mag.y(), -4.25);
    QCOMPARE(rec.samples[0].mag.z(), 38.0);
    source.stop();
    QVERIFY(!mock_->takeEvent(QStringLiteral("disconnect ") + addr).isEmpty());
  }

  void bleUnknownDeviceIsAClearError() {
    BleOptions o;
    o.address = QStringLiteral("C0:11:22:33:44:EE");
    BleSource source(o);
    Recorder rec(&source);
    source.start();
    QVERIFY(waitState(source, State::Error, 3000));
    QVERIFY2(rec.errors.join('\n').contains(QLatin1String("not known")), qPrintable(rec.errors.join('\n')));
  }

  void rfcommShimmer3ExchangeAndReconnect() {
    const QString addr = QStringLiteral("00:11:22:33:44:06");
    QVERIFY(ok(QStringLiteral("device %1 Shimmer3-0A11 %2").arg(addr, kSpp)));
    QVERIFY(ok(QStringLiteral("shimmer %1").arg(addr)));
    BluetoothClassicOptions o;
    o.address = addr;
    lodestone::ProtocolOptions p;
    p.kind = lodestone::ProtocolKind::Shimmer3;
    o.protocol = p;
    o.reconnectDelayMs = 100;
    BluetoothClassicSource source(o);
    Recorder rec(&source);
    QSignalSpy reconnects(&source, &BluetoothClassicSource::reconnectScheduled);
    source.start();
    QCOMPARE(source.state(), State::Connecting);
    QVERIFY2(waitState(source, State::Streaming), qPrintable(rec.errors.join('\n') + mock_->log()));
    // The start-up exchange, byte for byte: stop, inquiry, set sensors (mag), rate 51.2 Hz
    // (divisor 640), inquiry, calibration read-out, start.
    QString sent;
    for (QString e; !(e = mock_->takeEvent(QStringLiteral("shimmer-rx "), 0)).isEmpty();) sent += e.mid(11);
    QCOMPARE(sent, QStringLiteral("20" "01" "08200000" "058002" "01" "2c" "07"));
    QVERIFY(rec.waitSamples(5));
    for (const RawSample& s : rec.samples) {  // the stored calibration applied: (raw - offset) / sens
      QVERIFY2(qAbs(s.mag.x() - 50.0) < 1e-9, qPrintable(QString::number(s.mag.x())));
      QVERIFY(qAbs(s.mag.y() + 20.0) < 1e-9);
      QVERIFY(qAbs(s.mag.z() - 40.0) < 1e-9);
    }
    // Device-clock timestamps: 640 ticks of 32768 Hz apart.
    QVERIFY(qAbs((rec.samples[1].t - rec.samples[0].t) - 640.0 / 32768.0) < 1e-9);

    // The link breaks mid-stream: Disconnected, reconnect, the whole exchange again, samples again.
    QVERIFY(ok(QStringLiteral("shimmer-drop %1").arg(addr)));
    QVERIFY(reconnects.count() == 1 || reconnects.wait(3000));
    QVERIFY(std::find(rec.states.begin(), rec.states.end(), State::Disconnected) != rec.states.end());
    const std::size_t before = rec.samples.size();
    QVERIFY2(QTest::qWaitFor([&] { return source.state() == State::Streaming && rec.samples.size() > before + 3; }, 5000),
             qPrintable(rec.errors.join('\n')));
    QCOMPARE(source.statistics().reconnects, std::uint64_t{1});

    source.stop();  // sends stop streaming, closes on the ack
    QVERIFY(!mock_->takeEvent(QStringLiteral("stopped")).isEmpty());
    QVERIFY(waitState(source, State::Disconnected, 3000));
    QCOMPARE(source.statistics().parse.total_rejected(), std::uint64_t{0});
  }

  void rfcommSerialBridgeLineProtocolDetected() {
    const QString addr = QStringLiteral("00:11:22:33:44:09");
    QVERIFY(ok(QStringLiteral("device %1 HC-05 %2").arg(addr, kSpp)));
    const QByteArray line = "Raw:0,0,8192,0,0,0,125,-50,-400\r\n";  // MotionCal counts: mag 10 per uT
    QVERIFY(ok(QStringLiteral("spp-text %1 %2").arg(addr, QString::fromLatin1(line.toHex()))));
    BluetoothClassicOptions o;
    o.address = addr;  // no protocol: detected from the first lines
    BluetoothClassicSource source(o);
    Recorder rec(&source);
    QSignalSpy detected(&source, &BluetoothClassicSource::protocolDetected);
    source.start();
    QVERIFY2(waitState(source, State::Streaming), qPrintable(rec.errors.join('\n')));
    QVERIFY(rec.waitSamples(3));
    QCOMPARE(detected.count(), 1);
    QCOMPARE(detected[0][0].toString(), QStringLiteral("motioncal"));
    QCOMPARE(rec.samples[0].mag.x(), 12.5);
    QCOMPARE(rec.samples[0].mag.y(), -5.0);
    QCOMPARE(rec.samples[0].mag.z(), -40.0);
    QVERIFY(mock_->takeEvent(QStringLiteral("shimmer-rx"), 0).isEmpty());  // nothing sent to a bridge
    source.stop();
    QCOMPARE(source.state(), State::Disconnected);
    QVERIFY(!mock_->takeEvent(QStringLiteral("rfcomm-closed")).isEmpty());
  }

  void rfcommSilentDeviceTimesOut() {
    const QString addr = QStringLiteral("00:11:22:33:44:07");
    QVERIFY(ok(QStringLiteral("device %1 NotAShimmer %2").arg(addr, kSpp)));
    QVERIFY(ok(QStringLiteral("spp-mute %1").arg(addr)));
    BluetoothClassicOptions o;
    o.address = addr;
    lodestone::ProtocolOptions p;
    p.kind = lodestone::ProtocolKind::Shimmer3;
    o.protocol = p;
    o.commandTimeoutMs = 300;
    BluetoothClassicSource source(o);
    Recorder rec(&source);
    source.start();
    QVERIFY(waitState(source, State::Error, 3000));
    QVERIFY2(rec.errors.join('\n').contains(QLatin1String("did not answer the Shimmer3 \"stop streaming\" command")),
             qPrintable(rec.errors.join('\n')));
  }

  void rfcommNoConnectionTimesOut() {
    const QString addr = QStringLiteral("00:11:22:33:44:08");
    QVERIFY(ok(QStringLiteral("device %1 SwitchedOff %2").arg(addr, kSpp)));  // never handed an RFCOMM fd
    BluetoothClassicOptions o;
    o.address = addr;
    o.connectTimeoutMs = 300;
    BluetoothClassicSource source(o);
    Recorder rec(&source);
    source.start();
    QVERIFY(waitState(source, State::Error, 3000));
    QVERIFY2(rec.errors.join('\n').contains(QLatin1String("No connection to 00:11:22:33:44:08 within 0.3 s")),
             qPrintable(rec.errors.join('\n')));
  }
};

int main(int argc, char** argv) {
  // The private bus and the environment Qt Bluetooth reads must exist before QCoreApplication.
  lodestone::test::PrivateBus bus;
  g_bus = &bus;
  QCoreApplication app(argc, argv);
  TestBluetooth t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_bluetooth.moc"
