// Recording and replay: a source recorded by RawLogRecorder replays identically (stepwise and at
// speed), the log on disk is complete after each burst without closing (a crash loses nothing
// flushed), replay reads walk CSVs and plain calibration CSVs, and the sample counters see gaps.
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "io/raw_log.h"
#include "raw_log_recorder.h"
#include "replay_source.h"
#include "simulated_source.h"

using lodestone::RawSample;
using lodestone::sensors::RawLogRecorder;
using lodestone::sensors::ReplaySource;
using lodestone::sensors::SampleSource;
using lodestone::sensors::SimulatedSource;

namespace {
void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}
}  // namespace

class TestRecordingReplay : public QObject {
  Q_OBJECT

 private slots:
  void recordedSimulatorReplaysIdentically() {
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("sim.log"));
    lodestone::sensors::SimulationParams p;
    p.hard_iron_ut = lodestone::Vec3(12.0, -7.0, 30.0);
    SimulatedSource sim(p);
    QList<RawSample> sent;
    connect(&sim, &SampleSource::sampleReceived, this, [&](const RawSample& s) { sent << s; });
    RawLogRecorder recorder(&sim, log, QStringLiteral("sim:demo?offset=12,-7,30"));
    QString e;
    QVERIFY2(recorder.start(&e), qPrintable(e));
    for (int i = 0; i < 25; ++i) sim.tick();
    QCoreApplication::processEvents();  // the per-burst flush
    // Not closed yet: what is on disk is what a crash now would leave.
    QCOMPARE(lodestone::read_raw_log(log.toStdString()).samples.size(), std::size_t(25));
    for (int i = 0; i < 25; ++i) sim.tick();
    recorder.stop();
    QCOMPARE(recorder.written(), quint64(50));
    sim.tick();  // after stop(): not recorded
    QCOMPARE(lodestone::read_raw_log(log.toStdString()).samples.size(), std::size_t(50));

    auto replay = ReplaySource::fromFile(log, &e);
    QVERIFY2(replay, qPrintable(e));
    QCOMPARE(replay->walk().sensor_id, std::string("sim:demo?offset=12,-7,30"));
    QVERIFY(replay->loadNotes().isEmpty());
    replay->setStepping(true);
    QList<RawSample> got;
    connect(replay.get(), &SampleSource::sampleReceived, this, [&](const RawSample& s) { got << s; });
    QSignalSpy finished(replay.get(), &ReplaySource::finished);
    replay->start();
    QCoreApplication::processEvents();
    QCOMPARE(got.size(), 0);  // stepwise: nothing until step()
    while (replay->step()) {
    }
    QCOMPARE(finished.size(), 1);
    QCOMPARE(got.size(), 50);
    for (int i = 0; i < 50; ++i) {
      QCOMPARE(got[i].t, sent[i].t);
      QCOMPARE(got[i].mag, sent[i].mag);  // bit-exact
      QCOMPARE(*got[i].accel, *sent[i].accel);
    }
    QVERIFY((got[0].mag - sent[0].mag).norm() == 0.0 && got[0].mag.x() > 5.0);  // the offset is in the data
  }

  void replayAtSpeedKeepsTheRecordedRhythm() {
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("r.log"));
    QByteArray text = "# lodestone-raw-log 1\n# source: test\nt,mx,my,mz,ax,ay,az\n";
    for (int i = 0; i < 21; ++i) text += QByteArray::number(i * 0.05) + ",20,0,-40,,,\n";  // 1 s at 20 Hz
    writeText(log, text);
    auto replay = ReplaySource::fromFile(log);
    QVERIFY(replay);
    replay->setSpeed(4.0);  // 1 s of recording in 0.25 s
    QSignalSpy finished(replay.get(), &ReplaySource::finished);
    QElapsedTimer clock;
    clock.start();
    replay->start();
    QVERIFY(finished.wait(3000));
    QVERIFY2(clock.elapsed() >= 200, qPrintable(QString::number(clock.elapsed())));
    QCOMPARE(replay->emitted(), std::size_t(21));
    QCOMPARE(replay->statistics().samples, quint64(21));
  }

  void replayReadsWalkAndCalibrationCsvAndReportsDamage() {
    QTemporaryDir dir;
    const QString walk = dir.filePath(QStringLiteral("walk.csv"));
    writeText(walk, "t,x,y,mx,my,mz\n0,1,1,20,1,-40\n0.1,1.1,1,21,1,-40\n");
    QString e;
    auto w = ReplaySource::fromFile(walk, &e);
    QVERIFY2(w, qPrintable(e));
    QCOMPARE(w->walk().samples.size(), std::size_t(2));
    QCOMPARE(w->walk().samples[1].mag.x(), 21.0);

    const QString cal = dir.filePath(QStringLiteral("cal.csv"));
    writeText(cal, "t,mx,my,mz,ax,ay,az\n0,20,1,-40,0,0,9.8\n0.1,21,1,-40,0,0,9.8\n");
    auto c = ReplaySource::fromFile(cal, &e);
    QVERIFY2(c, qPrintable(e));
    QCOMPARE(c->walk().samples.size(), std::size_t(2));

    const QString cut = dir.filePath(QStringLiteral("cut.log"));
    writeText(cut, "# lodestone-raw-log 1\nt,mx,my,mz,ax,ay,az\n0,1,2,3,,,\n0.1,x,2,3,,,\n0.2,1,2,3,,,\n0.3,1,2");
    auto d = ReplaySource::fromFile(cut, &e);
    QVERIFY2(d, qPrintable(e));
    QCOMPARE(d->walk().samples.size(), std::size_t(2));
    QVERIFY2(d->loadNotes().contains(QStringLiteral("line 4")), qPrintable(d->loadNotes()));
    QVERIFY2(d->loadNotes().contains(QStringLiteral("unfinished")), qPrintable(d->loadNotes()));

    const QString junk = dir.filePath(QStringLiteral("junk.txt"));
    writeText(junk, "hello\nworld\n");
    QVERIFY(!ReplaySource::fromFile(junk, &e));
    QVERIFY2(e.contains(QStringLiteral("junk.txt")), qPrintable(e));
  }

  void recorderRefusesAMissingFolder() {
    SimulatedSource sim;
    RawLogRecorder recorder(&sim, QStringLiteral("/nonexistent-lodestone/x.log"));
    QString e;
    QVERIFY(!recorder.start(&e));
    QVERIFY2(e.contains(QStringLiteral("/nonexistent-lodestone")), qPrintable(e));
  }

  void statisticsCountGapsAndDrops() {
    lodestone::Walk walk;
    walk.name = "gappy";
    for (int i = 0; i <= 30; ++i) {
      if (i > 10 && i < 20) continue;  // 9 readings missing
      RawSample s;
      s.t = 0.1 * i;
      walk.samples.push_back(s);
    }
    ReplaySource replay(walk);
    replay.setStepping(true);
    replay.start();
    while (replay.step()) {
    }
    const auto st = replay.statistics();
    QCOMPARE(st.samples, quint64(22));
    QCOMPARE(st.gaps, quint64(1));
    QCOMPARE(st.dropped, quint64(9));
    QCOMPARE(st.last_sample_t, 3.0);
    QVERIFY(st.last_sample_age_s >= 0.0);
    QCOMPARE(st.parse_errors(), quint64(0));
  }
};

QTEST_GUILESS_MAIN(TestRecordingReplay)
#include "test_recording_replay.moc"
