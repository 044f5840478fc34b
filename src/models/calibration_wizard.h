// CalibrationWizard: the calibration workflow as a state machine, with no widgets (the
// Calibration page is a dumb view over it). Connect -> Live check (|B| against 22-67 uT) -> Rotate
// (samples collected and refitted live; four metrics as traffic lights behind the hysteresis gate;
// coverage; hold-still / rotate hints from the motion) -> Review (fit, before/after circles,
// offset, matrix, residuals) -> Saved (project + settings), with "Send calibration" for
// MotionCal-firmware devices. Cancel returns to Connect from anywhere and stores nothing.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "calibration/acceptance_gate.h"
#include "calibration/calibrator.h"
#include "calibration_plots.h"
#include "calibration_store.h"
#include "calibration_uploader.h"

namespace lodestone::models {

class ProjectModel;
class SourceManager;

// A metric's traffic light: green below the accept threshold, red above the withdraw one, amber
// in between (the hysteresis band), grey before there is a fit.
struct MetricLight {
  enum class Colour { None, Green, Amber, Red };
  QString name;
  double value = 0.0;       // %
  double accept = 0.0;      // green below
  double withdraw = 0.0;    // red above
  Colour colour = Colour::None;
};

class CalibrationWizard : public QObject {
  Q_OBJECT

 public:
  enum class Step { Connect, LiveCheck, Rotate, Review, Saved };
  Q_ENUM(Step)

  // Both borrowed; `project` may be null (the calibration then goes to the settings only).
  CalibrationWizard(SourceManager* sources, ProjectModel* project, QObject* parent = nullptr);

  Step step() const { return step_; }
  static QString stepName(Step s);
  SourceManager* sources() const { return sources_; }
  CalibrationStore* store() { return &store_; }
  CalibrationUploader* uploader() { return &uploader_; }

  // Fit settings (model choice, expected local field...); take effect at the next fit.
  void setParams(const lodestone::CalibrationParams& params) { params_ = params; }
  const lodestone::CalibrationParams& params() const { return params_; }

  // Live check
  double liveFieldUt() const { return live_field_ut_; }  // mean |B| of the recent raw samples; NaN before any
  bool liveFieldInRange() const;
  QString fieldMessage() const;  // the |B| reading and the 22-67 uT verdict

  // Rotate
  const std::vector<lodestone::Vec3>& points() const { return points_; }
  static constexpr std::size_t kMaxPoints = 3000;  // ours: ~1 min at 50 Hz, an LM refit stays ~ms
  const std::optional<lodestone::CalibrationResult>& liveFit() const { return live_; }
  QString liveFitError() const { return live_error_; }  // why there is no fit yet
  std::array<MetricLight, 4> lights() const;           // gaps, variance, wobble, fit error
  bool accepted() const { return gate_.accepted(); }    // the hysteresis gate
  QString hint() const { return hint_; }
  double motionDegPerS() const { return motion_deg_s_; }  // how fast the field direction turns

  // Review and Saved
  const std::optional<lodestone::CalibrationResult>& result() const { return result_; }
  QStringList shortfalls() const;  // why the result is not acceptable (empty when it is)
  bool canSave() const;
  // Soft iron for compass headings only (stored with the record; never applied to localization data).
  bool headingOnlySoftIron() const { return heading_only_; }
  void setHeadingOnlySoftIron(bool on) { heading_only_ = on; }
  const std::optional<lodestone::CalibrationRecord>& savedRecord() const { return saved_; }
  QString lastError() const { return error_; }
  bool canSendToDevice() const;

  // Drawing data: raw points and the live or final fit's circles; the coverage cells.
  ProjectionPlot projection(lodestone::RotationPlane plane) const;
  CoverageMap coverage() const;

 public slots:
  void begin();           // Connect -> Live check (starts the source when it is not streaming)
  void startRotation();   // Live check -> Rotate (collecting from an empty set)
  void finishRotation();  // Rotate -> Review, when the samples give a fit
  void backToRotation();  // Review -> Rotate, keeping the samples
  void save();            // Review -> Saved
  void sendToDevice();    // Review or Saved, for MotionCal-firmware devices
  void cancel();          // anything -> Connect, nothing stored

 signals:
  void stepChanged(lodestone::models::CalibrationWizard::Step step);
  void liveChanged();     // field, points, fit, lights or hint changed (per sample: views coalesce)
  void resultChanged();
  void errorOccurred(const QString& message);

 private:
  void setStep(Step s);
  void onRawSample(const lodestone::RawSample& sample);
  void refit();
  void updateMotion(const lodestone::RawSample& sample);
  void updateHint();
  void fail(const QString& message);

  SourceManager* sources_;
  CalibrationStore store_;
  CalibrationUploader uploader_;
  lodestone::CalibrationParams params_;
  lodestone::AcceptanceGate gate_;
  Step step_ = Step::Connect;

  std::vector<lodestone::RawSample> samples_;  // the rotation, raw
  std::vector<lodestone::Vec3> points_;        // their magnetometer values
  std::size_t since_fit_ = 0;
  std::optional<lodestone::CalibrationResult> live_, result_;
  QString live_error_, hint_, error_;
  std::optional<lodestone::CalibrationRecord> saved_;
  bool heading_only_ = false;

  // Recent raw samples for |B| and the motion estimate.
  std::vector<lodestone::RawSample> recent_;
  double live_field_ut_;
  double motion_deg_s_ = 0.0;
  bool shaking_ = false;
};

}  // namespace lodestone::models
