// SurveyWalkModel: walk recording from the active source, storing and binning walks.
#include "survey_walk_model.h"

#include <set>

#include <QDateTime>
#include <QUndoStack>

#include "fingerprint/db_builder.h"
#include "project_model.h"
#include "source_manager.h"
#include "survey/survey_grid.h"
#include "undo_commands.h"

namespace lodestone::models {

SurveyWalkModel::SurveyWalkModel(ProjectModel* project, SourceManager* sources, QObject* parent)
    : QObject(parent), project_(project), sources_(sources) {
  connect(sources_, &SourceManager::sampleReceived, this, [this](const lodestone::RawSample& s) {
    if (!recorder_.recording()) return;
    recorder_.add_sample(s);
    emit changed();
  });
  connect(sources_, &SourceManager::stateChanged, this, [this](sensors::SampleSource::State st) {
    if (recorder_.recording() && st != sensors::SampleSource::State::Streaming)
      emit message(tr("The sensor stopped during the walk: finish it to keep what was recorded, or cancel."));
  });
  connect(project_, &ProjectModel::siteChanged, this, [this] {
    if (recorder_.recording() && project_->currentSiteIndex() != site_) {
      cancel();
      emit message(tr("Walk cancelled: another site was chosen."));
    }
    // Re-scaled (or origin or axis moved) on the Floor plan page while walking: the waypoints
    // clicked so far keep their plan pixels, like everything already stored.
    const lodestone::SiteData* sd = project_->currentSite();
    if (recorder_.recording() && sd) {
      const lodestone::FloorPlan& now = sd->site.plan;
      if (now.metres_per_pixel != frame_.metres_per_pixel || now.origin_u_px != frame_.origin_u_px ||
          now.origin_v_px != frame_.origin_v_px || now.rotation_deg != frame_.rotation_deg) {
        recorder_.reframe(frame_, now);
        frame_ = now;
      }
    }
    emit changed();
  });
}

int SurveyWalkModel::storedWalkCount() const {
  const auto* site = project_->currentSite();
  return site ? static_cast<int>(site->walks.size()) : 0;
}

bool SurveyWalkModel::start(QString* why) {
  auto fail = [why](const QString& m) {
    if (why) *why = m;
    return false;
  };
  if (recorder_.recording()) return fail(tr("A walk is already being recorded."));
  if (!project_->currentSite()) return fail(tr("There is no site to walk in."));
  if (!sources_->hasSource() || sources_->state() != sensors::SampleSource::State::Streaming)
    return fail(tr("No sensor is streaming: connect one on the Sensor page."));
  site_ = project_->currentSiteIndex();
  frame_ = project_->currentSite()->site.plan;
  frame_.image.clear();  // only the frame is needed, not a copy of the image
  const QString name = tr("Walk %1").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")));
  recorder_.start(name.toStdString(), sources_->sourceId().toStdString());
  emit changed();
  emit message(tr("Recording a walk: click the plan where you are each time you pass a landmark."));
  return true;
}

bool SurveyWalkModel::addWaypoint(const QPointF& p, QString* why) {
  if (!recorder_.add_waypoint({p.x(), p.y()})) {
    if (why) *why = recorder_.recording() ? tr("No sample yet: wait for the sensor.") : tr("No walk is being recorded.");
    return false;
  }
  emit changed();
  return true;
}

bool SurveyWalkModel::finish(QString* why) {
  if (!recorder_.recording()) return false;
  lodestone::Walk walk = recorder_.finish();
  emit changed();
  if (!lodestone::WalkRecorder::usable(walk)) {
    if (why) *why = tr("The walk needs at least two waypoints to place its samples; it was not stored.");
    return false;
  }
  const int n = static_cast<int>(walk.samples.size());
  project_->undoStack()->push(new AddWalkCommand(project_, site_, std::move(walk)));
  emit message(tr("Walk stored: %n samples.", nullptr, n));
  emit changed();
  return true;
}

void SurveyWalkModel::cancel() {
  recorder_.cancel();
  emit changed();
}

int SurveyWalkModel::binWalks(int min_samples, QString* summary) {
  const auto* site = project_->currentSite();
  if (!site || site->walks.empty()) {
    if (summary) *summary = tr("This site has no walks to bin.");
    return 0;
  }
  std::vector<const lodestone::Walk*> walks;
  for (const auto& w : site->walks) walks.push_back(&w);
  lodestone::BinningParams params;
  params.cell_m = site->site.grid_cell_m;
  params.min_samples = std::max(1, min_samples);
  params.keep_samples = true;
  std::vector<lodestone::Fingerprint> binned = lodestone::bin_walks(walks, site->site, params);
  std::set<lodestone::CellIndex> occupied;
  for (const auto& fp : site->fingerprints) occupied.insert(lodestone::cell_index_of(site->site, fp.position));
  std::vector<lodestone::Fingerprint> fresh;
  int skipped = 0;
  for (auto& fp : binned) {
    if (occupied.count(lodestone::cell_index_of(site->site, fp.position))) {
      ++skipped;  // a static capture of the cell is better than a walk passing through it
      continue;
    }
    fresh.push_back(std::move(fp));
  }
  const int added = static_cast<int>(fresh.size());
  if (added > 0)
    project_->undoStack()->push(new AddFingerprintsCommand(project_, project_->currentSiteIndex(), std::move(fresh),
                                                           tr("Bin %n walk(s)", nullptr, static_cast<int>(walks.size()))));
  const QString text = tr("Binned %n walk(s): ", nullptr, static_cast<int>(walks.size())) +
                       tr("%n new fingerprint(s)", nullptr, added) +
                       (skipped ? tr(", %n cell(s) already captured kept", nullptr, skipped) : QString());
  if (summary) *summary = text;
  emit message(text);
  return added;
}

}  // namespace lodestone::models
