// DiagnosticsStaticTestModel: runs the paper's static test (Sec. II-A) on the active sensor and
// shows it as a table, one row per component (X', Y', Z', F, H', and Z, H with gravity): the mean
// and standard deviation of this run, and, once a reference is set (the previous run or a saved
// file), the reference's and Table V's differences in % (reference / this run x 100). Runs save to
// and load from JSON (core/diagnostics), so two sensors or two sessions can be compared later.
#pragma once

#include <optional>

#include <QAbstractTableModel>
#include <QList>
#include <QString>

#include "diagnostics/static_comparison.h"
#include "diagnostics/static_test.h"

namespace lodestone::models {

class SourceManager;

class DiagnosticsStaticTestModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  // ShiftCol: this run's mean minus the reference's, in uT; it stays meaningful where a mean near zero
  // makes Table V's ratio explode (the paper's Y': 1.21 against 0.93 uT is "130 %").
  enum Column { ComponentCol, MeanCol, SdCol, RefMeanCol, RefSdCol, MeanRatioCol, SdRatioCol, ShiftCol, ColumnCount };

  explicit DiagnosticsStaticTestModel(SourceManager* sources, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

  // Starts a test of `samples` readings (>= 2) on the active, streaming sensor. False with a
  // reason in *error when there is none or the count is bad; a running test is restarted.
  bool start(int samples, const QString& label, QString* error = nullptr);
  void cancel();
  bool running() const { return running_; }
  int target() const { return static_cast<int>(test_.target()); }
  int done() const { return static_cast<int>(test_.count()); }

  bool hasResult() const { return has_result_; }  // true while running too (the partial result)
  const lodestone::diagnostics::StaticTestResult& result() const { return result_; }
  bool hasReference() const { return reference_.has_value(); }
  const lodestone::diagnostics::StaticTestResult* reference() const { return reference_ ? &*reference_ : nullptr; }
  QString referenceName() const { return reference_name_; }
  const lodestone::diagnostics::StaticComparison& comparison() const { return comparison_; }
  // The components in row order.
  QList<lodestone::Component> rowComponents() const { return rows_; }

  // The finished run becomes the reference (run A of Table V); false when there is none.
  bool useResultAsReference();
  void setReference(const lodestone::diagnostics::StaticTestResult& r, const QString& name);
  void clearReference();
  // Files (JSON). False with a message naming the file in *error; nothing is changed then.
  bool saveResult(const QString& path, QString* error = nullptr) const;
  bool loadReference(const QString& path, QString* error = nullptr);

 signals:
  void progressChanged(int done, int target);
  void finished();                 // the run reached its sample count
  void failed(const QString& why);  // the run stopped: the sensor changed or failed
  void referenceChanged();

 private:
  void onSample(const lodestone::RawSample& s);
  void publish();  // result/comparison -> rows (reset when the row set or columns change)
  quint64 parseErrorsNow() const;

  SourceManager* sources_;
  lodestone::diagnostics::StaticTest test_{200};
  lodestone::diagnostics::StaticTestResult result_;
  std::optional<lodestone::diagnostics::StaticTestResult> reference_;
  QString reference_name_;
  lodestone::diagnostics::StaticComparison comparison_;
  QList<lodestone::Component> rows_;
  bool running_ = false;
  bool has_result_ = false;
  QString label_;
  quint64 parse_errors_at_start_ = 0;
  int last_percent_ = -1;
};

}  // namespace lodestone::models
