// RouteModel: Table XI for one walk of the current site (rows mean, median, p90, min, max, < 1 m,
// room, n; columns global F, H/Z, X'Y'Z' then room known F, H/Z, X'Y'Z'), the true and estimated
// routes of every column (Figure 16), and the component along the route against the fingerprint at
// the same positions with their correlation (Figure 15). All numbers come from core route_table /
// route_profile; the model only holds the settings and converts to Qt types.
#pragma once

#include <optional>

#include <QAbstractTableModel>
#include <QList>
#include <QPointF>
#include <QStringList>

#include "fingerprint/route_profile.h"
#include "fingerprint/route_table.h"

namespace lodestone::models {

class ProjectModel;

class RouteModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Row { Mean, Median, P90, Min, Max, Within1m, RoomCorrect, Count, RowCount };
  Q_ENUM(Row)
  static constexpr int kColumns = 6;  // 0-2 global F, HZ, XYZ; 3-5 room known
  enum Role { RawValueRole = Qt::UserRole + 1 };  // double, NaN when not available

  explicit RouteModel(ProjectModel* project, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  QStringList walkNames() const;      // of the current site
  int walkIndex() const { return walk_; }  // -1 when the site has no walk
  void setWalkIndex(int index);
  double sigma() const { return sigma_; }
  void setSigma(double ut);           // ignored unless > 0
  double every() const { return every_; }
  void setEvery(double seconds);      // 0: every sample; ignored when negative

  static lodestone::ComponentSet componentSet(int column) { return lodestone::kAllComponentSets[static_cast<size_t>(column % 3)]; }
  static bool roomKnownColumn(int column) { return column >= 3; }
  QString columnLabel(int column) const;  // "F", "H, Z", ... (the group header says global / room known)
  // The result of a column, nullptr with columnError() when it could not be computed.
  const lodestone::EvaluationResult* result(int column) const;
  QString columnError(int column) const;
  QList<QPointF> truth(int column) const;      // site metres, route order
  QList<QPointF> estimates(int column) const;
  bool roomsAvailable() const { return table_ && table_->rooms_available; }

  // Figure 15 for component c: (distance along the route [m], value [uT]) of the walk and of the
  // fingerprint at the same positions; the correlation (nullopt when undefined).
  QList<QPointF> routeSeries(lodestone::Component c) const;
  QList<QPointF> fingerprintSeries(lodestone::Component c) const;
  std::optional<double> correlation(lodestone::Component c) const;
  std::optional<double> meanXyzCorrelation() const;
  int profilePoints() const { return static_cast<int>(profile_.points.size()); }
  int profileSkipped() const { return static_cast<int>(profile_.skipped_far); }
  double matchDistance() const { return matchDistance_; }  // m, a fingerprint counts as "the same position"

  QString errorString() const { return error_; }
  void recompute();

 signals:
  void resultsChanged();

 private:
  ProjectModel* project_;
  int walk_ = -1;
  double sigma_ = 2.0;   // paper, Sec. III-A
  double every_ = 0.0;
  std::optional<lodestone::RouteTable> table_;
  lodestone::RouteProfile profile_;
  double matchDistance_ = 1.0;
  bool tilt_ = false;
  QString error_;
};

}  // namespace lodestone::models
