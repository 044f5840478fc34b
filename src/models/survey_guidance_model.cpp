// SurveyGuidanceModel: ProjectModel edits -> GpMapStore map of F -> core plan_survey -> the page.
#include "survey_guidance_model.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include <QLocale>

#include "component_names.h"
#include "gp_map_store.h"
#include "gpmap/survey_plan.h"
#include "project_model.h"

namespace lodestone::models {

SurveyGuidanceModel::SurveyGuidanceModel(ProjectModel* project, QObject* parent) : QObject(parent), project_(project) {
  // siteChanged follows every edit of the current site (a capture, an undo, a new room).
  connect(project_, &ProjectModel::siteChanged, this, &SurveyGuidanceModel::refresh);
  refresh();
}

void SurveyGuidanceModel::setTargetSd(double ut) {
  if (!(ut > 0.0) || !std::isfinite(ut) || ut == targetSd_) return;
  targetSd_ = ut;
  refresh();
}

void SurveyGuidanceModel::setCount(int n) {
  n = std::clamp(n, 1, 50);
  if (n == count_) return;
  count_ = n;
  refresh();
}

QString SurveyGuidanceModel::summary() const {
  if (walkable_ == 0) return tr("No walkable cells: draw the rooms on the floor plan first.");
  if (!hasMap_) return mapMessage_;
  return tr("%1 % of the walkable area known to %2 %3")
      .arg(QLocale().toString(coverage_, 'f', 0), QLocale().toString(targetSd_, 'f', 1), fieldUnit());
}

void SurveyGuidanceModel::refresh() {
  hasMap_ = false;
  coverage_ = 0.0;
  measured_ = walkable_ = 0;
  suggestions_.clear();
  mapMessage_.clear();
  const int site = project_->currentSiteIndex();
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    emit changed();
    return;
  }
  QString why;
  const auto m = project_->gpMaps()->map(site, lodestone::Component::F, &why);
  if (!m) mapMessage_ = tr("The map confidence appears after the first 3 cells (%1).").arg(why);
  lodestone::SurveyPlanOptions opt;
  opt.target_sd_ut = targetSd_;
  opt.count = count_;
  try {
    const lodestone::SurveyPlan plan = lodestone::plan_survey(*sd, m ? &m->map : nullptr, opt);
    hasMap_ = m != nullptr;
    coverage_ = plan.coverage_pct;
    measured_ = plan.cells_measured;
    walkable_ = plan.cells_walkable;
    for (const auto& s : plan.suggestions)
      suggestions_ << Suggestion{QPointF(s.position.x, s.position.y), s.sd_ut, QString::fromStdString(s.room)};
  } catch (const std::exception& e) {
    mapMessage_ = QString::fromStdString(e.what());
  }
  emit changed();
}

}  // namespace lodestone::models
