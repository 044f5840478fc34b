// FingerprintTableModel: reads the fingerprints straight from the borrowed current site; a site
// change is one model reset (aboutToChangeSite -> siteChanged).
#include "fingerprint_table_model.h"

#include <cmath>

#include <QLocale>
#include <QPointF>

#include "component_names.h"
#include "project_model.h"
#include "survey/project.h"

namespace lodestone::models {

namespace {

double rawValue(const lodestone::Fingerprint& fp, int column) {
  using C = FingerprintTableModel::Column;
  switch (column) {
    case C::X: return fp.position.x;
    case C::Y: return fp.position.y;
    case C::Samples: return fp.sample_count;
    case C::F: return value(fp.mean, Component::F);
    case C::Xs: return value(fp.mean, Component::Xs);
    case C::Ys: return value(fp.mean, Component::Ys);
    case C::Zs: return value(fp.mean, Component::Zs);
    case C::Hs: return value(fp.mean, Component::Hs);
    case C::StdF: return value(fp.stddev, Component::F);
    default: return std::nan("");
  }
}

}  // namespace

FingerprintTableModel::FingerprintTableModel(ProjectModel* project, QObject* parent)
    : QAbstractTableModel(parent), project_(project) {
  connect(project_, &ProjectModel::aboutToChangeSite, this, [this] { beginResetModel(); });
  connect(project_, &ProjectModel::siteChanged, this, [this] { endResetModel(); });
}

int FingerprintTableModel::rowCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return project_->fingerprintCount();
}

int FingerprintTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant FingerprintTableModel::data(const QModelIndex& index, int role) const {
  const auto* sd = project_->currentSite();
  if (!sd || !checkIndex(index, CheckIndexOption::IndexIsValid)) return {};
  const lodestone::Fingerprint& fp = sd->fingerprints[static_cast<size_t>(index.row())];
  const int col = index.column();
  switch (role) {
    case Qt::DisplayRole: {
      if (col == Room) return QString::fromStdString(fp.room);
      if (col == Samples) return fp.sample_count;
      const double v = rawValue(fp, col);
      if (!std::isfinite(v)) return QStringLiteral("\u2014");
      return QLocale().toString(v, 'f', (col == X || col == Y) ? 2 : (col == StdF ? 2 : 1));
    }
    case RawValueRole:
      if (col == Room) return QString::fromStdString(fp.room);
      return rawValue(fp, col);
    case PositionRole: return QPointF(fp.position.x, fp.position.y);
    case Qt::TextAlignmentRole:
      return col == Room ? QVariant(Qt::AlignLeft | Qt::AlignVCenter) : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
      if (!fp.note.empty()) return QString::fromStdString(fp.note);
      return tr("%n sample(s) from %1", nullptr, fp.sample_count).arg(QString::fromStdString(fp.sensor_id));
    default: return {};
  }
}

QVariant FingerprintTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) {
    if (role == Qt::DisplayRole) return section + 1;
    return {};
  }
  if (section < 0 || section >= ColumnCount) return {};
  const QString ut = fieldUnit();
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case F: return componentDescription(Component::F);
      case Xs: return componentDescription(Component::Xs);
      case Ys: return componentDescription(Component::Ys);
      case Zs: return componentDescription(Component::Zs);
      case Hs: return componentDescription(Component::Hs);
      case StdF: return tr("standard deviation of F over the samples of the cell");
      case Samples: return tr("number of samples averaged");
      default: return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case X: return tr("x [m]");
    case Y: return tr("y [m]");
    case Room: return tr("Room");
    case Samples: return tr("n");
    case F: return tr("F [%1]").arg(ut);
    case Xs: return tr("X' [%1]").arg(ut);
    case Ys: return tr("Y' [%1]").arg(ut);
    case Zs: return tr("Z' [%1]").arg(ut);
    case Hs: return tr("H' [%1]").arg(ut);
    case StdF:
      return tr("σF [%1]").arg(ut);
    default: return {};
  }
}

}  // namespace lodestone::models
