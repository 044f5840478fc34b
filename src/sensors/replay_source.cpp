// ReplaySource: a 10 ms pump compares the elapsed wall time (times the speed factor) with the
// recorded sample times and emits every sample that is due, so timing does not drift with load.
#include "replay_source.h"

#include <QFileInfo>

#include "io/file_access.h"
#include "io/io_error.h"
#include "io/raw_log.h"
#include "io/walk_csv.h"

namespace lodestone::sensors {

namespace {
constexpr int kPumpMs = 10;
constexpr size_t kBatchWhenUnthrottled = 1000;
}  // namespace

ReplaySource::ReplaySource(lodestone::Walk walk, QObject* parent)
    : SampleSource(parent), walk_(std::move(walk)) {
  timer_.setInterval(kPumpMs);
  connect(&timer_, &QTimer::timeout, this, &ReplaySource::pump);
}

QString ReplaySource::id() const {
  return QStringLiteral("replay:%1").arg(QString::fromStdString(walk_.name));
}

std::unique_ptr<ReplaySource> ReplaySource::fromFile(const QString& path, QString* error) {
  const std::filesystem::path file(path.toStdString());
  Walk walk;
  QString notes;
  try {
    const std::string text = read_text_file(file);
    const std::string name = display_path(file);
    if (looks_like_raw_log(text)) {
      RawLog log = parse_raw_log(text, name);
      walk.sensor_id = log.header.source;
      walk.samples = std::move(log.samples);
      if (!log.bad_lines.empty())
        notes = tr("%n bad line(s) skipped; the first, line %1: %2", nullptr, static_cast<int>(log.bad_lines.size()))
                    .arg(log.bad_lines.front().line)
                    .arg(QString::fromStdString(log.bad_lines.front().reason));
      if (log.truncated_tail)
        notes += (notes.isEmpty() ? QString() : QStringLiteral("; ")) + tr("the unfinished last line was dropped");
    } else {
      try {
        WalkCsvOptions o;
        o.name = file.stem().string();
        walk = parse_walk_csv(text, name, o);
      } catch (const IoError& walk_error) {
        // Not a walk (no positions): it may still be a plain t,mx,my,mz calibration log.
        try {
          RawLogReadOptions strict;
          strict.strict = true;
          walk.samples = parse_raw_log(text, name, strict).samples;
        } catch (const IoError&) {
          throw walk_error;
        }
      }
    }
    if (walk.name.empty()) walk.name = file.stem().string();
  } catch (const IoError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return nullptr;
  }
  if (walk.samples.empty()) {
    if (error) *error = tr("%1 holds no samples to replay.").arg(path);
    return nullptr;
  }
  auto source = std::make_unique<ReplaySource>(std::move(walk));
  source->notes_ = notes;
  return source;
}

void ReplaySource::setSpeed(double factor) {
  if (factor >= 0.0) speed_ = factor;
}

void ReplaySource::start() {
  if (walk_.samples.empty()) {
    fail(tr("The walk \"%1\" has no samples to replay.").arg(QString::fromStdString(walk_.name)));
    return;
  }
  setState(State::Connecting);
  next_ = 0;
  clock_.start();
  if (!stepping_) timer_.start();
  setState(State::Streaming);
}

bool ReplaySource::step() {
  if (state() != State::Streaming) return false;
  if (next_ >= walk_.samples.size()) {
    setState(State::Disconnected);
    emit finished();
    return false;
  }
  emit sampleReceived(walk_.samples[next_++]);
  return true;
}

void ReplaySource::stop() {
  timer_.stop();
  setState(State::Disconnected);
}

void ReplaySource::pump() {
  const auto& samples = walk_.samples;
  const double t0 = samples.front().t;
  const double now = clock_.nsecsElapsed() * 1e-9 * speed_;
  size_t budget = speed_ == 0.0 ? kBatchWhenUnthrottled : samples.size();
  while (next_ < samples.size() && budget > 0 && (speed_ == 0.0 || samples[next_].t - t0 <= now)) {
    emit sampleReceived(samples[next_]);
    ++next_;
    --budget;
    if (state() != State::Streaming) return;  // a receiver stopped us
  }
  if (next_ >= samples.size()) {
    timer_.stop();
    setState(State::Disconnected);
    emit finished();
  }
}

}  // namespace lodestone::sensors
