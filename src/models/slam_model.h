// SlamModel: drives the core RatSlam one step at a time over a prepared input (a replayed walk or
// the demo robot run), timer-driven at a chosen speed in batches so the GUI stays responsive, and
// exposes what the SLAM page draws: the experience map, the odometry-only path, ground truth, the
// template and experience ids over time (Figure 18) with false matches, the pose-cell activity,
// counts and trajectory errors. All maths is the core's (RatSlam, make_report, false_matches,
// align_rigid_2d); the model only sequences it and converts to Qt types.
#pragma once

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QImage>
#include <QLineF>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QTimer>
#include <QVector>

#include "ratslam/ratslam.h"
#include "slam_input.h"

namespace lodestone::models {

class SourceManager;

// The Figure-18 diagrams: id against time, and the steps marked as false matches.
struct SlamMatchSeries {
  QVector<QPointF> templates;         // (t s, template id) for every step with a view
  QVector<QPointF> falseTemplates;    // steps that matched a template first seen > 1 m away
  QVector<QPointF> experiences;       // (t s, experience id) for every step with an experience
  QVector<QPointF> falseExperiences;  // steps that switched to an experience created > 1 m away
};

class SlamModel : public QObject {
  Q_OBJECT

 public:
  static constexpr int kTickMs = 20;          // timer period
  static constexpr int kBudgetMs = 12;        // work per tick, so the event loop keeps up
  static constexpr int kPublishMs = 40;       // updated() at most 25 times a second while running

  explicit SlamModel(QObject* parent = nullptr);
  ~SlamModel() override;

  // Replaces the input and resets the run (stopped, at step 0).
  void setInput(SlamInput input);
  bool hasInput() const { return input_.size() > 0; }
  const SlamInput& input() const { return input_; }

  // Why a live source cannot drive RatSLAM here (always non-empty in this version): RatSLAM needs
  // odometry with every reading and the live sources deliver magnetometer and IMU samples only.
  static QString liveSourceUnavailableReason(const SourceManager* sources);

  // Parameters for the next run. Validated (false and *error on failure). Applied at once when the
  // run has not started, else at the next reset(): a run keeps the parameters it started with.
  bool setParams(const lodestone::RatSlamParams& params, QString* error = nullptr);
  const lodestone::RatSlamParams& params() const { return params_; }
  const lodestone::RatSlamParams& runParams() const;  // of the current run
  bool paramsPending() const { return pending_; }

  // Steps per second of input time while running; 0 runs as fast as the budget allows.
  void setStepsPerSecond(double sps);
  double stepsPerSecond() const { return sps_; }

  bool running() const { return timer_.isActive(); }
  bool finished() const { return hasInput() && position() >= input_.size(); }
  std::size_t position() const { return slam_ ? slam_->trace().size() : 0; }
  // Runs up to n steps now (not timer-driven); returns the steps done. Emits updated() once.
  std::size_t advance(std::size_t n);
  void runToEnd() { advance(input_.size()); }

  const lodestone::RatSlam* slam() const { return slam_.get(); }
  lodestone::RatSlamReport report() const;  // counts and ATE of the steps so far

  // Map-frame drawing data (metres).
  QVector<QPointF> experiencePositions() const;
  QVector<QLineF> linkLines() const;
  int currentExperience() const;            // -1 before the first
  QVector<QPointF> odometryPath() const;    // dead reckoning alone
  QVector<QPointF> ratslamPath() const;     // every step on the relaxed map
  // Ground truth of the steps so far, rigidly aligned onto `estimate` (the ATE alignment, the
  // other way round), so it can be drawn beside either path; empty without truth.
  QVector<QPointF> truthAlignedTo(const QVector<QPointF>& estimate) const;
  SlamMatchSeries matchSeries() const;
  // The pose cells summed over theta, dim_xy square, y up, viridis scaled to the maximum.
  QImage poseCellImage() const;

  // Writes the core export (experience map JSON/CSV, trajectories, matches, params, summary).
  bool exportRun(const QString& dir, QString* error = nullptr) const;

 public slots:
  void start();
  void pause();
  void step() { advance(1); }
  void reset();

 signals:
  void updated();        // the run advanced or was reset
  void stateChanged();   // started, paused, finished
  void inputChanged();
  void paramsChanged();
  void errorOccurred(const QString& message);

 private:
  void tick();
  std::size_t runSteps(std::size_t n, qint64 budgetMs);
  void rebuild();

  SlamInput input_;
  lodestone::RatSlamParams params_;
  bool pending_ = false;
  std::unique_ptr<lodestone::RatSlam> slam_;
  double sps_ = 25.0;
  double credit_ = 0.0;  // steps owed by the clock at the chosen speed
  QTimer timer_;
  QElapsedTimer clock_, published_;
  double computeS_ = 0.0;  // time spent in RatSlam::step, for iterations_per_s
};

}  // namespace lodestone::models
