// The one interface every sensor transport implements: a QObject that streams lodestone::RawSample
// values (magnetometer in uT, optional accelerometer) and reports its connection state and errors.
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>

#include "field/raw_sample.h"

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

 private:
  State state_ = State::Disconnected;
};

}  // namespace lodestone::sensors
