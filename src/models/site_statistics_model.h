// SiteStatisticsModel: every site of the project side by side, laid out like the paper's Tables
// VII-VIII: one column per site, the standard deviation of each component over its fingerprints,
// then how much was surveyed (fingerprints, grid cells, areas). Follows every edit of any site.
#pragma once

#include <vector>

#include <QAbstractTableModel>

#include "fingerprint/field_statistics.h"
#include "survey/site_summary.h"

namespace lodestone::models {

class ProjectModel;

class SiteStatisticsModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  // Rows after the components (displayComponents(), in that order).
  enum SummaryRow { Fingerprints, SurveyedCells, CellSize, SurveyedArea, RoomArea, SummaryRowCount };
  Q_ENUM(SummaryRow)
  enum Role { RawValueRole = Qt::UserRole + 1 };  // double; NaN where the site lacks the component

  explicit SiteStatisticsModel(ProjectModel* project, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;  // one per site
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  int componentRowCount() const;
  int summaryRow(SummaryRow r) const { return componentRowCount() + r; }

 private:
  void rebuild();
  double rawValue(int row, int column) const;

  struct Column {
    QString name;
    std::array<lodestone::ComponentStats, lodestone::kComponentCount> stats{};
    lodestone::SiteSummary summary;
  };
  ProjectModel* project_;
  std::vector<Column> columns_;
};

}  // namespace lodestone::models
