// SurveyGuidanceModel: survey guidance from the current site's Gaussian-process map. After every
// capture it recomputes the map confidence (the share of the walkable cells whose predicted field
// sd is at or below a target) and the next cells to measure, largest sd first and at least
// minSeparation apart (core gpmap/survey_plan.h). The surveyor may follow them or not; nothing
// here changes the survey.
#pragma once

#include <QList>
#include <QObject>
#include <QPointF>
#include <QString>

#include "field/field_components.h"

namespace lodestone::models {

class ProjectModel;

class SurveyGuidanceModel : public QObject {
  Q_OBJECT

 public:
  struct Suggestion {
    QPointF position;   // site metres: the centre of a grid cell
    double sdUt = 0.0;  // NaN before there is a map
    QString room;
  };

  explicit SurveyGuidanceModel(ProjectModel* project, QObject* parent = nullptr);

  static constexpr double kDefaultTargetSdUt = 1.5;
  double targetSd() const { return targetSd_; }
  void setTargetSd(double ut);  // ignored unless > 0
  int count() const { return count_; }
  void setCount(int n);         // clamped to 1..50

  // Outputs, valid after changed().
  bool hasMap() const { return hasMap_; }
  double coveragePct() const { return coverage_; }
  int cellsMeasured() const { return measured_; }
  int cellsWalkable() const { return walkable_; }
  const QList<Suggestion>& suggestions() const { return suggestions_; }
  // Why there is no map yet (too few cells), or empty.
  QString mapMessage() const { return mapMessage_; }
  // "73 % of the walkable area known to 1.5 uT" for the page.
  QString summary() const;

 public slots:
  void refresh();

 signals:
  void changed();

 private:
  ProjectModel* project_;
  double targetSd_ = kDefaultTargetSdUt;
  int count_ = 5;
  bool hasMap_ = false;
  double coverage_ = 0.0;
  int measured_ = 0, walkable_ = 0;
  QList<Suggestion> suggestions_;
  QString mapMessage_;
};

}  // namespace lodestone::models
