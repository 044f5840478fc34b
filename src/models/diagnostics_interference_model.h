// DiagnosticsInterferenceModel: runs the paper's interference test (Sec. II-A, Table VI) on the
// active sensor: a baseline, then every departure of the field beyond the threshold as a row
// (start and end in seconds after the baseline, duration, peak deviation, F change at the peak).
// The current deviation is published at most 10 times a second for the page's readout.
#pragma once

#include <memory>

#include <QAbstractTableModel>
#include <QElapsedTimer>
#include <QString>

#include "diagnostics/interference_test.h"

namespace lodestone::models {

class SourceManager;

class DiagnosticsInterferenceModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { IndexCol, StartCol, EndCol, DurationCol, PeakCol, PeakFCol, ColumnCount };

  explicit DiagnosticsInterferenceModel(SourceManager* sources, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

  // Starts (or restarts) the test with a new baseline on the streaming sensor. False with the
  // reason in *error for invalid parameters or no sensor.
  bool start(const lodestone::diagnostics::InterferenceParams& params, QString* error = nullptr);
  void stop();
  bool running() const { return running_; }
  bool hasReport() const { return test_ != nullptr; }
  const lodestone::diagnostics::InterferenceReport* report() const { return test_ ? &test_->report() : nullptr; }
  lodestone::diagnostics::InterferencePhase phase() const;
  double baselineProgress() const { return test_ ? test_->baselineProgress() : 0.0; }
  // Table VI's range for an approach at speed (cm/s) touching the sensor at contact_s seconds after
  // the baseline; NaN without an event or with a bad speed.
  double rangeCm(double speed_cm_s, double contact_s) const;

  bool saveReport(const QString& path, QString* error = nullptr) const;  // JSON

 signals:
  void phaseChanged(lodestone::diagnostics::InterferencePhase phase);
  void updated();  // deviation, baseline progress or events changed (<= 10 Hz)
  void failed(const QString& why);

 private:
  void onSample(const lodestone::RawSample& s);
  void syncRows();

  SourceManager* sources_;
  std::unique_ptr<lodestone::diagnostics::InterferenceTest> test_;
  bool running_ = false;
  int rows_ = 0;
  QElapsedTimer since_update_;
};

}  // namespace lodestone::models
