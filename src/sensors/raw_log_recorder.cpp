// RawLogRecorder: one write per sample, one flush per event-loop turn (a zero-interval single-shot
// timer coalesces the samples of one serial read), so the cost stays small at 200 Hz.
#include "raw_log_recorder.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>

#include "io/io_error.h"

namespace lodestone::sensors {

RawLogRecorder::RawLogRecorder(SampleSource* source, const QString& path, const QString& description,
                               QObject* parent)
    : QObject(parent), source_(source), path_(path), description_(description) {
  flush_.setSingleShot(true);
  flush_.setInterval(0);
  connect(&flush_, &QTimer::timeout, this, &RawLogRecorder::flush);
}

RawLogRecorder::~RawLogRecorder() {
  if (writer_) {
    try {
      writer_->close();
    } catch (const lodestone::IoError&) {  // nothing to tell from a destructor; written lines stay
    }
  }
}

bool RawLogRecorder::start(QString* error) {
  if (recording_) return true;
  if (!source_) {
    if (error) *error = tr("There is no source to record.");
    return false;
  }
  const QFileInfo dir(QFileInfo(path_).absolutePath());
  if (!dir.isDir() || !dir.isWritable()) {
    if (error) *error = tr("Cannot write %1: the folder %2 does not exist or is not writable.").arg(path_, dir.filePath());
    return false;
  }
  writer_.reset();
  connection_ = connect(source_, &SampleSource::sampleReceived, this, &RawLogRecorder::onSample);
  recording_ = true;
  return true;
}

void RawLogRecorder::stop() {
  if (!recording_) return;
  recording_ = false;
  disconnect(connection_);
  flush_.stop();
  if (!writer_) return;
  try {
    writer_->close();
  } catch (const lodestone::IoError& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
  }
}

void RawLogRecorder::onSample(const lodestone::RawSample& sample) {
  try {
    if (!writer_) {
      lodestone::RawLogHeader h;
      h.source = (description_.isEmpty() ? source_->id() : description_).toStdString();
      h.protocol = source_->statistics().protocol.toStdString();
      h.extra.emplace_back("started", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString());
      writer_ = std::make_unique<lodestone::RawLogWriter>(QDir::toNativeSeparators(path_).toStdString(), h);
    }
    writer_->write(sample);
  } catch (const lodestone::IoError& e) {
    abort(QString::fromStdString(e.what()));
    return;
  }
  if (!flush_.isActive()) flush_.start();
}

void RawLogRecorder::flush() {
  if (!writer_) return;
  try {
    writer_->flush();
  } catch (const lodestone::IoError& e) {
    abort(QString::fromStdString(e.what()));
  }
}

void RawLogRecorder::abort(const QString& message) {
  recording_ = false;
  disconnect(connection_);
  flush_.stop();
  emit errorOccurred(tr("Recording stopped: %1").arg(message));
}

}  // namespace lodestone::sensors
