// Odometry sources: device heading from orientation, gyro or travel direction; the Kok-Solin
// truth-noise model; wheel columns; step-and-heading PDR; and dead reckoning.
#include "motion/odometry.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "io/csv_reader.h"
#include "io/io_error.h"

namespace lodestone {

namespace {

constexpr double kPi = std::numbers::pi;

double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

// Unwraps a sequence of angles in place (each step taken as the shortest turn).
void unwrap(std::vector<double>& a) {
  for (size_t i = 1; i < a.size(); ++i) a[i] = a[i - 1] + wrap_pi(a[i] - a[i - 1]);
}

bool has_full_truth(const Walk& w) {
  for (size_t i = 0; i < w.samples.size(); ++i)
    if (!w.position_of_sample(i)) return false;
  return true;
}

// Direction of travel at each sample: towards the first later sample at least `min_m` away;
// NaN where the rest of the walk stays within min_m.
std::vector<double> travel_direction(const Walk& w, double min_m) {
  const size_t n = w.samples.size();
  std::vector<double> dir(n, std::nan(""));
  std::vector<Point2> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = *w.position_of_sample(i);
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    if (j < i) j = i;
    while (j < n && distance(p[i], p[j]) < min_m) ++j;
    if (j == n) break;
    dir[i] = std::atan2(p[j].y - p[i].y, p[j].x - p[i].x);
  }
  return dir;
}

// Holds the last defined value over NaNs (and the first defined one before it).
void hold(std::vector<double>& a) {
  double last = std::nan("");
  for (double v : a)
    if (std::isfinite(v)) {
      last = v;
      break;
    }
  for (double& v : a) {
    if (std::isfinite(v)) last = v;
    else v = last;
  }
}

}  // namespace

std::string_view odometry_source_key(OdometrySource s) {
  switch (s) {
    case OdometrySource::Columns: return "columns";
    case OdometrySource::Pdr: return "pdr";
    case OdometrySource::TruthNoise: return "truth-noise";
  }
  return "columns";
}

std::optional<OdometrySource> odometry_source_from_key(std::string_view key) {
  for (auto s : {OdometrySource::Columns, OdometrySource::Pdr, OdometrySource::TruthNoise})
    if (odometry_source_key(s) == key) return s;
  return std::nullopt;
}

double SeededGaussian::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia's polar method on 53-bit uniforms in (-1, 1).
  for (;;) {
    const double u = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-52 - 1.0;
    const double v = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-52 - 1.0;
    const double s = u * u + v * v;
    if (s >= 1.0 || s == 0.0) continue;
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
}

std::vector<double> device_heading(const Walk& walk) {
  const size_t n = walk.samples.size();
  std::vector<double> h;
  if (n == 0) return h;
  // Streams interleaved with the magnetometer (the competition data) miss an orientation or a
  // gyroscope reading here and there: a source counts when at least half the samples have it,
  // and the heading is held over the gaps.
  size_t with_q = 0, with_gyro_up = 0;
  for (const auto& s : walk.samples) {
    with_q += s.orientation.has_value() ? 1 : 0;
    with_gyro_up += s.gyro.has_value() && s.up_in_sensor().has_value() ? 1 : 0;
  }
  if (2 * with_q >= n) {
    // The sensor axis with the smallest mean |vertical component| has a well-defined horizontal
    // direction throughout (a yaw angle of an axis that points up would be noise).
    std::array<double, 3> vertical{0, 0, 0};
    for (const auto& s : walk.samples)
      if (s.orientation)
        for (int a = 0; a < 3; ++a) vertical[static_cast<size_t>(a)] += std::abs((*s.orientation * Vec3::Unit(a)).z());
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (vertical[static_cast<size_t>(a)] < vertical[static_cast<size_t>(axis)]) axis = a;
    h.resize(n);
    for (size_t i = 0; i < n; ++i) {
      if (!walk.samples[i].orientation) {
        h[i] = std::nan("");
        continue;
      }
      const Vec3 d = *walk.samples[i].orientation * Vec3::Unit(axis);
      h[i] = std::hypot(d.x(), d.y()) > 0.2 ? std::atan2(d.y(), d.x()) : std::nan("");
    }
    hold(h);
    if (!std::isfinite(h[0])) return {};
    unwrap(h);
    return h;
  }
  if (2 * with_gyro_up >= n) {
    h.assign(n, 0.0);
    double rate = 0;  // the last known turn rate, held over gaps
    for (size_t i = 1; i < n; ++i) {
      const RawSample& s = walk.samples[i - 1];
      if (s.gyro && s.up_in_sensor()) rate = s.gyro->dot(s.up_in_sensor()->normalized());
      h[i] = h[i - 1] + rate * (walk.samples[i].t - s.t);
    }
    return h;
  }
  if (has_full_truth(walk)) {
    h = travel_direction(walk, 0.2);
    hold(h);
    if (!std::isfinite(h[0])) return {};
    unwrap(h);
    return h;
  }
  return {};
}

Odometry truth_noise_odometry(const Walk& walk, const OdometryParams& params) {
  const size_t n = walk.samples.size();
  if (n == 0 || !has_full_truth(walk))
    throw std::invalid_argument("truth-noise odometry needs a ground-truth position for every sample of '" + walk.name + "'");
  std::vector<double> psi = device_heading(walk);
  if (psi.size() != n) throw std::invalid_argument("truth-noise odometry: no heading for '" + walk.name + "'");
  // Turn the body frame so that forward is the mean direction of travel.
  const std::vector<double> dir = travel_direction(walk, 0.2);
  double s = 0, c = 0;
  for (size_t i = 0; i < n; ++i)
    if (std::isfinite(dir[i])) {
      s += std::sin(dir[i] - psi[i]);
      c += std::cos(dir[i] - psi[i]);
    }
  const double offset = (s != 0 || c != 0) ? std::atan2(s, c) : 0.0;
  for (double& v : psi) v += offset;

  Odometry odo;
  odo.source = OdometrySource::TruthNoise;
  odo.steps.resize(n);
  SeededGaussian noise(params.seed);
  const double sp = std::sqrt(params.pos_noise_var_m2), sh = std::sqrt(params.heading_noise_var_rad2);
  for (size_t k = 1; k < n; ++k) {
    const Point2 a = *walk.position_of_sample(k - 1), b = *walk.position_of_sample(k);
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double cp = std::cos(psi[k - 1]), sn = std::sin(psi[k - 1]);
    OdometryStep& st = odo.steps[k];
    st.dt_s = walk.samples[k].t - walk.samples[k - 1].t;
    st.forward_m = cp * dx + sn * dy + sp * noise.next();
    st.lateral_m = -sn * dx + cp * dy + sp * noise.next();
    st.dtheta_rad = (psi[k] - psi[k - 1]) + params.heading_bias_rad_s * st.dt_s + sh * noise.next();
  }
  char note[256];
  std::snprintf(note, sizeof note,
                "truth-noise: odometry simulated from ground truth (Kok & Solin model: position noise var %g m^2, "
                "heading noise var %g rad^2, heading bias %g rad/s, seed %llu)",
                params.pos_noise_var_m2, params.heading_noise_var_rad2, params.heading_bias_rad_s,
                static_cast<unsigned long long>(params.seed));
  odo.note = note;
  return odo;
}

Odometry velocity_odometry(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& w) {
  if (t.size() != v.size() || t.size() != w.size())
    throw std::invalid_argument("velocity odometry: t, v and w differ in length");
  Odometry odo;
  odo.source = OdometrySource::Columns;
  odo.steps.resize(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k]))
      throw std::invalid_argument("velocity odometry: value " + std::to_string(k) + " is not finite");
    if (k == 0) continue;
    const double dt = t[k] - t[k - 1];
    if (dt < 0) throw std::invalid_argument("velocity odometry: time goes backwards at " + std::to_string(k));
    odo.steps[k] = {dt, v[k - 1] * dt, 0.0, w[k - 1] * dt};
  }
  odo.note = "columns: wheel odometry v, w";
  return odo;
}

Odometry column_odometry(const std::filesystem::path& csv, const Walk& walk, std::string_view v_column,
                         std::string_view w_column) {
  const CsvTable table = read_csv(csv);
  const auto vc = table.column(v_column), wc = table.column(w_column);
  if (!vc || !wc)
    throw IoError(IoError::Kind::BadFormat, table.source + ": --odometry columns needs columns '" + std::string(v_column) +
                                                "' and '" + std::string(w_column) + "'");
  if (table.rows.size() != walk.samples.size())
    throw IoError(IoError::Kind::BadFormat, table.source + ": " + std::to_string(table.rows.size()) +
                                                " rows but the walk has " + std::to_string(walk.samples.size()) + " samples");
  std::vector<double> t, v, w;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const double vv = table.number(table.rows[i], *vc), ww = table.number(table.rows[i], *wc);
    if (!std::isfinite(vv) || !std::isfinite(ww))
      throw IoError(IoError::Kind::BadFormat, table.where(table.rows[i]) + ": v and w must be finite");
    t.push_back(walk.samples[i].t);
    v.push_back(vv);
    w.push_back(ww);
  }
  return velocity_odometry(t, v, w);
}

Odometry pdr_odometry(const Walk& walk, const OdometryParams& params) {
  const size_t n = walk.samples.size();
  size_t with_accel = 0;
  for (const auto& s : walk.samples) with_accel += s.accel ? 1 : 0;
  if (n == 0 || 2 * with_accel < n)
    throw std::invalid_argument("pdr odometry needs an accelerometer reading on most samples of '" + walk.name + "'");
  const std::vector<double> psi = device_heading(walk);
  if (psi.size() != n) throw std::invalid_argument("pdr odometry: no heading (orientation or gyroscope) for '" + walk.name + "'");
  // Samples without an accelerometer reading hold the previous magnitude (they cannot be peaks).
  std::vector<double> mag(n);
  double last = 9.81;
  for (size_t i = 0; i < n; ++i) {
    if (walk.samples[i].accel) last = walk.samples[i].accel->norm();
    mag[i] = last;
  }
  Odometry odo;
  odo.source = OdometrySource::Pdr;
  odo.steps.resize(n);
  // Running mean of |a| over about one second (an exponential average with that time constant).
  double mean = n ? mag[0] : 0.0;
  double last_step_t = -1e300;
  for (size_t k = 1; k < n; ++k) {
    const double dt = walk.samples[k].t - walk.samples[k - 1].t;
    const double alpha = std::min(1.0, std::max(0.0, dt) / 1.0);
    mean += alpha * (mag[k] - mean);
    odo.steps[k].dt_s = dt;
    odo.steps[k].dtheta_rad = psi[k] - psi[k - 1];
    const bool peak = k + 1 < n && mag[k] >= mag[k - 1] && mag[k] > mag[k + 1];
    if (peak && mag[k] - mean > params.step_accel_threshold &&
        walk.samples[k].t - last_step_t >= params.step_min_interval_s) {
      odo.steps[k].forward_m = params.step_length_m;
      last_step_t = walk.samples[k].t;
      ++odo.steps_detected;
    }
  }
  char note[200];
  std::snprintf(note, sizeof note, "pdr: %zu steps of %g m (threshold %g m/s^2), heading from %s", odo.steps_detected,
                params.step_length_m, params.step_accel_threshold,
                walk.samples.empty() || !walk.samples[0].orientation ? "gyroscope" : "orientation");
  odo.note = note;
  return odo;
}

std::vector<Pose2> integrate_odometry(const std::vector<OdometryStep>& steps, const Pose2& start) {
  std::vector<Pose2> out;
  out.reserve(steps.size());
  Pose2 p = start;
  for (const OdometryStep& s : steps) {
    const double c = std::cos(p.th), sn = std::sin(p.th);
    p.x += c * s.forward_m - sn * s.lateral_m;
    p.y += sn * s.forward_m + c * s.lateral_m;
    p.th += s.dtheta_rad;
    out.push_back(p);
  }
  return out;
}

}  // namespace lodestone
