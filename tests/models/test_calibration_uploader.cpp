// "Send calibration" to a MotionCal-firmware device: confirmed only when the Cal1/Cal2 echo
// matches the packet, never on a wrong echo or silence; sources that cannot echo are refused.
#include <cmath>

#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include "calibration_uploader.h"
#include "protocols/motioncal_calibration_packet.h"
#include "sample_source.h"

using lodestone::models::CalibrationUploader;
using Status = CalibrationUploader::Status;

namespace {

double printed(double v) { return std::round(v * 100.0) / 100.0; }  // Serial.print(float): 2 decimals

// A MotionCal-firmware device: parses the packet it is sent and echoes Cal1/Cal2 as the sketch
// prints them, after `staleEchoes` echoes of its previous (zero) calibration.
class FakeMotionCalDevice : public lodestone::sensors::SampleSource {
  Q_OBJECT

 public:
  enum class Reply { Correct, WrongOffset, WrongMatrix, Silent };
  Reply reply = Reply::Correct;
  int staleEchoes = 0;
  QByteArray received;

  QString id() const override { return QStringLiteral("fake:motioncal"); }
  void start() override { setState(State::Streaming); }
  void stop() override { setState(State::Disconnected); }
  bool sendToDevice(const QByteArray& bytes) override {
    received = bytes;
    const auto parsed = lodestone::parse_motioncal_calibration_packet(
        std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
    if (!parsed || reply == Reply::Silent) return true;
    lodestone::MotionCalCalibration c = *parsed;
    QTimer::singleShot(10, this, [this, c] {
      for (int i = 0; i < staleEchoes; ++i) echo(lodestone::MotionCalCalibration{});
      lodestone::MotionCalCalibration e = c;
      if (reply == Reply::WrongOffset) e.hard_iron_ut.x() += 0.5;
      if (reply == Reply::WrongMatrix) e.soft_iron(0, 1) = e.soft_iron(1, 0) = 0.2;
      echo(e);
    });
    return true;
  }

 signals:
  void calibrationEchoReceived(const lodestone::CalibrationEcho& echo);

 private:
  void echo(const lodestone::MotionCalCalibration& c) {
    lodestone::CalibrationEcho cal1;
    cal1.kind = lodestone::CalibrationEcho::Kind::Offsets;
    for (int k = 0; k < 3; ++k) cal1.hard_iron_ut[k] = printed(c.hard_iron_ut[k]);
    cal1.field_ut = printed(c.field_ut);
    emit calibrationEchoReceived(cal1);
    lodestone::CalibrationEcho cal2;
    cal2.kind = lodestone::CalibrationEcho::Kind::SoftIron;
    cal2.soft_iron = c.soft_iron.unaryExpr([](double v) { return printed(v); });
    emit calibrationEchoReceived(cal2);
  }
};

// A sensor that cannot talk back.
class MuteSource : public lodestone::sensors::SampleSource {
  Q_OBJECT

 public:
  QString id() const override { return QStringLiteral("fake:mute"); }
  void start() override {}
  void stop() override {}
};

lodestone::Calibration shimmer() {
  lodestone::Calibration c;
  c.model = lodestone::CalibrationModel::Ellipsoid;
  c.offset = lodestone::Vec3(15.0, 7.25, -11.25);
  c.matrix << 1.02, 0.013, 0.0, 0.013, 0.985, -0.004, 0.0, -0.004, 0.996;
  c.field_ut = 48.71;
  return c;
}

Status run(FakeMotionCalDevice& device, int timeoutMs = 300) {
  CalibrationUploader up;
  up.setTimeoutMs(timeoutMs);
  if (!up.send(&device, shimmer()) || up.status() != Status::Waiting) return up.status();
  (void)QTest::qWaitFor([&] { return up.status() != Status::Waiting; }, timeoutMs + 2000);
  return up.status();
}

}  // namespace

class TestCalibrationUploader : public QObject {
  Q_OBJECT

 private slots:
  void sendsTheMotionCalPacket() {
    FakeMotionCalDevice device;
    QCOMPARE(run(device), Status::Confirmed);
    QCOMPARE(device.received.size(), 68);
    QCOMPARE(static_cast<unsigned char>(device.received[0]), 117);
    QCOMPARE(static_cast<unsigned char>(device.received[1]), 84);
  }

  void oldEchoesBeforeTheNewOneStillConfirm() {
    FakeMotionCalDevice device;
    device.staleEchoes = 2;
    QCOMPARE(run(device), Status::Confirmed);
  }

  void wrongEchoIsAMismatch() {
    FakeMotionCalDevice device;
    device.reply = FakeMotionCalDevice::Reply::WrongOffset;
    QCOMPARE(run(device), Status::Mismatch);
    device.reply = FakeMotionCalDevice::Reply::WrongMatrix;
    QCOMPARE(run(device), Status::Mismatch);
  }

  void silenceTimesOut() {
    FakeMotionCalDevice device;
    device.reply = FakeMotionCalDevice::Reply::Silent;
    QCOMPARE(run(device, 150), Status::TimedOut);
  }

  void aSourceWithoutEchoIsRefused() {
    MuteSource mute;
    CalibrationUploader up;
    QVERIFY(!CalibrationUploader::canConfirm(&mute));
    QVERIFY(!up.send(&mute, shimmer()));
    QCOMPARE(up.status(), Status::Failed);
    QVERIFY(!up.message().isEmpty());
  }

  void nonFiniteValuesAreNotSent() {
    FakeMotionCalDevice device;
    lodestone::Calibration c = shimmer();
    c.offset.x() = std::nan("");
    CalibrationUploader up;
    QVERIFY(!up.send(&device, c));
    QCOMPARE(up.status(), Status::Failed);
    QVERIFY(device.received.isEmpty());
  }
};

QTEST_MAIN(TestCalibrationUploader)
#include "test_calibration_uploader.moc"
