// EvaluationModel: builds the FingerprintDb of the current site and runs the three component sets
// of Algorithm 1 through core evaluate_fingerprints; the table only formats what core returned.
#include "evaluation_model.h"

#include <cmath>
#include <exception>
#include <limits>

#include <QLocale>
#include <QStringList>

#include "component_names.h"
#include "fingerprint/fingerprint_db.h"
#include "project_model.h"
#include "survey/project.h"

namespace lodestone::models {

namespace {
constexpr int kColumns = 3;
constexpr int kDebounceMs = 60;  // coalesces spin-box steps into one evaluation
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

EvaluationModel::EvaluationModel(ProjectModel* project, QObject* parent)
    : QAbstractTableModel(parent), project_(project) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &EvaluationModel::recompute);
  connect(project_, &ProjectModel::siteChanged, this, &EvaluationModel::recompute);
  recompute();
}

int EvaluationModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : RowCount; }
int EvaluationModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

lodestone::ComponentSet EvaluationModel::componentSet(int column) {
  switch (column) {
    case 1: return lodestone::ComponentSet::HZ;
    case 2: return lodestone::ComponentSet::XYZ;
    default: return lodestone::ComponentSet::F;
  }
}

QString EvaluationModel::columnLabel(int column) const { return componentSetLabel(componentSet(column), tilt_); }

const lodestone::EvaluationResult* EvaluationModel::result(int column) const {
  if (column < 0 || column >= kColumns || !results_[static_cast<size_t>(column)]) return nullptr;
  return &*results_[static_cast<size_t>(column)];
}

QList<QPointF> EvaluationModel::cdf(int column) const {
  QList<QPointF> pts;
  const auto* r = result(column);
  if (!r || r->errors_m.empty()) return pts;
  const std::vector<double> sorted = r->sorted_errors();
  const double n = static_cast<double>(sorted.size());
  pts.reserve(static_cast<qsizetype>(2 * sorted.size() + 1));
  pts << QPointF(0.0, 0.0);
  for (size_t i = 0; i < sorted.size(); ++i) {
    pts << QPointF(sorted[i], 100.0 * static_cast<double>(i) / n);
    pts << QPointF(sorted[i], 100.0 * static_cast<double>(i + 1) / n);
  }
  return pts;
}

QVariant EvaluationModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid)) return {};
  const auto* r = result(index.column());
  double v = kNaN;
  if (r) {
    const lodestone::ErrorSummary& s = r->summary;
    switch (index.row()) {
      case Mean: v = s.mean_m; break;
      case Median: v = s.median_m; break;
      case P90: v = s.p90_m; break;
      case Min: v = s.min_m; break;
      case Max: v = s.max_m; break;
      case Within1m: v = s.within_1m_pct; break;
      // With the room known every estimate is in the true room: 100 % says nothing, as the
      // Routes page and the report also say.
      case RoomCorrect: v = roomKnown_ && roomsAvailable_ ? kNaN : s.room_pct.value_or(kNaN); break;
      default: break;
    }
  }
  switch (role) {
    case Qt::DisplayRole:
      if (r && index.row() == RoomCorrect && roomKnown_ && roomsAvailable_) return tr("N/A");
      if (!std::isfinite(v)) return QStringLiteral("\u2014");
      return QLocale().toString(v, 'f', index.row() >= Within1m ? 1 : 2);
    case RawValueRole: return v;
    case Qt::TextAlignmentRole: return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
      if (!r) return error_;
      if (index.row() == RoomCorrect && roomKnown_)
        return tr("With the room known every estimate is restricted to the true room.");
      return tr("%n test position(s)", nullptr, static_cast<int>(r->summary.n));
    default: return {};
  }
}

QVariant EvaluationModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation == Qt::Horizontal) {
    if (section < 0 || section >= kColumns) return {};
    if (role == Qt::DisplayRole) return columnLabel(section);
    if (role == Qt::ToolTipRole)
      return tr("%n component(s) in the measurement model", nullptr, component_set_size(componentSet(section)));
    return {};
  }
  if (section < 0 || section >= RowCount || role != Qt::DisplayRole) return {};
  switch (section) {
    case Mean: return tr("Mean [m]");
    case Median: return tr("Median [m]");
    case P90: return tr("90th percentile [m]");
    case Min: return tr("Min [m]");
    case Max: return tr("Max [m]");
    case Within1m: return tr("Within 1 m [%]");
    case RoomCorrect: return tr("Room correct [%]");
    default: return {};
  }
}

void EvaluationModel::setProtocol(Protocol p) {
  if (p == protocol_) return;
  protocol_ = p;
  emit settingsChanged();
  scheduleRecompute();
}

void EvaluationModel::setRoomKnown(bool on) {
  if (on == roomKnown_) return;
  roomKnown_ = on;
  emit settingsChanged();
  scheduleRecompute();
}

void EvaluationModel::setSigma(double ut) {
  if (!(ut > 0.0) || ut == sigma_) return;
  sigma_ = ut;
  emit settingsChanged();
  scheduleRecompute();
}

void EvaluationModel::scheduleRecompute() { debounce_.start(); }

void EvaluationModel::recompute() {
  debounce_.stop();
  for (auto& r : results_) r.reset();
  error_.clear();
  const auto* sd = project_->currentSite();
  roomsAvailable_ = false;
  tilt_ = false;
  if (!sd) {
    error_ = tr("No site is open.");
  } else {
    lodestone::FingerprintDb db;
    try {
      db = lodestone::FingerprintDb(sd->fingerprints, sd->site);
    } catch (const std::exception& e) {
      error_ = QString::fromStdString(e.what());
    }
    roomsAvailable_ = db.has_rooms();
    tilt_ = db.has_tilt();
    const auto protocol = protocol_ == Protocol::LeaveOneOut ? lodestone::Protocol::LeaveOneOut
                                                             : lodestone::Protocol::IncludeSelf;
    QStringList errors;
    for (int c = 0; c < kColumns; ++c) {
      lodestone::LocalizerParams params;
      params.model.components = componentSet(c);
      params.model.sigma_ut = sigma_;
      try {
        results_[static_cast<size_t>(c)] =
            lodestone::evaluate_fingerprints(db, params, protocol, roomKnown_ && roomsAvailable_);
      } catch (const std::exception& e) {
        // One set failing (e.g. a component missing from some fingerprints) leaves the others.
        errors << tr("%1: %2").arg(columnLabel(c), QString::fromStdString(e.what()));
      }
    }
    if (error_.isEmpty()) error_ = errors.join(QLatin1Char('\n'));
  }
  emit headerDataChanged(Qt::Horizontal, 0, kColumns - 1);
  emit dataChanged(index(0, 0), index(RowCount - 1, kColumns - 1));
  emit resultsChanged();
}

}  // namespace lodestone::models
