// Source URIs: every scheme of the brief parsed into its fields, protocol options, and a clear error
// for each kind of mistake; the factory builds the matching source.
#include <QTest>

#include "replay_source.h"
#include "serial_source.h"
#include "simulated_source.h"
#include "source_uri.h"

using lodestone::ProtocolKind;
using lodestone::sensors::makeSource;
using lodestone::sensors::parseSourceUri;
using lodestone::sensors::SourceUri;

class TestSourceUri : public QObject {
  Q_OBJECT

 private slots:
  void serialWithBaudAndProtocol() {
    QString e;
    const auto u = parseSourceUri(QStringLiteral("serial:/dev/ttyUSB0?baud=115200&protocol=motioncal"), &e);
    QVERIFY2(u, qPrintable(e));
    QCOMPARE(u->kind, SourceUri::Kind::Serial);
    QCOMPARE(u->target, QStringLiteral("/dev/ttyUSB0"));
    QCOMPARE(u->baud, 115200);
    QVERIFY(u->protocol);
    QCOMPARE(u->protocol->kind, ProtocolKind::MotionCal);
  }

  void serialDefaultsToAutoDetection() {
    const auto u = parseSourceUri(QStringLiteral("serial:/tmp/pty%20link/ttyV1"));
    QVERIFY(u);
    QCOMPARE(u->target, QStringLiteral("/tmp/pty link/ttyV1"));  // percent-decoded, any path
    QCOMPARE(u->baud, 115200);
    QVERIFY(!u->protocol);
  }

  void serialNumericColumnsAndUnit() {
    QString e;
    const auto u = parseSourceUri(
        QStringLiteral("serial:/dev/ttyACM0?protocol=csv&columns=3,4,5&accel_columns=0,1,2&unit=gauss&sep=tab"), &e);
    QVERIFY2(u, qPrintable(e));
    QCOMPARE(u->protocol->kind, ProtocolKind::NumericLines);
    QCOMPARE(u->protocol->numeric.mag_columns, (std::array<int, 3>{3, 4, 5}));
    QCOMPARE(*u->protocol->numeric.accel_columns, (std::array<int, 3>{0, 1, 2}));
    QCOMPARE(u->protocol->numeric.mag_scale.unit, lodestone::MagUnit::Gauss);
    QCOMPARE(u->protocol->numeric.separator, lodestone::FieldSeparator::Tab);
    const auto c = parseSourceUri(QStringLiteral("serial:/dev/ttyACM0?protocol=xyz&unit=counts&counts_per_ut=30"), &e);
    QVERIFY2(c, qPrintable(e));
    QCOMPARE(c->protocol->labelled.unitless.counts_per_ut, 30.0);
  }

  void bluetoothAndReplayAndSim() {
    const auto bt = parseSourceUri(QStringLiteral("bt:00:11:22:33:44:55?protocol=shimmer3"));
    QVERIFY(bt);
    QCOMPARE(bt->kind, SourceUri::Kind::BluetoothClassic);
    QCOMPARE(bt->target, QStringLiteral("00:11:22:33:44:55"));
    QCOMPARE(bt->protocol->kind, ProtocolKind::Shimmer3);
    const auto ble = parseSourceUri(QStringLiteral("ble:C0:11:22:33:44:55?profile=thingy52"));
    QVERIFY(ble);
    QCOMPARE(ble->kind, SourceUri::Kind::BluetoothLe);
    QCOMPARE(ble->profile, QStringLiteral("thingy52"));
    const auto r = parseSourceUri(QStringLiteral("replay:/data/walk 1.csv?speed=4"));
    QVERIFY(r);
    QCOMPARE(r->target, QStringLiteral("/data/walk 1.csv"));
    QCOMPARE(r->speed, 4.0);
    QString e;
    const auto s = parseSourceUri(QStringLiteral("sim:demo?rate=50&noise=0.25&offset=10,-5,3.5&seed=9"), &e);
    QVERIFY2(s, qPrintable(e));
    QCOMPARE(s->sim.rate_hz, 50.0);
    QCOMPARE(s->sim.noise_ut, 0.25);
    QCOMPARE(s->sim.hard_iron_ut, lodestone::Vec3(10, -5, 3.5));
    QCOMPARE(s->sim.noise_seed, std::uint64_t(9));
  }

  void errorsNameTheProblem_data() {
    QTest::addColumn<QString>("uri");
    QTest::addColumn<QString>("needle");
    QTest::newRow("no scheme") << "/dev/ttyUSB0" << "scheme";
    QTest::newRow("unknown scheme") << "tcp:host:1234" << "Unknown source scheme";
    QTest::newRow("empty path") << "serial:?baud=9600" << "device path";
    QTest::newRow("bad baud") << "serial:/dev/ttyUSB0?baud=11520O" << "baud";
    QTest::newRow("typo key") << "serial:/dev/ttyUSB0?protcol=motioncal" << "Unknown option 'protcol'";
    QTest::newRow("unknown protocol") << "serial:/dev/ttyUSB0?protocol=nmea0183x" << "Unknown protocol";
    QTest::newRow("columns without numeric") << "serial:/dev/x?protocol=motioncal&columns=0,1,2" << "protocol=numeric";
    QTest::newRow("two columns") << "serial:/dev/x?protocol=numeric&columns=0,1" << "three column numbers";
    QTest::newRow("bad unit") << "serial:/dev/x?protocol=numeric&unit=furlong" << "not a magnetometer unit";
    QTest::newRow("twice") << "serial:/dev/x?baud=9600&baud=115200" << "twice";
    QTest::newRow("no value") << "serial:/dev/x?baud" << "key=value";
    QTest::newRow("negative speed") << "replay:x.csv?speed=-1" << "speed";
    QTest::newRow("sim site") << "sim:mall" << "sim:demo";
    QTest::newRow("sim rate") << "sim:demo?rate=0" << "rate";
    QTest::newRow("sim offset") << "sim:demo?offset=1,2" << "three values";
    QTest::newRow("bt address") << "bt:" << "address";
  }
  void errorsNameTheProblem() {
    QFETCH(QString, uri);
    QFETCH(QString, needle);
    QString e;
    QVERIFY(!parseSourceUri(uri, &e));
    QVERIFY2(e.contains(needle), qPrintable(e));
  }

  void factoryBuildsEachSource() {
    QString e;
    auto sim = makeSource(*parseSourceUri(QStringLiteral("sim:demo?rate=20")), &e);
    QVERIFY(qobject_cast<lodestone::sensors::SimulatedSource*>(sim.get()));
    QCOMPARE(qobject_cast<lodestone::sensors::SimulatedSource*>(sim.get())->rate(), 20.0);
    auto serial = makeSource(*parseSourceUri(QStringLiteral("serial:/dev/ttyUSB7?baud=9600&protocol=vnymr")), &e);
    auto* s = qobject_cast<lodestone::sensors::SerialSource*>(serial.get());
    QVERIFY(s);
    QCOMPARE(s->id(), QStringLiteral("serial:/dev/ttyUSB7"));
    QCOMPARE(s->baudRate(), 9600);
    QVERIFY(!s->autoDetect());
    QVERIFY(!makeSource(*parseSourceUri(QStringLiteral("replay:/nonexistent/walk.csv")), &e));
    QVERIFY2(e.contains(QStringLiteral("/nonexistent/walk.csv")), qPrintable(e));
  }

  // The port list the Sensor page offers: keyed by device path, labelled for a combo box.
  void portListEntries() {
    lodestone::sensors::SerialPortEntry e;
    e.name = QStringLiteral("ttyUSB0");
    e.path = QStringLiteral("/dev/ttyUSB0");
    e.description = QStringLiteral("CP2102 USB to UART Bridge Controller");
    e.serialNumber = QStringLiteral("0001");
    QCOMPARE(e.label(), QStringLiteral("ttyUSB0 - CP2102 USB to UART Bridge Controller (SN 0001)"));
    e.description.clear();
    e.serialNumber.clear();
    QCOMPARE(e.label(), QStringLiteral("ttyUSB0"));
    for (const auto& port : lodestone::sensors::SerialSource::availablePorts()) {
      QVERIFY2(port.path.startsWith(QStringLiteral("/dev/")), qPrintable(port.path));
      QVERIFY(port.label().startsWith(port.name));
    }
  }
};

QTEST_GUILESS_MAIN(TestSourceUri)
#include "test_source_uri.moc"
