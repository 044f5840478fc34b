// Records every sample of a source into a Lodestone raw log (core/io/raw_log.h) while it streams.
// The file is created at the first sample, when the protocol of an auto-detecting source is known,
// and flushed after each burst of samples, so a crash loses at most the burst being handled.
#pragma once

#include <memory>

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include "io/raw_log.h"
#include "sample_source.h"

namespace lodestone::sensors {

class RawLogRecorder : public QObject {
  Q_OBJECT

 public:
  // Records `source` (not owned; it must outlive recording or be deleted, which stops it) to
  // `path`, overwriting it. `description` is written as the source line (a URI is best);
  // empty uses source->id().
  RawLogRecorder(SampleSource* source, const QString& path, const QString& description = {},
                 QObject* parent = nullptr);
  ~RawLogRecorder() override;

  bool recording() const { return recording_; }
  quint64 written() const { return writer_ ? writer_->written() : 0; }
  QString path() const { return path_; }

 public slots:
  // Begins taking samples. False with *error when the folder is missing or not writable.
  bool start(QString* error = nullptr);
  // Flushes and closes the file; what was written stays. Idempotent.
  void stop();

 signals:
  // Writing failed (disk full, file removed): recording stops, the samples written so far stay.
  void errorOccurred(const QString& message);

 private:
  void onSample(const lodestone::RawSample& sample);
  void flush();
  void abort(const QString& message);

  QPointer<SampleSource> source_;
  QString path_;
  QString description_;
  std::unique_ptr<lodestone::RawLogWriter> writer_;
  QTimer flush_;
  QMetaObject::Connection connection_;
  bool recording_ = false;
};

}  // namespace lodestone::sensors
