// ReplaySource: a 10 ms pump compares the elapsed wall time (times the speed factor) with the
// recorded sample times and emits every sample that is due, so timing does not drift with load.
#include "replay_source.h"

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
  timer_.start();
  setState(State::Streaming);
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
