// SensorMonitorModel: ring buffer, coalesced refresh and display decimation of the live sensor.
#include "sensor_monitor_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "source_manager.h"

namespace lodestone::models {

namespace {

constexpr size_t kRingCapacity = 16384;  // 60 s at 250 Hz: the longest window at the fastest sensors
constexpr int kHeartbeatMs = 500;
constexpr double kMaxForwardJumpS = 3600.0;  // a device clock that jumps this far restarted

double seriesValue(const lodestone::RawSample& s, int series) {
  return series == SensorMonitorModel::SeriesF ? s.mag.norm() : s.mag[series];
}

// A range covering [lo, hi] with a margin, on a grid so that the axis does not move with every
// noisy reading, only when the data leave it.
AxisRange niceRange(double lo, double hi) {
  if (!(lo <= hi)) return {0.0, 1.0};
  const double span = hi - lo;
  const double step = span > 40.0 ? 10.0 : span > 8.0 ? 2.0 : 0.5;
  const double pad = std::max(step, 0.1 * span);
  return {std::floor((lo - pad) / step) * step, std::ceil((hi + pad) / step) * step};
}

}  // namespace

SensorMonitorModel::SensorMonitorModel(SourceManager* sources, QObject* parent)
    : QObject(parent), sources_(sources), ring_(kRingCapacity) {
  refresh_.setSingleShot(true);
  refresh_.setInterval(kMinRefreshMs);
  connect(&refresh_, &QTimer::timeout, this, &SensorMonitorModel::refreshNow);
  heartbeat_.setInterval(kHeartbeatMs);
  connect(&heartbeat_, &QTimer::timeout, this, [this] {
    if (!refresh_.isActive()) refreshNow();
  });
  connect(sources_, &SourceManager::sourceChanged, this, &SensorMonitorModel::onSourceChanged);
  connect(sources_, &SourceManager::sampleReceived, this, &SensorMonitorModel::onSample);
  connect(sources_, &SourceManager::stateChanged, this, [this] {
    if (!refresh_.isActive()) refresh_.start();
  });
  onSourceChanged();
}

void SensorMonitorModel::setWindowSeconds(double s) {
  window_s_ = std::clamp(std::isfinite(s) ? s : 10.0, 1.0, 60.0);
  dirty_ = true;
}

void SensorMonitorModel::setMaxPointsPerSeries(int n) {
  max_points_ = std::max(16, n);
  dirty_ = true;
}

void SensorMonitorModel::setRefreshIntervalMs(int ms) { refresh_.setInterval(std::max(kMinRefreshMs, ms)); }

lodestone::sensors::SampleSource::State SensorMonitorModel::state() const { return sources_->state(); }

void SensorMonitorModel::onSourceChanged() {
  consumed_ = 0;
  stats_ = {};
  clear();
  if (sources_->hasSource()) heartbeat_.start();
  else heartbeat_.stop();
}

void SensorMonitorModel::clear() {
  ring_.clear();
  for (auto& s : series_) s.clear();
  scatter_.clear();
  last_x_ = 0.0;
  current_ = {};
  time_range_ = {0.0, window_s_};
  dirty_ = false;
  refreshNow();
}

void SensorMonitorModel::onSample(const lodestone::RawSample& sample) {
  ++consumed_;
  const double t = std::isfinite(sample.t) ? sample.t : last_t_;
  if (ring_.empty() || t < last_t_ - 1e-6 || t - last_t_ > kMaxForwardJumpS) {
    // First sample, or the device clock restarted (a replay from its beginning): a new time base.
    ring_.clear();
    t0_ = t;
  }
  lodestone::RawSample s = sample;
  s.t = t;
  ring_.push(s);
  last_t_ = t;
  last_x_ = t - t0_;
  current_ = sample.components();
  dirty_ = true;
  if (!refresh_.isActive()) refresh_.start();
}

void SensorMonitorModel::refreshNow() {
  if (dirty_) rebuildSeries();
  dirty_ = false;
  if (auto* src = sources_->source()) stats_ = src->statistics();
  ++refreshes_;
  emit refreshed();
}

void SensorMonitorModel::rebuildSeries() {
  for (auto& s : series_) s.clear();
  scatter_.clear();
  if (ring_.empty()) return;
  const double t_end = last_x_;
  const double t_start = t_end - window_s_;
  time_range_ = {std::max(0.0, t_start), std::max(window_s_, t_end)};

  // First sample inside the window (the ring is in time order).
  size_t lo = 0, hi = ring_.size();
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (ring_[mid].t - t0_ < t_start) lo = mid + 1;
    else hi = mid;
  }
  const size_t first = lo;
  const size_t n = ring_.size() - first;
  if (n == 0) return;

  std::array<double, kSeriesCount> vmin, vmax;
  vmin.fill(std::numeric_limits<double>::infinity());
  vmax.fill(-std::numeric_limits<double>::infinity());
  const size_t budget = static_cast<size_t>(max_points_);
  for (auto& s : series_) s.reserve(static_cast<qsizetype>(std::min(n, budget)));
  if (n <= budget) {
    for (size_t i = first; i < ring_.size(); ++i) {
      const auto& s = ring_[i];
      for (int k = 0; k < kSeriesCount; ++k) {
        const double v = seriesValue(s, k);
        series_[static_cast<size_t>(k)].append(QPointF(s.t - t0_, v));
        vmin[static_cast<size_t>(k)] = std::min(vmin[static_cast<size_t>(k)], v);
        vmax[static_cast<size_t>(k)] = std::max(vmax[static_cast<size_t>(k)], v);
      }
    }
  } else {
    // Min and max of every bucket, in time order: the envelope of the signal with its spikes.
    const size_t buckets = budget / 2;
    for (size_t b = 0; b < buckets; ++b) {
      const size_t i0 = first + b * n / buckets;
      const size_t i1 = first + (b + 1) * n / buckets;
      for (int k = 0; k < kSeriesCount; ++k) {
        size_t imin = i0, imax = i0;
        double mn = seriesValue(ring_[i0], k), mx = mn;
        for (size_t i = i0 + 1; i < i1; ++i) {
          const double v = seriesValue(ring_[i], k);
          if (v < mn) { mn = v; imin = i; }
          if (v > mx) { mx = v; imax = i; }
        }
        auto& out = series_[static_cast<size_t>(k)];
        const size_t a = std::min(imin, imax), c = std::max(imin, imax);
        out.append(QPointF(ring_[a].t - t0_, seriesValue(ring_[a], k)));
        if (c != a) out.append(QPointF(ring_[c].t - t0_, seriesValue(ring_[c], k)));
        vmin[static_cast<size_t>(k)] = std::min(vmin[static_cast<size_t>(k)], mn);
        vmax[static_cast<size_t>(k)] = std::max(vmax[static_cast<size_t>(k)], mx);
      }
    }
  }
  component_range_ = niceRange(std::min({vmin[0], vmin[1], vmin[2]}), std::max({vmax[0], vmax[1], vmax[2]}));
  field_range_ = niceRange(vmin[SeriesF], vmax[SeriesF]);

  // The scatter thins by a stride: its points are markers, far dearer to draw than a line.
  const size_t stride = (n + budget - 1) / budget;
  scatter_.reserve(static_cast<qsizetype>(n / stride + 1));
  for (size_t k = 0; k < n; k += stride) {  // newest first, so the newest reading is always drawn
    const auto& s = ring_[ring_.size() - 1 - k];
    scatter_.append(QPointF(s.mag.x(), s.mag.y()));
  }
  const AxisRange xr = niceRange(vmin[0], vmax[0]), yr = niceRange(vmin[1], vmax[1]);
  const double half = std::max(xr.hi - xr.lo, yr.hi - yr.lo) / 2.0;
  const double cx = (xr.lo + xr.hi) / 2.0, cy = (yr.lo + yr.hi) / 2.0;
  scatter_x_range_ = {cx - half, cx + half};
  scatter_y_range_ = {cy - half, cy + half};
}

}  // namespace lodestone::models
