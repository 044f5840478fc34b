// A sensor without hardware: a QTimer-driven magnetometer + accelerometer held level in the demo
// building's synthetic field, standing still or walking a scripted path. Deterministic from its seeds.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <QElapsedTimer>
#include <QTimer>

#include "sample_source.h"
#include "sim/demo_site.h"

namespace lodestone::sensors {

struct SimulationParams {
  std::uint64_t field_seed = 1;   // the DemoField of make_demo_project() (DemoOptions::seed = 1)
  std::uint64_t noise_seed = 7;   // sensor noise stream
  double rate_hz = 10.0;          // a typical hand-held logging rate
  double noise_ut = 0.5;          // paper, Table III: sensor std about 0.5 uT
  double accel_noise = 0.05;      // m/s^2, a consumer MEMS accelerometer at rest
  double gravity = 9.81;          // m/s^2
  // A hard-iron offset (uT, sensor frame) added to every reading, so calibration can be tried
  // without hardware; zero is an ideal sensor.
  lodestone::Vec3 hard_iron_ut = lodestone::Vec3::Zero();
};

class SimulatedSource : public SampleSource {
  Q_OBJECT

 public:
  explicit SimulatedSource(const SimulationParams& params = {}, QObject* parent = nullptr);

  QString id() const override;
  void start() override;
  void stop() override;

  // Puts the device at a fixed position (clears any path).
  void setPosition(const lodestone::Point2& p);
  lodestone::Point2 position() const { return position_; }
  // Walks the polyline at speed_m_s from its first point, then stands at the last one and emits
  // pathFinished(). An empty path or a non-positive speed is rejected with errorOccurred().
  void setPath(std::vector<lodestone::Point2> waypoints, double speed_m_s);
  bool walking() const { return !path_.empty(); }
  // Direction the device's y axis points, radians counter-clockwise from site +x (device held
  // level, screen up), as in core/sim. The default pi/2 faces +y like the demo survey: X' = x, Y' = y.
  void setHeading(double radians) { heading_ = radians; }
  double heading() const { return heading_; }
  void setRate(double hz);
  double rate() const { return params_.rate_hz; }

  // Produces the next sample (advancing time and the path by one period) and emits it; the timer
  // calls this, tests may call it directly for a deterministic stream.
  void tick();

 signals:
  void pathFinished();

 private:
  void advance(double dt);
  // Timer slot: emits every sample the wall clock says is due since start(), as a real device's
  // buffer would deliver them after a stall, so a late timer never lowers the rate silently.
  void catchUp();

  SimulationParams params_;
  lodestone::DemoField field_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  QTimer timer_;
  QElapsedTimer clock_;     // since start(), for catchUp()
  quint64 timer_ticks_ = 0; // samples catchUp() emitted since start()
  lodestone::Point2 position_;
  double heading_ = 1.5707963267948966;
  double t_ = 0.0;
  std::vector<lodestone::Point2> path_;
  size_t next_waypoint_ = 0;
  double speed_ = 0.0;
};

}  // namespace lodestone::sensors
