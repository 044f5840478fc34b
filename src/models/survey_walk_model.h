// SurveyWalkModel: the Survey page's continuous walk mode. While recording, every sample of the
// active source joins the walk and each click on the plan is a waypoint at the time of the latest
// sample (positions in between are interpolated in time, like the datasets in shared/datasets).
// Finishing stores the walk by an undo command; binning turns the site's walks into fingerprints
// (core db_builder) for the cells that have none yet, again as one undo step.
#pragma once

#include <QObject>
#include <QPointF>
#include <QString>

#include "survey/walk_recorder.h"

namespace lodestone::models {

class ProjectModel;
class SourceManager;

class SurveyWalkModel : public QObject {
  Q_OBJECT

 public:
  SurveyWalkModel(ProjectModel* project, SourceManager* sources, QObject* parent = nullptr);

  bool recording() const { return recorder_.recording(); }
  int sampleCount() const { return static_cast<int>(recorder_.walk().samples.size()); }
  int waypointCount() const { return static_cast<int>(recorder_.walk().waypoints.size()); }
  const lodestone::Walk& current() const { return recorder_.walk(); }
  int storedWalkCount() const;  // walks of the current site

  // False with *why when no source streams or a recording runs.
  bool start(QString* why = nullptr);
  bool addWaypoint(const QPointF& site, QString* why = nullptr);
  // Stores the walk (needs two waypoints); false with *why and the walk dropped otherwise.
  bool finish(QString* why = nullptr);
  void cancel();

  // Bins every walk of the current site into cells of the site grid (at least `min_samples` per
  // cell) and adds fingerprints for the cells without one. Returns how many were added.
  int binWalks(int min_samples = 5, QString* summary = nullptr);

 signals:
  void changed();  // recording state, counts
  void message(const QString& text);

 private:
  ProjectModel* project_;
  SourceManager* sources_;
  lodestone::WalkRecorder recorder_;
  int site_ = -1;
  lodestone::FloorPlan frame_;  // the site's plan frame the running walk's waypoints are in
};

}  // namespace lodestone::models
