// FieldStatisticsModel: how much the field varies over the current site, as in the paper's Tables
// VII-VIII (standard deviation of each component over all fingerprints), with mean and range.
#pragma once

#include <array>

#include <QAbstractTableModel>

#include "fingerprint/field_statistics.h"

namespace lodestone::models {

class ProjectModel;

class FieldStatisticsModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { StdDev, Mean, Min, Max, Count, ColumnCount };
  Q_ENUM(Column)
  enum Role { RawValueRole = Qt::UserRole + 1 };  // double, NaN when no fingerprint has the component

  explicit FieldStatisticsModel(ProjectModel* project, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;  // one row per displayComponents()
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  lodestone::Component component(int row) const;
  const lodestone::ComponentStats& stats(lodestone::Component c) const;

 private:
  void rebuild();

  ProjectModel* project_;
  std::array<lodestone::ComponentStats, lodestone::kComponentCount> stats_{};
};

}  // namespace lodestone::models
