// SensorStatisticsModel: the active sensor's state and counters as a two-column table (quantity,
// value) for the Sensor page: samples, rate, age of the last sample, gaps and estimated drops, bytes,
// reconnects, and the parse errors by reason (one row per reason seen), so a surveyor can tell a
// wrong baud rate (non-text lines) from a noisy cable (checksums). Updated at most 4 times a second.
#pragma once

#include <QAbstractTableModel>
#include <QElapsedTimer>
#include <QStringList>

namespace lodestone::models {

class SensorMonitorModel;

class SensorStatisticsModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  explicit SensorStatisticsModel(SensorMonitorModel* monitor, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

  // The value shown for a quantity (its first-column text), empty when absent; for tests and tooltips.
  QString value(const QString& quantity) const;
  quint64 parseErrors() const { return parse_errors_; }

 public slots:
  void update();  // rebuilds the rows from the monitor now

 private:
  SensorMonitorModel* monitor_;
  QStringList names_, values_;
  QList<bool> warn_;  // rows shown as a problem (parse errors, drops, stale stream)
  quint64 parse_errors_ = 0;
  QElapsedTimer since_update_;
};

}  // namespace lodestone::models
