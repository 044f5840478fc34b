// SurveyModel: cell list, states and the capture workflow of the Survey page.
#include "survey_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QLocale>
#include <QUndoStack>

#include "capture_session.h"
#include "project_model.h"
#include "simulated_source.h"
#include "source_manager.h"
#include "undo_commands.h"

namespace lodestone::models {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QString cellName(const QPointF& c) {
  return SurveyModel::tr("(%1, %2) m").arg(QLocale().toString(c.x(), 'f', 2)).arg(QLocale().toString(c.y(), 'f', 2));
}
}  // namespace

SurveyModel::SurveyModel(ProjectModel* project, SourceManager* sources, QObject* parent)
    : QAbstractListModel(parent), project_(project), sources_(sources), session_(new CaptureSession(sources, this)) {
  connect(project_, &ProjectModel::siteChanged, this, &SurveyModel::rebuild);
  connect(session_, &CaptureSession::progress, this, &SurveyModel::captureProgress);
  connect(session_, &CaptureSession::completed, this, &SurveyModel::onCompleted);
  connect(session_, &CaptureSession::abandoned, this, &SurveyModel::onAbandoned);
  connect(sources_, &SourceManager::stateChanged, this, &SurveyModel::onSourceState);
  rebuild();
}

SurveyModel::~SurveyModel() = default;

int SurveyModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(cells_.size());
}

const lodestone::Fingerprint* SurveyModel::fingerprintOf(int row) const {
  const auto* site = project_->currentSite();
  if (!site || row < 0 || row >= rowCount()) return nullptr;
  const int k = lodestone::fingerprint_in_cell(*site, cells_[static_cast<size_t>(row)]);
  return k < 0 ? nullptr : &site->fingerprints[static_cast<size_t>(k)];
}

SurveyModel::CellState SurveyModel::computeState(int row) const {
  if (row == capturing_row_) return CellState::Capturing;
  const lodestone::Fingerprint* fp = fingerprintOf(row);
  if (!fp) return CellState::Empty;
  return lodestone::check_stability(*fp, stability_).stable ? CellState::Done : CellState::Warned;
}

QVariant SurveyModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid)) return {};
  const int row = index.row();
  const lodestone::Fingerprint* fp = fingerprintOf(row);
  switch (role) {
    case Qt::DisplayRole: {
      static const char* const names[] = {QT_TR_NOOP("empty"), QT_TR_NOOP("capturing"), QT_TR_NOOP("done"),
                                          QT_TR_NOOP("warned")};
      return tr("%1 \u2014 %2").arg(cellName(centreOf(row)), tr(names[static_cast<int>(states_[static_cast<size_t>(row)])]));
    }
    case CentreRole: return centreOf(row);
    case StateRole: return static_cast<int>(states_[static_cast<size_t>(row)]);
    case FingerprintIdRole: return QVariant::fromValue<qint64>(fp ? fp->id : 0);
    case MeanFRole: return fp ? lodestone::value(fp->mean, lodestone::Component::F) : kNaN;
    case WorstSdRole: return fp ? lodestone::check_stability(*fp, stability_).worst_sd_ut : kNaN;
    case NoteRole: return fp ? QString::fromStdString(fp->note) : QString();
    default: return {};
  }
}

QHash<int, QByteArray> SurveyModel::roleNames() const {
  QHash<int, QByteArray> r = QAbstractListModel::roleNames();
  r[CentreRole] = "centre";
  r[StateRole] = "state";
  r[FingerprintIdRole] = "fingerprintId";
  r[MeanFRole] = "meanF";
  r[WorstSdRole] = "worstSd";
  r[NoteRole] = "note";
  return r;
}

void SurveyModel::rebuild() {
  const auto* site = project_->currentSite();
  std::vector<lodestone::CellIndex> cells = site ? lodestone::reachable_cells(*site) : std::vector<lodestone::CellIndex>{};
  if (cells != cells_) {
    // Another site, or its grid or rooms changed: the capture in flight belongs to the old grid.
    if (session_->active()) session_->cancel();
    capturing_row_ = pending_row_ = -1;
    beginResetModel();
    cells_ = std::move(cells);
    states_.assign(cells_.size(), CellState::Empty);
    for (int r = 0; r < rowCount(); ++r) states_[static_cast<size_t>(r)] = computeState(r);
    endResetModel();
    select(-1);
  } else {
    refreshStates();
  }
  progress_ = site ? lodestone::survey_progress(*site, stability_) : lodestone::SurveyProgress{};
  emit progressChanged();
}

void SurveyModel::refreshStates() {
  // Fingerprint edits do not move cells: tell views about the rows whose state or values changed.
  for (int r = 0; r < rowCount(); ++r) {
    states_[static_cast<size_t>(r)] = computeState(r);
  }
  if (rowCount() > 0) emit dataChanged(index(0), index(rowCount() - 1));
}

int SurveyModel::rowOfCell(const lodestone::CellIndex& cell) const {
  const auto it = std::lower_bound(cells_.begin(), cells_.end(), cell, [](const auto& a, const auto& b) {
    return a.j != b.j ? a.j < b.j : a.i < b.i;  // reachable_cells() lists row by row from the bottom
  });
  return it != cells_.end() && *it == cell ? static_cast<int>(it - cells_.begin()) : -1;
}

int SurveyModel::rowAt(const QPointF& p) const {
  const auto* site = project_->currentSite();
  if (!site || !(site->site.grid_cell_m > 0.0)) return -1;
  return rowOfCell(lodestone::cell_index_of(site->site, {p.x(), p.y()}));
}

QPointF SurveyModel::centreOf(int row) const {
  const auto* site = project_->currentSite();
  if (!site || row < 0 || row >= rowCount()) return {};
  const lodestone::Point2 c = lodestone::cell_centre(site->site, cells_[static_cast<size_t>(row)]);
  return {c.x, c.y};
}

double SurveyModel::cellSize() const {
  const auto* site = project_->currentSite();
  return site ? site->site.grid_cell_m : 0.0;
}

SurveyModel::CellState SurveyModel::stateOf(int row) const {
  return row >= 0 && row < rowCount() ? states_[static_cast<size_t>(row)] : CellState::Empty;
}

void SurveyModel::setSamplesPerCapture(int n) { samples_ = std::clamp(n, 1, 100000); }

void SurveyModel::setStabilityThreshold(double sd_ut) {
  if (!(sd_ut > 0.0) || sd_ut == stability_.max_sd_ut) return;
  stability_.max_sd_ut = sd_ut;
  refreshStates();
  if (const auto* site = project_->currentSite()) progress_ = lodestone::survey_progress(*site, stability_);
  emit progressChanged();
}

void SurveyModel::select(int row) {
  if (row < -1 || row >= rowCount()) row = -1;
  if (row == selected_) return;
  selected_ = row;
  emit selectionChanged(row);
}

bool SurveyModel::capturing() const { return session_->active(); }

bool SurveyModel::clickAt(const QPointF& p, QString* why) {
  const int row = rowAt(p);
  if (row < 0) {
    if (why) *why = tr("%1 is outside the survey area (no room there, or an obstacle).").arg(cellName(p));
    return false;
  }
  select(row);
  if (stateOf(row) != CellState::Empty) return false;  // captured: selected for note, delete or re-capture
  return capture(row, why);
}

bool SurveyModel::capture(int row, QString* why) {
  if (row < 0 || row >= rowCount()) return false;
  const QPointF centre = centreOf(row);
  // The simulator stands in for a surveyor carrying the sensor: it goes to the cell being captured.
  if (auto* sim = qobject_cast<sensors::SimulatedSource*>(sources_->source())) sim->setPosition({centre.x(), centre.y()});
  QString reason;
  if (!session_->start(centre, samples_, &reason)) {
    if (why) *why = reason;
    emit message(reason);
    return false;
  }
  pending_row_ = -1;
  capturing_row_ = row;
  states_[static_cast<size_t>(row)] = CellState::Capturing;
  emit dataChanged(index(row), index(row));
  emit captureStarted(row, centre);
  emit message(tr("Capturing %1: hold the sensor still.").arg(cellName(centre)));
  return true;
}

void SurveyModel::cancelCapture() {
  if (!session_->active()) return;
  session_->cancel();
  const int row = std::exchange(capturing_row_, -1);
  states_[static_cast<size_t>(row)] = computeState(row);
  emit dataChanged(index(row), index(row));
  emit captureAbandoned(row, tr("Capture cancelled; nothing was stored."));
}

void SurveyModel::onCompleted(const lodestone::Fingerprint& captured,
                              const std::optional<lodestone::CalibrationRecord>& cal) {
  const int row = std::exchange(capturing_row_, -1);
  const int site_index = project_->currentSiteIndex();
  const auto* site = project_->currentSite();
  if (row < 0 || !site) return;
  lodestone::Fingerprint fp = captured;
  const int room = site->site.room_at(fp.position);
  if (room >= 0) fp.room = site->site.rooms[static_cast<size_t>(room)].name;
  if (cal) {
    // The project keeps every calibration a capture used; calibration_in_force() finds it again.
    const bool known = std::any_of(project_->project().calibrations.begin(), project_->project().calibrations.end(),
                                   [&](const lodestone::CalibrationRecord& c) {
                                     return c.sensor_id == cal->sensor_id && c.date == cal->date && c.offset == cal->offset;
                                   });
    if (!known) project_->addCalibration(*cal);
  }
  const lodestone::Fingerprint* existing = fingerprintOf(row);
  const lodestone::StabilityResult check = lodestone::check_stability(fp, stability_);
  auto* cmd = new CaptureCellCommand(project_, site_index, fp, existing ? existing->id : 0);
  project_->undoStack()->push(cmd);  // commits the cell to the project file, then notifies
  if (fingerprintOf(row) == nullptr || fingerprintOf(row)->timestamp != fp.timestamp) {
    states_[static_cast<size_t>(row)] = computeState(row);
    emit dataChanged(index(row), index(row));
    emit captureAbandoned(row, tr("The capture at %1 could not be stored.").arg(cellName(centreOf(row))));
    return;
  }
  QString text;
  if (check.stable) {
    text = tr("Captured %1: F = %2 \u00b5T, largest sd %3 \u00b5T.")
               .arg(cellName(centreOf(row)))
               .arg(QLocale().toString(lodestone::value(fp.mean, lodestone::Component::F), 'f', 2))
               .arg(QLocale().toString(check.worst_sd_ut, 'f', 2));
  } else {
    text = tr("Unstable capture at %1: the sd of %2 is %3 \u00b5T (limit %4 \u00b5T). The sensor moved or "
              "something interfered; re-capture the cell.")
               .arg(cellName(centreOf(row)))
               .arg(QString::fromUtf8(lodestone::component_name(check.worst).data(),
                                      static_cast<int>(lodestone::component_name(check.worst).size())))
               .arg(QLocale().toString(check.worst_sd_ut, 'f', 2))
               .arg(QLocale().toString(stability_.max_sd_ut, 'f', 2));
  }
  emit message(text);
  emit captureFinished(row, check.stable, text);
}

void SurveyModel::onAbandoned(const QString& reason) {
  const int row = std::exchange(capturing_row_, -1);
  if (row < 0) return;
  pending_row_ = row;
  states_[static_cast<size_t>(row)] = computeState(row);
  emit dataChanged(index(row), index(row));
  const QString text = tr("Capture at %1 abandoned: %2 Nothing was stored; it restarts when the sensor streams again.")
                           .arg(cellName(centreOf(row)), reason);
  emit message(text);
  emit captureAbandoned(row, text);
}

void SurveyModel::onSourceState() {
  if (pending_row_ < 0 || session_->active()) return;
  if (sources_->state() != sensors::SampleSource::State::Streaming) return;
  const int row = pending_row_;
  emit message(tr("The sensor is back: resuming the capture at %1.").arg(cellName(centreOf(row))));
  capture(row);
}

bool SurveyModel::deleteCell(int row) {
  const lodestone::Fingerprint* fp = fingerprintOf(row);
  if (!fp || row == capturing_row_) return false;
  project_->undoStack()->push(new DeleteFingerprintCommand(project_, project_->currentSiteIndex(), fp->id));
  return fingerprintOf(row) == nullptr;
}

bool SurveyModel::setNote(int row, const QString& note) {
  const lodestone::Fingerprint* fp = fingerprintOf(row);
  if (!fp || QString::fromStdString(fp->note) == note) return false;
  project_->undoStack()->push(new EditNoteCommand(project_, project_->currentSiteIndex(), fp->id, note));
  return true;
}

QString SurveyModel::progressText() const {
  const int pct = progress_.total > 0 ? static_cast<int>(std::lround(100.0 * progress_.done / progress_.total)) : 0;
  QString t = tr("%1 of %2 cells (%3 %)").arg(progress_.done).arg(progress_.total).arg(pct);
  if (progress_.warned > 0) t += tr(", %n unstable", nullptr, progress_.warned);
  return t;
}

QString SurveyModel::timeLeftText() const {
  const int remaining = std::max(0, progress_.total - progress_.done);
  if (remaining == 0) return progress_.total > 0 ? tr("Survey complete") : QString();
  std::optional<double> secs = progress_.seconds_left();
  QString suffix;
  if (!secs && sources_->rateHz() > 0.0) {
    secs = remaining * samples_ / sources_->rateHz();
    suffix = tr(" (capture time only)");
  }
  if (!secs) return tr("Time left: unknown until two cells are captured");
  const long minutes = std::lround(*secs / 60.0);
  if (minutes < 1) return tr("About %n s left", nullptr, static_cast<int>(std::lround(*secs))) + suffix;
  if (minutes < 90) return tr("About %n min left", nullptr, static_cast<int>(minutes)) + suffix;
  return tr("About %1 h %2 min left").arg(minutes / 60).arg(minutes % 60) + suffix;
}

}  // namespace lodestone::models
