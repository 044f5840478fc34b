// DiagnosticsInterferenceModel: the interference test driven by the shared sensor.
#include "diagnostics_interference_model.h"

#include <cmath>
#include <exception>
#include <limits>
#include <ostream>

#include <QLocale>

#include "component_names.h"
#include "io/file_access.h"
#include "source_manager.h"

namespace lodestone::models {

namespace diag = lodestone::diagnostics;

namespace {
constexpr qint64 kUpdateMs = 100;
QString number(double v, int decimals) {
  return std::isfinite(v) ? QLocale().toString(v, 'f', decimals) : QStringLiteral("\u2014");
}
}  // namespace

DiagnosticsInterferenceModel::DiagnosticsInterferenceModel(SourceManager* sources, QObject* parent)
    : QAbstractTableModel(parent), sources_(sources) {
  connect(sources_, &SourceManager::sampleReceived, this, &DiagnosticsInterferenceModel::onSample);
  connect(sources_, &SourceManager::sourceChanged, this, [this] {
    if (!running_) return;
    running_ = false;
    emit failed(tr("The sensor was changed; the interference test stopped."));
    emit updated();
  });
}

int DiagnosticsInterferenceModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : rows_; }

int DiagnosticsInterferenceModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant DiagnosticsInterferenceModel::data(const QModelIndex& index, int role) const {
  if (!test_ || !index.isValid() || index.row() >= rows_ || index.column() >= ColumnCount) return {};
  const diag::InterferenceReport& r = test_->report();
  const diag::InterferenceEvent& e = r.events[static_cast<size_t>(index.row())];
  if (role == Qt::TextAlignmentRole) return QVariant(int(Qt::AlignRight | Qt::AlignVCenter));
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case IndexCol: return index.row() + 1;
    case StartCol: return number(e.start_t - r.monitor_start_t, 2);
    case EndCol: return e.open ? tr("ongoing") : number(e.end_t - r.monitor_start_t, 2);
    case DurationCol: return number(e.duration_s(), 2);
    case PeakCol: return number(e.peak_deviation_ut, 2);
    case PeakFCol: return number(e.peak_delta_f_ut, 2);
    default: return {};
  }
}

QVariant DiagnosticsInterferenceModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  const QString u = fieldUnit();
  switch (section) {
    case IndexCol: return tr("#");
    case StartCol: return tr("Start (s)");
    case EndCol: return tr("End (s)");
    case DurationCol: return tr("Duration (s)");
    case PeakCol: return tr("Peak deviation (%1)").arg(u);
    case PeakFCol:
      return tr("ΔF at peak (%1)").arg(u);
    default: return {};
  }
}

bool DiagnosticsInterferenceModel::start(const diag::InterferenceParams& params, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (const std::string why = diag::validate(params); !why.empty())
    return fail(tr("Invalid interference test settings: %1.").arg(QString::fromStdString(why)));
  if (!sources_->hasSource() || sources_->state() != sensors::SampleSource::State::Streaming)
    return fail(tr("Connect a sensor first: the interference test reads the streaming sensor."));
  beginResetModel();
  test_ = std::make_unique<diag::InterferenceTest>(params);
  rows_ = 0;
  endResetModel();
  running_ = true;
  emit phaseChanged(phase());
  emit updated();
  return true;
}

void DiagnosticsInterferenceModel::stop() {
  if (!running_) return;
  running_ = false;
  emit updated();
}

diag::InterferencePhase DiagnosticsInterferenceModel::phase() const {
  return test_ ? test_->phase() : diag::InterferencePhase::Baseline;
}

double DiagnosticsInterferenceModel::rangeCm(double speed_cm_s, double contact_s) const {
  if (!test_ || test_->report().events.empty()) return std::numeric_limits<double>::quiet_NaN();
  return diag::interference_range_cm(speed_cm_s, test_->report().first_interference_s(), contact_s);
}

void DiagnosticsInterferenceModel::onSample(const lodestone::RawSample& s) {
  if (!running_ || !test_) return;
  const bool changed = test_->add(s);
  if (changed) {
    syncRows();
    emit phaseChanged(phase());
  }
  if (changed || !since_update_.isValid() || since_update_.elapsed() >= kUpdateMs) {
    since_update_.start();
    syncRows();
    emit updated();
  }
}

void DiagnosticsInterferenceModel::syncRows() {
  const int n = static_cast<int>(test_->report().events.size());
  if (n > rows_) {
    beginInsertRows({}, rows_, n - 1);
    rows_ = n;
    endInsertRows();
  }
  if (rows_ > 0) emit dataChanged(index(rows_ - 1, 0), index(rows_ - 1, ColumnCount - 1));  // the open event grows
}

bool DiagnosticsInterferenceModel::saveReport(const QString& path, QString* error) const {
  if (!test_) {
    if (error) *error = tr("There is no interference test to save yet.");
    return false;
  }
  try {
    const std::string json = diag::interference_report_to_json(test_->report());
    lodestone::write_file_atomically(std::filesystem::path(path.toStdU16String()),
                                     [&](std::ostream& out) { out << json << '\n'; });
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace lodestone::models
