// SimulatedSource: samples the synthetic field at the current position, rotates it into a level
// sensor frame with the current heading and adds Gaussian noise, as a hand-held sensor would read.
#include "simulated_source.h"

#include <algorithm>
#include <cmath>

#include <QPointer>

namespace lodestone::sensors {

SimulatedSource::SimulatedSource(const SimulationParams& params, QObject* parent)
    : SampleSource(parent), params_(params), field_(params.field_seed), rng_(params.noise_seed) {
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &SimulatedSource::catchUp);
  setRate(params.rate_hz);
}

QString SimulatedSource::id() const { return QStringLiteral("sim:demo-%1").arg(params_.field_seed); }

void SimulatedSource::start() {
  if (state() == State::Streaming) return;
  if (!(params_.rate_hz > 0.0)) {
    fail(tr("The simulated sensor needs a positive sample rate."));
    return;
  }
  setState(State::Connecting);
  clock_.start();
  timer_ticks_ = 0;
  timer_.start();
  setState(State::Streaming);
}

void SimulatedSource::catchUp() {
  const double elapsed_s = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  // Half a period of slack: a timer firing a little early or late still owes exactly one sample.
  const auto due = static_cast<quint64>(elapsed_s * params_.rate_hz + 0.5);
  // After a long stall (a debugger, a suspended laptop) at most one second is replayed.
  const auto cap = static_cast<quint64>(std::max(1.0, params_.rate_hz));
  if (due > timer_ticks_ + cap) timer_ticks_ = due - cap;
  const QPointer<SimulatedSource> alive(this);  // a listener may stop or delete the source
  while (alive && timer_ticks_ < due && state() == State::Streaming) {
    ++timer_ticks_;
    tick();
  }
}

void SimulatedSource::stop() {
  timer_.stop();
  setState(State::Disconnected);
}

void SimulatedSource::setPosition(const Point2& p) {
  path_.clear();
  next_waypoint_ = 0;
  position_ = p;
}

void SimulatedSource::setPath(std::vector<Point2> waypoints, double speed_m_s) {
  if (waypoints.empty() || !(speed_m_s > 0.0)) {
    emit errorOccurred(tr("A simulated path needs at least one point and a positive speed."));
    return;
  }
  position_ = waypoints.front();
  path_ = std::move(waypoints);
  next_waypoint_ = 1;
  speed_ = speed_m_s;
}

void SimulatedSource::setRate(double hz) {
  params_.rate_hz = hz;
  // A new rate counts from now, so catchUp() does not owe samples at the new rate for the past.
  if (clock_.isValid()) {
    clock_.start();
    timer_ticks_ = 0;
  }
  if (hz > 0.0) timer_.setInterval(std::max(1, static_cast<int>(std::lround(1000.0 / hz))));
}

void SimulatedSource::advance(double dt) {
  if (path_.empty()) return;
  double step = speed_ * dt;
  while (step > 0.0 && next_waypoint_ < path_.size()) {
    const Point2& target = path_[next_waypoint_];
    const double d = distance(position_, target);
    if (d <= step) {
      position_ = target;
      step -= d;
      ++next_waypoint_;
    } else {
      position_.x += (target.x - position_.x) * step / d;
      position_.y += (target.y - position_.y) * step / d;
      step = 0.0;
    }
  }
  if (next_waypoint_ >= path_.size()) {
    path_.clear();
    emit pathFinished();
  }
}

void SimulatedSource::tick() {
  const Vec3 world = field_.field_at(position_);
  // Level device: sensor y along the heading, sensor x to its right, sensor z up.
  const Vec3 forward(std::cos(heading_), std::sin(heading_), 0.0);
  const Vec3 right(std::sin(heading_), -std::cos(heading_), 0.0);
  RawSample sample;
  sample.t = t_;
  sample.mag = Vec3(world.dot(right), world.dot(forward), world.z());
  for (int k = 0; k < 3; ++k) sample.mag[k] += params_.noise_ut * unit_(rng_);
  sample.mag += params_.hard_iron_ut;
  // At rest the accelerometer reads the reaction to gravity: +g along the sensor's up axis.
  Vec3 accel(0.0, 0.0, params_.gravity);
  for (int k = 0; k < 3; ++k) accel[k] += params_.accel_noise * unit_(rng_);
  sample.accel = accel;
  emit sampleReceived(sample);
  const double dt = 1.0 / params_.rate_hz;
  t_ += dt;
  advance(dt);
}

}  // namespace lodestone::sensors
