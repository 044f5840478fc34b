// Plays a recorded lodestone::Walk back as a live sensor: samples are emitted at their recorded
// times, scaled by a speed factor (1 = real time, 0 = as fast as the event loop allows).
#pragma once

#include <QElapsedTimer>
#include <QTimer>

#include "sample_source.h"
#include "survey/walk.h"

namespace lodestone::sensors {

class ReplaySource : public SampleSource {
  Q_OBJECT

 public:
  explicit ReplaySource(lodestone::Walk walk, QObject* parent = nullptr);

  QString id() const override;
  // Starts from the first sample. An empty walk enters the Error state.
  void start() override;
  void stop() override;

  // Speed factor: 1 real time, 2 twice as fast; 0 emits everything as fast as possible (in
  // batches, so the GUI stays responsive). Negative values are rejected (ignored).
  void setSpeed(double factor);
  double speed() const { return speed_; }
  const lodestone::Walk& walk() const { return walk_; }
  size_t emitted() const { return next_; }  // samples emitted since start()

 signals:
  void finished();

 private:
  void pump();

  lodestone::Walk walk_;
  QTimer timer_;
  QElapsedTimer clock_;
  double speed_ = 1.0;
  size_t next_ = 0;
};

}  // namespace lodestone::sensors
