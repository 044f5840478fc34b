// SerialSource end to end over a socat pseudo-terminal pair: real MotionCal Raw:/Uni: and VectorNav
// $VNYMR byte streams with garbage, split at awkward places, read through QSerialPort; protocol
// auto-detection; the far end vanishing (Disconnected) and coming back (reconnect); throughput.
#include <atomic>
#include <thread>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QSignalSpy>
#include <QTest>

#include "serial_source.h"
#include "socat_pair.h"
#include "source_uri.h"

using lodestone::RawSample;
using lodestone::RejectReason;
using lodestone::sensors::SampleSource;
using lodestone::sensors::SerialSource;
using lodestone::test::SocatPair;

namespace {

// `Raw:` exactly as MotionCal reads it: accel, gyro, mag int16 counts; mag 10 counts per uT.
QByteArray rawLine(int i) {
  return QStringLiteral("Raw:%1,%2,8192,%3,-4,2,%4,%5,%6\r\n")
      .arg(10 + i % 7).arg(-20 + i % 5).arg(i % 3).arg(213 + i % 10).arg(-45).arg(-401)
      .toLatin1();
}

QByteArray vnymrLine(int i) {
  const QByteArray body = QStringLiteral("VNYMR,+010.071,-000.278,-002.026,+0%1.%2,-00.2433,+02.7253,-00.464,+00.038,"
                                         "-09.791,-00.005,+00.001,-00.002")
                              .arg(1).arg(4000 + i % 100, 4, 10, QLatin1Char('0')).toLatin1();
  unsigned char x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return "$" + body + "*" + QByteArray::number(x, 16).rightJustified(2, '0').toUpper() + "\r\n";
}

// Writes `bytes` in chunks of `chunk`, letting the receiver's event loop run in between so that
// records really arrive split across readyRead calls.
void writeSplit(SocatPair& pair, const QByteArray& bytes, int chunk) {
  for (qsizetype at = 0; at < bytes.size(); at += chunk) {
    QVERIFY(pair.write(bytes.mid(at, chunk)));
    if ((at / chunk) % 16 == 0) QTest::qWait(1);
  }
}

}  // namespace

class TestSerialSource : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    if (!SocatPair::available()) QSKIP("socat is not installed (scripts/install-deps installs it)");
  }

  void motionCalStreamWithGarbage() {
    SocatPair pair;
    QVERIFY(pair.start());
    QVERIFY(pair.openDevice());
    SerialSource source(pair.host(), 115200);
    lodestone::ProtocolOptions p;
    p.kind = lodestone::ProtocolKind::MotionCal;
    source.setProtocol(p);
    QList<RawSample> samples;
    connect(&source, &SampleSource::sampleReceived, this, [&](const RawSample& s) { samples << s; });
    QSignalSpy echoes(&source, &lodestone::sensors::ParsedStreamSource::calibrationEchoReceived);
    source.start();
    QCOMPARE(source.state(), SampleSource::State::Streaming);  // DTR failing on a pty is not fatal

    QByteArray stream = "Adafruit AHRS calibration\r\n";            // banner before the first sample
    for (int i = 0; i < 40; ++i) stream += rawLine(i);
    stream += "Raw:40000,0,0,0,0,0,1,2,3\r\n";                        // int16 overflow
    stream += "Raw:1,2,3,4,5,6,7,8\r\n";                              // a field short
    stream += QByteArray("\x01\x80\xfe\xff garbage\r\n", 14);        // line noise, wrong baud rate
    stream += "Cal1:0,0,0,0,0,0,12.5,-7.25,30.75,47.5\r\n";
    for (int i = 40; i < 60; ++i) stream += rawLine(i);
    writeSplit(pair, stream, 7);
    QTRY_COMPARE_WITH_TIMEOUT(samples.size(), 60, 5000);
    QTRY_COMPARE(echoes.size(), 1);

    QCOMPARE(samples[0].mag.x(), 21.3);
    QCOMPARE(samples[0].mag.z(), -40.1);
    QCOMPARE(samples[59].mag.x(), 22.2);  // 213 + 59 % 10 counts
    const auto st = source.statistics();
    QCOMPARE(st.samples, quint64(60));
    QCOMPARE(st.parse.accepted, quint64(60));
    QCOMPARE(st.parse.count(RejectReason::OutOfRange), quint64(1));
    QCOMPARE(st.parse.count(RejectReason::FieldCount), quint64(1));
    QCOMPARE(st.parse.count(RejectReason::NonTextLine), quint64(1));
    QCOMPARE(st.parse_errors(), quint64(3));
    QCOMPARE(st.protocol, QStringLiteral("motioncal"));
    QCOMPARE(st.bytes, quint64(stream.size()));
    source.stop();
    QCOMPARE(source.state(), SampleSource::State::Disconnected);
  }

  // Adafruit calibration.ino prints Raw: and Uni: for every reading; Auto takes Uni: once seen.
  void uniLinesAutoDetectedWithLfOnly() {
    SocatPair pair;
    QVERIFY(pair.start());
    QVERIFY(pair.openDevice());
    SerialSource source(pair.host());
    QList<RawSample> samples;
    connect(&source, &SampleSource::sampleReceived, this, [&](const RawSample& s) { samples << s; });
    QSignalSpy detected(&source, &lodestone::sensors::ParsedStreamSource::protocolDetected);
    source.start();
    QByteArray stream = "\n\nCalibration filesys test\n";
    for (int i = 0; i < 30; ++i)
      stream += QStringLiteral("Uni:0.12,-0.34,9.81,0.0100,-0.0200,0.0050,%1,17.60,-39.80\n").arg(-28.0 - 0.1 * i).toLatin1();
    stream += "Uni:0.12,-0.34,9.81,nan,-0.0200,0.0050,-28.40,17.60,-39.80\n";  // a failed sensor read
    writeSplit(pair, stream, 13);
    QTRY_COMPARE_WITH_TIMEOUT(samples.size(), 30, 5000);
    QCOMPARE(detected.size(), 1);
    QCOMPARE(detected.first().first().toString(), QStringLiteral("motioncal"));
    QCOMPARE(samples[0].mag.x(), -28.0);  // the lines held for detection were replayed, none lost
    QCOMPARE(samples[29].mag.x(), -28.0 - 0.1 * 29);
    QCOMPARE(samples[29].accel->z(), 9.81);
    QTRY_COMPARE(source.statistics().parse.count(RejectReason::NanOrInf), quint64(1));
  }

  void vectorNavDetectedWithChecksumErrors() {
    SocatPair pair;
    QVERIFY(pair.start());
    QVERIFY(pair.openDevice());
    SerialSource source(pair.host(), 230400);
    QList<RawSample> samples;
    connect(&source, &SampleSource::sampleReceived, this, [&](const RawSample& s) { samples << s; });
    source.start();
    QByteArray stream = "\xff\xfe";  // a half byte from the power-up
    for (int i = 0; i < 50; ++i) {
      QByteArray line = vnymrLine(i);
      if (i == 20) line[10] = '7';  // corrupted in flight: the checksum no longer matches
      stream += line;
    }
    writeSplit(pair, stream, 5);
    QTRY_COMPARE_WITH_TIMEOUT(samples.size(), 49, 5000);
    QCOMPARE(source.statistics().protocol, QStringLiteral("vectornav"));
    QCOMPARE(source.statistics().parse.count(RejectReason::Checksum), quint64(1));
    QCOMPARE(samples[0].mag.x(), 140.0);  // 1.4000 gauss
    QVERIFY(samples[0].orientation.has_value());
  }

  void sendToDeviceReachesTheFarEnd() {
    SocatPair pair;
    QVERIFY(pair.start());
    QVERIFY(pair.openDevice());
    SerialSource source(pair.host());
    QVERIFY(!source.sendToDevice("x"));  // not open yet
    source.start();
    QByteArray packet(68, '\0');
    packet[0] = 117;
    packet[1] = 84;
    packet[67] = '\x5a';
    QVERIFY(source.sendToDevice(packet));
    QVERIFY(::fcntl(pair.fd(), F_SETFL, ::fcntl(pair.fd(), F_GETFL) | O_NONBLOCK) == 0);
    QByteArray got;
    QVERIFY(QTest::qWaitFor(
        [&] {
          char buf[128];
          const ssize_t n = ::read(pair.fd(), buf, sizeof buf);  // non-blocking: -1 until the bytes arrive
          if (n > 0) got.append(buf, n);
          return got.size() >= packet.size();
        },
        3000));
    QCOMPARE(got, packet);
  }

  void missingDeviceIsAnErrorWithTheReason() {
    SerialSource source(QStringLiteral("/dev/lodestone-no-such-port"));
    QSignalSpy errors(&source, &SampleSource::errorOccurred);
    source.start();
    QCOMPARE(source.state(), SampleSource::State::Error);
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.first().first().toString().contains(QStringLiteral("/dev/lodestone-no-such-port")),
             qPrintable(errors.first().first().toString()));
  }

  void farEndGoneThenBackReconnects() {
    SocatPair pair;
    QVERIFY(pair.start());
    QVERIFY(pair.openDevice());
    SerialSource source(pair.host());
    source.setReconnectDelays(50, 200);
    lodestone::ProtocolOptions p;
    p.kind = lodestone::ProtocolKind::MotionCal;
    source.setProtocol(p);
    int received = 0;
    connect(&source, &SampleSource::sampleReceived, this, [&] { ++received; });
    QSignalSpy states(&source, &SampleSource::stateChanged);
    QSignalSpy errors(&source, &SampleSource::errorOccurred);
    source.start();
    QByteArray first;
    for (int i = 0; i < 10; ++i) first += rawLine(i);
    first += "Raw:1,2,3";  // cut mid-line by the unplug: must not join the next connection's data
    QVERIFY(pair.write(first));
    QTRY_COMPARE_WITH_TIMEOUT(received, 10, 5000);

    pair.stop();  // the device vanishes mid-stream
    QTRY_COMPARE_WITH_TIMEOUT(source.state(), SampleSource::State::Disconnected, 5000);
    QVERIFY(states.contains(QVariantList{QVariant::fromValue(SampleSource::State::Disconnected)}));

    QVERIFY(pair.start());  // plugged in again: same link names, a new pty behind them
    QTRY_COMPARE_WITH_TIMEOUT(source.state(), SampleSource::State::Streaming, 5000);
    QCOMPARE(source.statistics().reconnects, quint64(1));
    // One message for the unplug; failed retries while it was gone are not errors.
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.first().first().toString().contains(QStringLiteral("reconnecting")),
             qPrintable(errors.first().first().toString()));
    QVERIFY(pair.openDevice());
    QByteArray second = ",4,5,6,7,8,9\r\n";  // the rest of the cut line: now an unknown line
    for (int i = 0; i < 10; ++i) second += rawLine(i);
    QVERIFY(pair.write(second));
    QTRY_COMPARE_WITH_TIMEOUT(received, 20, 5000);
    QCOMPARE(source.statistics().parse.accepted, quint64(20));
    source.stop();
  }

  // Throughput of the whole serial path (socat, QSerialPort, parser, signal): 20000 Raw: lines
  // written as fast as the pty takes them from a writer thread.
  void throughput() {
    SocatPair pair;
    QVERIFY(pair.start());
    QVERIFY(pair.openDevice());
    SerialSource source(pair.host());
    lodestone::ProtocolOptions p;
    p.kind = lodestone::ProtocolKind::MotionCal;
    source.setProtocol(p);
    constexpr int kLines = 20000;
    // A plain event loop: QTest::qWaitFor sleeps 10 ms between rounds and would measure itself.
    QEventLoop loop;
    int received = 0;
    connect(&source, &SampleSource::sampleReceived, this, [&] {
      if (++received == kLines) loop.quit();
    });
    QTimer::singleShot(20000, &loop, &QEventLoop::quit);
    source.start();
    QByteArray stream;
    for (int i = 0; i < kLines; ++i) stream += rawLine(i);
    QElapsedTimer clock;
    clock.start();
    std::atomic<bool> ok{true};
    std::thread writer([&] { ok = pair.write(stream); });
    loop.exec();
    const bool all = received == kLines;
    writer.join();
    const double s = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    QVERIFY(ok);
    QVERIFY2(all, qPrintable(QStringLiteral("%1 of %2 samples").arg(received).arg(kLines)));
    qInfo("serial path: %d lines (%lld bytes) in %.3f s = %.0f lines/s, %.2f MB/s", kLines,
          static_cast<long long>(stream.size()), s, kLines / s, static_cast<double>(stream.size()) / s / 1e6);
    QCOMPARE(source.statistics().parse_errors(), quint64(0));
  }
};

QTEST_GUILESS_MAIN(TestSerialSource)
#include "test_serial_source.moc"
