// bt: and ble: source URIs: every option reaches the source's options, bad or unknown options are
// sentences, and the URIs the scanner suggests open. Needs no Bluetooth and no bus (sources are
// built, not started).
#include <QtTest/QTest>

#include "ble_source.h"
#include "bluetooth_classic_source.h"
#include "bluetooth_scanner.h"
#include "protocols/ble_uuids.h"
#include "source_uri.h"

using namespace lodestone::sensors;

namespace {

std::unique_ptr<SampleSource> make(const QString& text, QString* error) {
  const auto uri = parseSourceUri(text, error);
  if (!uri) return nullptr;
  return makeSource(*uri, error);
}

}  // namespace

class TestBluetoothUri : public QObject {
  Q_OBJECT

 private slots:
  void classicShimmerOptions() {
    QString error;
    auto s = make(QStringLiteral("bt:00:11:22:33:44:55?protocol=shimmer3&rate=102.4&calibration=datasheet&timeout=5"),
                  &error);
    QVERIFY2(s, qPrintable(error));
    auto* bt = qobject_cast<BluetoothClassicSource*>(s.get());
    QVERIFY(bt);
    QCOMPARE(bt->id(), QStringLiteral("bt:00:11:22:33:44:55"));
    QCOMPARE(bt->options().shimmerRateHz, 102.4);
    QVERIFY(!bt->options().shimmerReadCalibration);
    QCOMPARE(bt->options().connectTimeoutMs, 5000);
    QCOMPARE(bt->activeProtocol(), std::optional(lodestone::ProtocolKind::Shimmer3));
  }

  void classicLineProtocolAndAuto() {
    QString error;
    auto s = make(QStringLiteral("bt:00:11:22:33:44:55?protocol=numeric&columns=3,4,5&unit=gauss"), &error);
    QVERIFY2(s, qPrintable(error));
    QCOMPARE(qobject_cast<BluetoothClassicSource*>(s.get())->options().protocol->numeric.mag_columns,
             (std::array<int, 3>{3, 4, 5}));
    s = make(QStringLiteral("bt:00:11:22:33:44:55"), &error);
    QVERIFY2(s, qPrintable(error));
    QVERIFY(qobject_cast<BluetoothClassicSource*>(s.get())->autoDetect());
  }

  void classicRejects_data() {
    QTest::addColumn<QString>("uri");
    QTest::addColumn<QString>("message");
    QTest::newRow("rate without shimmer") << "bt:00:11:22:33:44:55?protocol=motioncal&rate=50"
                                          << "'rate' applies only with protocol=shimmer3";
    QTest::newRow("unknown key") << "bt:00:11:22:33:44:55?protocol=shimmer3&speed=2" << "Unknown option 'speed'";
    QTest::newRow("bad rate") << "bt:00:11:22:33:44:55?protocol=shimmer3&rate=fast" << "'rate=fast' must be a number";
    QTest::newRow("bad calibration") << "bt:00:11:22:33:44:55?protocol=shimmer3&calibration=x" << "use device or datasheet";
    QTest::newRow("ble protocol") << "bt:00:11:22:33:44:55?protocol=thingy52" << "use a ble: source";
    QTest::newRow("address") << "bt:shimmer?protocol=shimmer3" << "is not a Bluetooth address";
  }
  void classicRejects() {
    QFETCH(QString, uri);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!make(uri, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
  }

  void bleProfiles() {
    QString error;
    auto s = make(QStringLiteral("ble:C0:11:22:33:44:55?profile=thingy52&random=1&rate=50"), &error);
    QVERIFY2(s, qPrintable(error));
    auto* ble = qobject_cast<BleSource*>(s.get());
    QVERIFY(ble);
    QCOMPARE(ble->id(), QStringLiteral("ble:C0:11:22:33:44:55"));
    QCOMPARE(ble->options().profile, BleProfile::Thingy52);
    QVERIFY(ble->options().randomAddress);
    QCOMPARE(ble->options().thingyMotionHz, 50);
    QCOMPARE(ble->notifyUuid(), QBluetoothUuid(QStringLiteral("ef680406-9b35-4933-9b10-52ffa9740042")));

    s = make(QStringLiteral("ble:C0:11:22:33:44:55?profile=nus&protocol=numeric&columns=0,1,2&unit=gauss"), &error);
    QVERIFY2(s, qPrintable(error));
    ble = qobject_cast<BleSource*>(s.get());
    QCOMPARE(ble->options().profile, BleProfile::NordicUart);
    QCOMPARE(ble->options().lineProtocol->kind, lodestone::ProtocolKind::NumericLines);
    QCOMPARE(ble->options().lineProtocol->numeric.mag_scale.unit, lodestone::MagUnit::Gauss);
    QCOMPARE(ble->notifyUuid(), QBluetoothUuid(QStringLiteral("6e400003-b5a3-f393-e0a9-e50e24dcca9e")));

    s = make(QStringLiteral("ble:C0:11:22:33:44:55?profile=nus"), &error);
    QVERIFY2(s, qPrintable(error));
    QVERIFY(qobject_cast<BleSource*>(s.get())->autoDetect());

    s = make(QStringLiteral("ble:C0:11:22:33:44:55?profile=gatt&char=12345679-0000-1000-8000-00805F9B34FB"
                            "&service=12345678-0000-1000-8000-00805f9b34fb&type=int16&count=6&mag=3,4,5"
                            "&unit=counts&counts_per_ut=10&accel=0,1,2&accel_unit=g"),
             &error);
    QVERIFY2(s, qPrintable(error));
    const auto& g = qobject_cast<BleSource*>(s.get())->options().gatt;
    QCOMPARE(g.characteristic_uuid, std::string("12345679-0000-1000-8000-00805f9b34fb"));
    QCOMPARE(g.service_uuid, std::string("12345678-0000-1000-8000-00805f9b34fb"));
    QCOMPARE(g.type, lodestone::GattValueType::Int16);
    QCOMPARE(g.count, 6);
    QCOMPARE(g.mag_index, (std::array<int, 3>{3, 4, 5}));
    QCOMPARE(g.mag_scale.unit, lodestone::MagUnit::Counts);
    QCOMPARE(g.mag_scale.counts_per_ut, 10.0);
    QVERIFY(g.accel_index);
    QCOMPARE(g.accel_to_ms2, lodestone::kStandardGravity);

    s = make(QStringLiteral("ble:C0:11:22:33:44:55?profile=sciencejournal"), &error);
    QVERIFY2(s, qPrintable(error));
    QCOMPARE(qobject_cast<BleSource*>(s.get())->notifyUuid().toString(QUuid::WithoutBraces),
             QString::fromLatin1(lodestone::ble::kScienceJournalMagnetometer.data()));
  }

  void bleRejects_data() {
    QTest::addColumn<QString>("uri");
    QTest::addColumn<QString>("message");
    QTest::newRow("profile") << "ble:C0:11:22:33:44:55?profile=polar" << "Unknown BLE profile 'polar'";
    QTest::newRow("gatt needs char") << "ble:C0:11:22:33:44:55?profile=gatt" << "needs the notify characteristic";
    QTest::newRow("bad uuid") << "ble:C0:11:22:33:44:55?profile=gatt&char=xyz" << "'char=xyz' is not a UUID";
    QTest::newRow("index out of count") << "ble:C0:11:22:33:44:55?profile=gatt&char=12345679-0000-1000-8000-00805f9b34fb&count=2"
                                        << "Protocol options rejected";
    QTest::newRow("binary over uart") << "ble:C0:11:22:33:44:55?profile=nus&protocol=shimmer3" << "carries text lines";
    QTest::newRow("uart key on thingy") << "ble:C0:11:22:33:44:55?profile=thingy52&protocol=motioncal"
                                        << "Unknown option 'protocol'";
    QTest::newRow("thingy rate") << "ble:C0:11:22:33:44:55?profile=thingy52&rate=500" << "'rate=500' must be a number from 1 to 200";
    QTest::newRow("random") << "ble:C0:11:22:33:44:55?random=yes" << "'random=yes'";
  }
  void bleRejects() {
    QFETCH(QString, uri);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!make(uri, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
  }

  void scannerSuggestionsOpen() {
    BluetoothDeviceEntry e;
    e.address = QStringLiteral("00:11:22:33:44:55");
    QVERIFY(e.suggestedUri().isEmpty());  // nothing Lodestone reads
    e.serialPort = true;
    QCOMPARE(e.suggestedUri(), QStringLiteral("bt:00:11:22:33:44:55"));
    e.name = QStringLiteral("Shimmer3-4F1C");
    QCOMPARE(e.suggestedUri(), QStringLiteral("bt:00:11:22:33:44:55?protocol=shimmer3"));
    BluetoothDeviceEntry t;
    t.address = QStringLiteral("C0:11:22:33:44:55");
    t.nordicUart = true;
    QCOMPARE(t.suggestedUri(), QStringLiteral("ble:C0:11:22:33:44:55?profile=nus"));
    t.thingyMotion = true;
    for (const QString& uri : {e.suggestedUri(), t.suggestedUri(), QStringLiteral("ble:C0:11:22:33:44:55?profile=nus")}) {
      QString error;
      QVERIFY2(make(uri, &error), qPrintable(uri + QLatin1String(": ") + error));
    }
  }
};

QTEST_GUILESS_MAIN(TestBluetoothUri)
#include "test_bluetooth_uri.moc"
