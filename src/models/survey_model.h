// SurveyModel: the Survey page's state. A list model over the reachable grid cells of the current
// site (state empty / capturing / done / warned, fingerprint values, note), the survey progress
// with an estimate of the time left, and the capture workflow: a click snaps to a cell centre and
// starts a capture there; a finished capture is stored by an undo command, checked for stability
// and, when unstable, offered for re-capture. A capture lost to a sensor disconnect is abandoned
// and resumes on its own when the sensor streams again.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <QAbstractListModel>
#include <QPointF>
#include <QString>

#include "survey/capture_statistics.h"
#include "survey/survey_grid.h"

namespace lodestone::models {

class CaptureSession;
class ProjectModel;
class SourceManager;

class SurveyModel : public QAbstractListModel {
  Q_OBJECT

 public:
  enum class CellState { Empty, Capturing, Done, Warned };
  Q_ENUM(CellState)
  enum Role {
    CentreRole = Qt::UserRole + 1,  // QPointF, site metres
    StateRole,                      // CellState as int
    FingerprintIdRole,              // qint64, 0 when empty
    MeanFRole,                      // double uT, NaN when empty
    WorstSdRole,                    // double uT: the largest component standard deviation
    NoteRole,                       // QString
  };

  SurveyModel(ProjectModel* project, SourceManager* sources, QObject* parent = nullptr);
  ~SurveyModel() override;

  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QHash<int, QByteArray> roleNames() const override;

  // Cell geometry of the current site.
  int rowOfCell(const lodestone::CellIndex& cell) const;  // -1 when not reachable
  int rowAt(const QPointF& site) const;                   // the reachable cell under a site point, or -1
  QPointF centreOf(int row) const;
  double cellSize() const;
  CellState stateOf(int row) const;

  // Settings.
  int samplesPerCapture() const { return samples_; }
  void setSamplesPerCapture(int n);                     // paper: 200 (Sec. II-B); clamped to 1..100000
  double stabilityThreshold() const { return stability_.max_sd_ut; }
  void setStabilityThreshold(double sd_ut);             // ignored unless > 0

  // Workflow. A click on an empty cell starts its capture; on a captured one it only selects it.
  // Returns false with *why set when nothing started (outside the survey area, no sensor, busy).
  bool clickAt(const QPointF& site, QString* why = nullptr);
  bool capture(int row, QString* why = nullptr);  // (re-)captures the cell
  void cancelCapture();
  bool deleteCell(int row);  // undoable; false when the cell is empty
  bool setNote(int row, const QString& note);
  int selectedRow() const { return selected_; }
  void select(int row);
  bool capturing() const;
  int capturingRow() const { return capturing_row_; }
  CaptureSession* session() const { return session_; }
  // The cell an abandoned capture will resume at when the sensor is back, or -1.
  int pendingRow() const { return pending_row_; }

  lodestone::SurveyProgress progress() const { return progress_; }
  // "12 of 48 cells (25 %)" and "about 6 min left" for the page.
  QString progressText() const;
  QString timeLeftText() const;

 signals:
  void progressChanged();
  void selectionChanged(int row);
  void captureStarted(int row, const QPointF& centre);
  void captureProgress(int collected, int wanted);
  void captureFinished(int row, bool stable, const QString& message);
  void captureAbandoned(int row, const QString& message);
  void message(const QString& text);  // status line for the page

 private:
  void rebuild();
  void refreshStates();
  void onCompleted(const lodestone::Fingerprint& fp, const std::optional<lodestone::CalibrationRecord>& cal);
  void onAbandoned(const QString& reason);
  void onSourceState();
  const lodestone::Fingerprint* fingerprintOf(int row) const;
  CellState computeState(int row) const;

  ProjectModel* project_;
  SourceManager* sources_;
  CaptureSession* session_;
  std::vector<lodestone::CellIndex> cells_;
  std::vector<CellState> states_;
  lodestone::StabilityParams stability_;
  lodestone::SurveyProgress progress_;
  int samples_ = 200;
  int selected_ = -1;
  int capturing_row_ = -1;
  int pending_row_ = -1;
  bool resetting_ = false;
};

}  // namespace lodestone::models
