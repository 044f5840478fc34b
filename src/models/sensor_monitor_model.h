// SensorMonitorModel: the live view of the active sensor for the Sensor page. It keeps the recent
// samples in the core's SampleRing, and at most every refreshIntervalMs() (40 ms = 25 Hz, however
// fast the sensor) prepares the decimated chart series (min/max per bucket, so spikes survive) for
// one bulk QXYSeries::replace() each, the current values and the source statistics. Between
// samples a slow heartbeat keeps the statistics (rate, age of the last sample) current.
#pragma once

#include <array>

#include <QList>
#include <QObject>
#include <QPointF>
#include <QTimer>

#include "field/field_components.h"
#include "field/sample_ring.h"
#include "sample_source.h"
#include "source_statistics.h"

namespace lodestone::models {

class SourceManager;

struct AxisRange {
  double lo = 0.0;
  double hi = 1.0;
  friend bool operator==(const AxisRange&, const AxisRange&) = default;
};

class SensorMonitorModel : public QObject {
  Q_OBJECT

 public:
  // The chart series, in this order: X', Y', Z' (sensor frame) and F.
  enum Series { SeriesX = 0, SeriesY = 1, SeriesZ = 2, SeriesF = 3 };
  static constexpr int kSeriesCount = 4;
  static constexpr int kMinRefreshMs = 40;  // 25 Hz: Qt Charts cannot redraw faster usefully

  explicit SensorMonitorModel(SourceManager* sources, QObject* parent = nullptr);

  // Display settings. The window is the time span of the charts (clamped to 1..60 s); the point
  // budget is per series (>= 16); the refresh interval is clamped to >= kMinRefreshMs.
  void setWindowSeconds(double s);
  double windowSeconds() const { return window_s_; }
  void setMaxPointsPerSeries(int n);
  int maxPointsPerSeries() const { return max_points_; }
  void setRefreshIntervalMs(int ms);
  int refreshIntervalMs() const { return refresh_.interval(); }

  SourceManager* sources() const { return sources_; }
  const lodestone::SampleRing& ring() const { return ring_; }
  quint64 samplesConsumed() const { return consumed_; }  // since the source was set
  bool hasSample() const { return !ring_.empty(); }
  lodestone::ComponentValues current() const { return current_; }
  double currentTime() const { return last_x_; }  // seconds since the first sample of the source

  // Prepared at each refresh: x is seconds since the first sample, y is uT.
  const QList<QPointF>& series(int s) const { return series_[static_cast<size_t>(s)]; }
  const QList<QPointF>& scatter() const { return scatter_; }  // X' (x) against Y' (y) in the window
  AxisRange timeRange() const { return time_range_; }
  AxisRange componentRange() const { return component_range_; }  // X', Y', Z' share one axis
  AxisRange fieldRange() const { return field_range_; }          // F on its own axis
  // The scatter's axes have the same span, so a rotation in the x'y' plane draws a circle.
  AxisRange scatterXRange() const { return scatter_x_range_; }
  AxisRange scatterYRange() const { return scatter_y_range_; }

  lodestone::sensors::SourceStatistics statistics() const { return stats_; }
  lodestone::sensors::SampleSource::State state() const;
  quint64 refreshCount() const { return refreshes_; }  // how many times refreshed() was emitted

 public slots:
  void clear();  // forgets the samples (the charts empty); counters stay
  void refreshNow();

 signals:
  void refreshed();  // series, ranges, current values and statistics are new

 private:
  void onSourceChanged();
  void onSample(const lodestone::RawSample& sample);
  void rebuildSeries();

  SourceManager* sources_;
  lodestone::SampleRing ring_;
  QTimer refresh_;    // single shot, started by a sample when idle: coalesces a burst into one refresh
  QTimer heartbeat_;  // statistics while no samples arrive
  double window_s_ = 10.0;
  int max_points_ = 600;
  quint64 consumed_ = 0;
  quint64 refreshes_ = 0;
  bool dirty_ = false;
  double t0_ = 0.0;      // sample time of the first sample in the ring's time base
  double last_t_ = 0.0;  // sample time of the newest sample
  double last_x_ = 0.0;
  lodestone::ComponentValues current_{};
  std::array<QList<QPointF>, kSeriesCount> series_;
  QList<QPointF> scatter_;
  AxisRange time_range_{0.0, 10.0}, component_range_{-60.0, 60.0}, field_range_{0.0, 60.0},
      scatter_x_range_{-60.0, 60.0}, scatter_y_range_{-60.0, 60.0};
  lodestone::sensors::SourceStatistics stats_;
};

}  // namespace lodestone::models
