// FieldStatisticsModel: core field_statistics() of the current site, formatted per component.
#include "field_statistics_model.h"

#include <cmath>

#include <QLocale>

#include "component_names.h"
#include "project_model.h"
#include "survey/project.h"

namespace lodestone::models {

FieldStatisticsModel::FieldStatisticsModel(ProjectModel* project, QObject* parent)
    : QAbstractTableModel(parent), project_(project) {
  connect(project_, &ProjectModel::aboutToChangeSite, this, [this] { beginResetModel(); });
  connect(project_, &ProjectModel::siteChanged, this, [this] {
    rebuild();
    endResetModel();
  });
  rebuild();
}

void FieldStatisticsModel::rebuild() {
  const auto* sd = project_->currentSite();
  stats_ = sd ? lodestone::field_statistics(sd->fingerprints)
              : std::array<lodestone::ComponentStats, lodestone::kComponentCount>{};
}

int FieldStatisticsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(displayComponents().size());
}

int FieldStatisticsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

lodestone::Component FieldStatisticsModel::component(int row) const { return displayComponents().value(row); }

const lodestone::ComponentStats& FieldStatisticsModel::stats(lodestone::Component c) const {
  return stats_[static_cast<size_t>(c)];
}

QVariant FieldStatisticsModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid)) return {};
  const lodestone::ComponentStats& s = stats(component(index.row()));
  double v = std::nan("");
  if (s.n > 0) {
    switch (index.column()) {
      case StdDev: v = s.stddev; break;
      case Mean: v = s.mean; break;
      case Min: v = s.min; break;
      case Max: v = s.max; break;
      case Count: v = s.n; break;
      default: break;
    }
  }
  switch (role) {
    case Qt::DisplayRole:
      if (index.column() == Count) return s.n;
      if (!std::isfinite(v)) return QStringLiteral("\u2014");
      return QLocale().toString(v, 'f', 2);
    case RawValueRole: return v;
    case Qt::TextAlignmentRole: return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole: return componentDescription(component(index.row()));
    default: return {};
  }
}

QVariant FieldStatisticsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  if (orientation == Qt::Vertical) {
    if (section < 0 || section >= rowCount()) return {};
    const Component c = component(section);
    return role == Qt::DisplayRole ? componentLabel(c) : componentDescription(c);
  }
  if (role == Qt::ToolTipRole) {
    if (section == StdDev) return tr("sample standard deviation over the fingerprints (Tables VII-VIII)");
    if (section == Count) return tr("fingerprints with a value of this component");
    return {};
  }
  const QString ut = fieldUnit();
  switch (section) {
    case StdDev: return tr("Std [%1]").arg(ut);
    case Mean: return tr("Mean [%1]").arg(ut);
    case Min: return tr("Min [%1]").arg(ut);
    case Max: return tr("Max [%1]").arg(ut);
    case Count: return tr("n");
    default: return {};
  }
}

}  // namespace lodestone::models
