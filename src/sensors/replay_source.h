// Plays a recorded lodestone::Walk back as a live sensor: samples are emitted at their recorded
// times, scaled by a speed factor (1 = real time, 0 = as fast as the event loop allows), or one by
// one with step(). Loads Lodestone raw logs and the walk CSV formats the importers read.
#pragma once

#include <memory>

#include <QElapsedTimer>
#include <QTimer>

#include "sample_source.h"
#include "survey/walk.h"

namespace lodestone::sensors {

class ReplaySource : public SampleSource {
  Q_OBJECT

 public:
  explicit ReplaySource(lodestone::Walk walk, QObject* parent = nullptr);
  // A raw log (see core/io/raw_log.h; its recorded source becomes walk().sensor_id) or a walk CSV
  // (standard or Kok-Solin headers). nullptr with *error set when neither reads. Lines a raw log
  // had to skip are summarised in loadNotes().
  static std::unique_ptr<ReplaySource> fromFile(const QString& path, QString* error = nullptr);
  QString loadNotes() const { return notes_; }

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

  // Stepwise mode: start() emits nothing and each step() emits the next sample (for stepping
  // through a recording while watching the pages). Switching mode takes effect at the next start().
  void setStepping(bool stepping) { stepping_ = stepping; }
  bool stepping() const { return stepping_; }
  // Emits the next sample; false (and finished()) when none is left or the source is not started.
  bool step();

 signals:
  void finished();

 private:
  void pump();

  lodestone::Walk walk_;
  QTimer timer_;
  QElapsedTimer clock_;
  double speed_ = 1.0;
  size_t next_ = 0;
  bool stepping_ = false;
  QString notes_;
};

}  // namespace lodestone::sensors
