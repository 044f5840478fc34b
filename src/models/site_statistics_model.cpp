// SiteStatisticsModel: core field_statistics() and summarize_site() of every site, as a table.
#include "site_statistics_model.h"

#include <cmath>

#include <QLocale>

#include "component_names.h"
#include "project_model.h"
#include "survey/project.h"

namespace lodestone::models {

SiteStatisticsModel::SiteStatisticsModel(ProjectModel* project, QObject* parent)
    : QAbstractTableModel(parent), project_(project) {
  // Any edit of the current site comes between aboutToChangeSite and siteChanged; the other sites
  // change only with the whole project.
  connect(project_, &ProjectModel::aboutToChangeSite, this, [this] { beginResetModel(); });
  connect(project_, &ProjectModel::siteChanged, this, [this] {
    rebuild();
    endResetModel();
  });
  rebuild();
}

void SiteStatisticsModel::rebuild() {
  columns_.clear();
  for (const auto& sd : project_->project().sites) {
    Column c;
    c.name = QString::fromStdString(sd.site.name);
    c.stats = lodestone::field_statistics(sd.fingerprints);
    c.summary = lodestone::summarize_site(sd);
    columns_.push_back(std::move(c));
  }
}

int SiteStatisticsModel::componentRowCount() const { return static_cast<int>(displayComponents().size()); }

int SiteStatisticsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : componentRowCount() + SummaryRowCount;
}

int SiteStatisticsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(columns_.size());
}

double SiteStatisticsModel::rawValue(int row, int column) const {
  const Column& c = columns_[static_cast<size_t>(column)];
  if (row < componentRowCount()) {
    const auto& s = c.stats[static_cast<size_t>(displayComponents().value(row))];
    return s.n > 1 ? s.stddev : std::nan("");
  }
  switch (row - componentRowCount()) {
    case Fingerprints: return c.summary.fingerprints;
    case SurveyedCells: return c.summary.surveyed_cells;
    case CellSize: return c.summary.cell_m;
    case SurveyedArea: return c.summary.surveyed_area_m2;
    case RoomArea: return c.summary.room_area_m2;
    default: return std::nan("");
  }
}

QVariant SiteStatisticsModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid)) return {};
  const double v = rawValue(index.row(), index.column());
  switch (role) {
    case Qt::DisplayRole: {
      if (!std::isfinite(v)) return QStringLiteral("\u2014");
      const int summary = index.row() - componentRowCount();
      if (summary == Fingerprints || summary == SurveyedCells) return QString::number(static_cast<int>(v));
      if (summary == SurveyedArea || summary == RoomArea) return QLocale().toString(v, 'f', 1);
      return QLocale().toString(v, 'f', 2);
    }
    case RawValueRole: return v;
    case Qt::TextAlignmentRole: return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    default: return {};
  }
}

QVariant SiteStatisticsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation == Qt::Horizontal) {
    if (role != Qt::DisplayRole || section < 0 || section >= columnCount()) return {};
    return columns_[static_cast<size_t>(section)].name;
  }
  if (section < 0 || section >= rowCount()) return {};
  if (section < componentRowCount()) {
    const Component c = displayComponents().value(section);
    if (role == Qt::DisplayRole) return tr("\u03c3 %1 [%2]").arg(componentLabel(c), fieldUnit());
    if (role == Qt::ToolTipRole)
      return tr("Standard deviation of %1 over the site's fingerprints (paper, Tables VII\u2013VIII)")
          .arg(componentDescription(c));
    return {};
  }
  if (role == Qt::ToolTipRole) {
    switch (section - componentRowCount()) {
      case SurveyedCells: return tr("Grid cells holding at least one fingerprint");
      case SurveyedArea: return tr("Surveyed cells times the cell area");
      case RoomArea: return tr("Sum of the room outlines drawn on the plan");
      default: return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section - componentRowCount()) {
    case Fingerprints: return tr("Fingerprints");
    case SurveyedCells: return tr("Surveyed cells");
    case CellSize: return tr("Cell size [m]");
    case SurveyedArea: return tr("Surveyed area [m\u00b2]");
    case RoomArea: return tr("Room area [m\u00b2]");
    default: return {};
  }
}

}  // namespace lodestone::models
