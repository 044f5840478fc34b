// RouteModel: settings -> core evaluate_route_table and route_profile -> table cells and series.
#include "route_model.h"

#include <cmath>
#include <limits>

#include <QLocale>

#include "component_names.h"
#include "core_text.h"
#include "project_model.h"

namespace lodestone::models {

namespace {
QPointF qt(const lodestone::Point2& p) { return {p.x, p.y}; }
}  // namespace

RouteModel::RouteModel(ProjectModel* project, QObject* parent) : QAbstractTableModel(parent), project_(project) {
  connect(project_, &ProjectModel::siteChanged, this, [this] {
    walk_ = -1;
    recompute();
  });
  connect(project_, &ProjectModel::walksChanged, this, [this](int site) {
    if (site == project_->currentSiteIndex()) recompute();
  });
  recompute();
}

int RouteModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : RowCount; }
int RouteModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

QStringList RouteModel::walkNames() const {
  QStringList names;
  if (const auto* sd = project_->currentSite())
    for (const auto& w : sd->walks) names << QString::fromStdString(w.name);
  return names;
}

void RouteModel::setWalkIndex(int index) {
  if (index == walk_) return;
  walk_ = index;
  recompute();
}

void RouteModel::setSigma(double ut) {
  if (!(ut > 0) || ut == sigma_) return;
  sigma_ = ut;
  recompute();
}

void RouteModel::setEvery(double seconds) {
  if (seconds < 0 || seconds == every_) return;
  every_ = seconds;
  recompute();
}

void RouteModel::recompute() {
  beginResetModel();
  table_.reset();
  profile_ = {};
  error_.clear();
  const SiteData* sd = project_->currentSite();
  const int walks = sd ? static_cast<int>(sd->walks.size()) : 0;
  if (walk_ >= walks) walk_ = -1;
  if (walk_ < 0 && walks > 0) walk_ = 0;
  if (!sd || sd->fingerprints.empty()) {
    error_ = tr("The site has no fingerprints to estimate a route against.");
  } else if (walk_ < 0) {
    error_ = tr("The site has no recorded walk. Record or import a route with ground truth first.");
  } else {
    const FingerprintDb db(sd->fingerprints, sd->site);
    tilt_ = db.has_tilt();
    const Walk& w = sd->walks[static_cast<size_t>(walk_)];
    lodestone::RouteTableOptions o;
    o.sigma_ut = sigma_;
    o.every_s = every_;
    table_ = lodestone::evaluate_route_table(db, w, sd->site, o);
    lodestone::RouteProfileOptions po;
    matchDistance_ = sd->site.grid_cell_m > 0 ? sd->site.grid_cell_m : 1.0;
    po.max_distance_m = matchDistance_;
    po.every_s = every_;
    profile_ = lodestone::route_profile(db, w, po);
    bool any = false;
    for (int c = 0; c < kColumns; ++c) any = any || result(c);
    if (!any) error_ = tr("No route point could be estimated: %1").arg(columnError(0));
  }
  endResetModel();
  emit resultsChanged();
}

QString RouteModel::columnLabel(int column) const { return componentSetLabel(componentSet(column), tilt_); }

const lodestone::EvaluationResult* RouteModel::result(int column) const {
  if (!table_ || column < 0 || column >= kColumns) return nullptr;
  const auto& cols = roomKnownColumn(column) ? table_->room_known : table_->global;
  const auto& c = cols[static_cast<size_t>(column % 3)];
  return c.result ? &*c.result : nullptr;
}

QString RouteModel::columnError(int column) const {
  if (!table_ || column < 0 || column >= kColumns) return error_;
  const auto& cols = roomKnownColumn(column) ? table_->room_known : table_->global;
  return translatedKey(cols[static_cast<size_t>(column % 3)].error);
}

QList<QPointF> RouteModel::truth(int column) const {
  QList<QPointF> out;
  if (const auto* r = result(column))
    for (const auto& p : r->truth) out << qt(p);
  return out;
}

QList<QPointF> RouteModel::estimates(int column) const {
  QList<QPointF> out;
  if (const auto* r = result(column))
    for (const auto& p : r->estimates) out << qt(p);
  return out;
}

QList<QPointF> RouteModel::routeSeries(lodestone::Component c) const {
  std::vector<double> a, r, f;
  profile_.series(c, a, r, f);
  QList<QPointF> out;
  for (size_t i = 0; i < a.size(); ++i) out << QPointF(a[i], r[i]);
  return out;
}

QList<QPointF> RouteModel::fingerprintSeries(lodestone::Component c) const {
  std::vector<double> a, r, f;
  profile_.series(c, a, r, f);
  QList<QPointF> out;
  for (size_t i = 0; i < a.size(); ++i) out << QPointF(a[i], f[i]);
  return out;
}

std::optional<double> RouteModel::correlation(lodestone::Component c) const {
  return profile_.correlation[static_cast<size_t>(c)];
}
std::optional<double> RouteModel::meanXyzCorrelation() const { return profile_.mean_xyz_correlation; }

QVariant RouteModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const auto* r = result(index.column());
  const bool roomKnown = roomKnownColumn(index.column());
  if (role == Qt::TextAlignmentRole) return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ToolTipRole && !r) return columnError(index.column());
  if (role != Qt::DisplayRole && role != RawValueRole) return {};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double v = nan;
  if (r) {
    const auto& s = r->summary;
    switch (index.row()) {
      case Mean: v = s.mean_m; break;
      case Median: v = s.median_m; break;
      case P90: v = s.p90_m; break;
      case Min: v = s.min_m; break;
      case Max: v = s.max_m; break;
      case Within1m: v = s.within_1m_pct; break;
      case RoomCorrect: v = !roomKnown && s.room_pct ? *s.room_pct : nan; break;
      case Count: v = static_cast<double>(s.n); break;
      default: break;
    }
  }
  if (role == RawValueRole) return v;
  if (!r) return QStringLiteral("\u2013");
  if (index.row() == RoomCorrect && roomKnown) return tr("N/A");
  if (!std::isfinite(v)) return QStringLiteral("\u2013");
  if (index.row() == Count) return QString::number(static_cast<qint64>(v));
  return QLocale().toString(v, 'f', index.row() == Within1m || index.row() == RoomCorrect ? 1 : 2);
}

QVariant RouteModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Horizontal) {
    return (roomKnownColumn(section) ? tr("room known\n%1") : tr("global\n%1")).arg(columnLabel(section));
  }
  switch (section) {
    case Mean: return tr("mean [m]");
    case Median: return tr("median [m]");
    case P90: return tr("90th percentile [m]");
    case Min: return tr("min [m]");
    case Max: return tr("max [m]");
    case Within1m: return tr("< 1 m [%]");
    case RoomCorrect: return tr("room [%]");
    case Count: return tr("route points");
    default: return {};
  }
}

}  // namespace lodestone::models
