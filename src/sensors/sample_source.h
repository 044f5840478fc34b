// The one interface every sensor transport implements: a QObject that streams lodestone::RawSample
// values (magnetometer in uT, optional accelerometer) and reports its connection state and errors.
#pragma once

#include <QByteArray>
#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QString>

#include "field/raw_sample.h"
#include "source_statistics.h"

Q_DECLARE_METATYPE(lodestone::RawSample)

namespace lodestone::sensors {

class SampleSource : public QObject {
  Q_OBJECT
  Q_PROPERTY(State state READ state NOTIFY stateChanged)
  Q_PROPERTY(QString id READ id CONSTANT)

 public:
  enum class State { Disconnected, Connecting, Streaming, Error };
  Q_ENUM(State)

  explicit SampleSource(QObject* parent = nullptr);
  ~SampleSource() override;

  // A stable identifier of the device behind the source ("sim:demo", "replay:walk 1",
  // "serial:/dev/ttyACM0"), stored with calibrations and fingerprints.
  virtual QString id() const = 0;
  State state() const { return state_; }
  static QString stateName(State s);

  // Counters of this source. The default has the sample counters every source gets for free (each
  // emitted sampleReceived is counted); parsing sources add their parser's reject reasons.
  virtual SourceStatistics statistics() const;
  // Writes bytes to the device (a command, MotionCal's 68-byte calibration packet). False when the
  // source has no way to talk back or is not connected; the default has none.
  virtual bool sendToDevice(const QByteArray& bytes);

 public slots:
  virtual void start() = 0;
  virtual void stop() = 0;

 signals:
  void sampleReceived(const lodestone::RawSample& sample);
  void stateChanged(lodestone::sensors::SampleSource::State state);
  void errorOccurred(const QString& message);

 protected:
  void setState(State s);
  // Enters the Error state and emits errorOccurred(message).
  void fail(const QString& message);
  // Host seconds since this source was created (monotonic), the time base of statistics.
  double hostSeconds() const { return static_cast<double>(host_clock_.nsecsElapsed()) * 1e-9; }

 private:
  State state_ = State::Disconnected;
  QElapsedTimer host_clock_;
  SampleCounter counter_;
};

}  // namespace lodestone::sensors
