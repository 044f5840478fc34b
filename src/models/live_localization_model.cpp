// LiveLocalizationModel: per sample the core Localizer, the off-map rule, the error to truth and the
// trails; per published frame (<= 25 Hz) the k best cells and the posterior image.
#include "live_localization_model.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>

#include "component_names.h"
#include "gp_map_store.h"
#include "project_model.h"
#include "replay_source.h"
#include "simulated_source.h"

namespace lodestone::models {

namespace {
constexpr int kMinRunSamples = 3;  // a hold time alone would let two slow samples flip the warning
QPointF qt(const lodestone::Point2& p) { return {p.x, p.y}; }
}  // namespace

LiveLocalizationModel::LiveLocalizationModel(ProjectModel* project, QObject* parent)
    : QObject(parent), project_(project) {
  publish_.setSingleShot(true);
  publish_.setInterval(kPublishIntervalMs);
  connect(&publish_, &QTimer::timeout, this, &LiveLocalizationModel::publish);
  connect(project_, &ProjectModel::siteChanged, this, &LiveLocalizationModel::rebuildDatabase);
  active_ = chooseComponents(caps_, true);
  rebuildDatabase();
}

LiveLocalizationModel::~LiveLocalizationModel() = default;

void LiveLocalizationModel::setSource(sensors::SampleSource* source) {
  if (source_ == source) return;
  if (source_) disconnect(source_, nullptr, this, nullptr);
  source_ = source;
  truth_ = nullptr;
  caps_.haveSample = false;
  caps_.gravity = false;
  if (source) {
    connect(source, &sensors::SampleSource::sampleReceived, this, &LiveLocalizationModel::processSample);
    // The simulator emits a sample before it moves on, so its position is the sample's truth (direct
    // connections only: the simulator lives in the GUI thread).
    if (auto* sim = qobject_cast<sensors::SimulatedSource*>(source)) {
      QPointer<sensors::SimulatedSource> p(sim);
      truth_ = [p](const lodestone::RawSample&) -> std::optional<lodestone::Point2> {
        return p ? std::optional(p->position()) : std::nullopt;
      };
    } else if (auto* replay = qobject_cast<sensors::ReplaySource*>(source)) {
      QPointer<sensors::ReplaySource> p(replay);
      truth_ = [p](const lodestone::RawSample& s) -> std::optional<lodestone::Point2> {
        return p ? p->walk().position_at(s.t) : std::nullopt;
      };
    }
  }
  updateDecision();
  reset();
}

void LiveLocalizationModel::setChoice(Choice c) {
  if (c == choice_) return;
  choice_ = c;
  updateDecision();
}

void LiveLocalizationModel::setOrientationFixed(bool fixed, const QString& why) {
  if (fixed == caps_.orientationFixed && why == caps_.orientationWhy) return;
  caps_.orientationFixed = fixed;
  caps_.orientationWhy = why;
  updateDecision();
}

QString LiveLocalizationModel::activeLabel() const { return componentSetLabel(active_.set, db_.has_tilt()); }
QString LiveLocalizationModel::componentReason() const { return active_.reason; }

void LiveLocalizationModel::setSigma(double ut) {
  if (!(ut > 0.0) || !std::isfinite(ut) || ut == params_.model.sigma_ut) return;
  params_.model.sigma_ut = ut;
  rebuildLocalizer();
  emit settingsChanged();
}

void LiveLocalizationModel::setRoom(int room) {
  if (room < -1 || room >= static_cast<int>(db_.room_names().size())) room = -1;
  if (room == room_) return;
  room_ = room;
  reset();
  emit settingsChanged();
}

QStringList LiveLocalizationModel::roomNames() const {
  QStringList out;
  for (const auto& n : db_.room_names()) out << QString::fromStdString(n);
  return out;
}

void LiveLocalizationModel::setMethod(lodestone::EstimateMethod m) {
  if (m == params_.method) return;
  params_.method = m;
  rebuildLocalizer();
  emit settingsChanged();
}

void LiveLocalizationModel::setK(int k) {
  if (k < 1 || k == params_.k) return;
  params_.k = k;
  rebuildLocalizer();
  emit settingsChanged();
}

void LiveLocalizationModel::setTrailCapacity(int n) {
  if (n < 2 || n == trailCapacity_) return;
  trailCapacity_ = n;
  reset();
}

QString LiveLocalizationModel::offMapRule() {
  return tr("Off the map: for %1 s or longer, even the best-matching fingerprint differs from the reading "
            "by more than %2 \u03c3 in at least one of the compared components. A correct map explains "
            "a reading within 4 \u03c3 with probability 99.99 %; beyond it the device is outside the "
            "surveyed area, the sensor is not calibrated, or the room changed.")
      .arg(kOffMapHoldS)
      .arg(kOffMapSigmas);
}

QString LiveLocalizationModel::bandRule() {
  return tr("Outside the map's band: for %1 s or longer, the reading's F differs from the Gaussian-process "
            "map at the best match by more than %2 times the sd the map expects of a reading there. The "
            "map predicts a reading within 3 sd with probability 99.7 %; beyond it the field has changed "
            "since the survey (moved furniture, new steel) or the sensor has an offset.")
      .arg(kOffMapHoldS)
      .arg(kBandZ);
}

const std::vector<double>& LiveLocalizationModel::weights() const {
  static const std::vector<double> none;
  return localizer_ && weightsValid_ ? localizer_->last_weights() : none;
}

void LiveLocalizationModel::rebuildDatabase() {
  localizer_.reset();  // it borrows db_
  const lodestone::SiteData* sd = project_->currentSite();
  db_ = sd ? lodestone::FingerprintDb(sd->fingerprints, sd->site) : lodestone::FingerprintDb();
  siteName_ = sd ? QString::fromStdString(sd->site.name) : QString();
  cell_ = sd ? sd->site.grid_cell_m : 1.0;
  posterior_.setSite(sd);
  bandMap_ = sd ? project_->gpMaps()->map(project_->currentSiteIndex(), lodestone::Component::F) : nullptr;
  room_ = -1;
  active_ = decide();  // the database's tilt decides between H, Z and F
  rebuildLocalizer();
  emit settingsChanged();
}

void LiveLocalizationModel::rebuildLocalizer() {
  localizer_.reset();
  params_.model.components = active_.set;
  if (!db_.empty()) localizer_ = std::make_unique<lodestone::Localizer>(db_, params_);
  reset();
}

ComponentDecision LiveLocalizationModel::decide() const {
  const ComponentDecision automatic = chooseComponents(caps_, db_.has_tilt());
  if (choice_ == Choice::Automatic) return automatic;
  ComponentDecision d;
  d.set = choice_ == Choice::F ? lodestone::ComponentSet::F
                               : choice_ == Choice::HZ ? lodestone::ComponentSet::HZ : lodestone::ComponentSet::XYZ;
  d.reason = tr("Chosen by hand; automatic would compare %1. %2")
                 .arg(componentSetLabel(automatic.set, db_.has_tilt()), automatic.reason);
  return d;
}

void LiveLocalizationModel::updateDecision() {
  const ComponentDecision d = decide();
  if (d.set == active_.set && d.reason == active_.reason) return;
  const bool rebuild = d.set != active_.set || !localizer_;
  active_ = d;
  if (rebuild) rebuildLocalizer();
  emit settingsChanged();
}

void LiveLocalizationModel::reset() {
  snap_ = LiveSnapshot{};
  trail_ = PointRing(trailCapacity_);
  truthTrail_ = PointRing(trailCapacity_);
  lastTrailT_ = 0.0;
  weightsValid_ = false;
  errorSum_ = 0.0;
  firstT_ = 0.0;
  costNs_ = costCount_ = 0;
  offMapHold_.reset();
  bandHold_.reset();
  image_ = QImage();
  publish_.stop();
  emit updated();
}

void LiveLocalizationModel::Hold::update(double t, bool condition, bool& state) {
  // One transient (a door, a passing trolley) neither raises nor clears a warning.
  if (condition == state) {
    runStart.reset();
    return;
  }
  if (!runStart || t < *runStart) {
    runStart = t;
    runCount = 0;
  }
  ++runCount;
  if (t - *runStart >= kOffMapHoldS && runCount >= kMinRunSamples) {
    state = condition;
    runStart.reset();
  }
}

void LiveLocalizationModel::processSample(const lodestone::RawSample& sample) {
  QElapsedTimer clock;
  clock.start();
  const bool gravity = sample.up_in_sensor().has_value();
  if (!caps_.haveSample || caps_.gravity != gravity) {
    caps_.haveSample = true;
    caps_.gravity = gravity;
    updateDecision();  // may rebuild the localizer, which resets the statistics
  }
  LiveSnapshot& s = snap_;
  ++s.samples;
  if (s.samples == 1) firstT_ = sample.t;
  else if (sample.t > firstT_) s.rateHz = static_cast<double>(s.samples - 1) / (sample.t - firstT_);
  s.reading = sample.components();
  if (!localizer_) {
    ++s.rejected;
    s.lastError = tr("The site has no fingerprints to localize against.");
    schedule();
    return;
  }
  try {
    estimate_ = localizer_->locate(s.reading, std::nullopt, room_);
    weightsValid_ = true;
  } catch (const std::exception& e) {
    weightsValid_ = false;
    ++s.rejected;
    s.lastError = tr("Sample not localized: %1.").arg(QString::fromStdString(e.what()));
    schedule();
    return;
  }
  const lodestone::Estimate& e = estimate_;
  s.valid = true;
  s.time = sample.t;
  s.position = qt(e.position);
  s.mapPosition = qt(e.map_position);
  s.mapIndex = static_cast<int>(e.map_index);
  s.bestLogLikelihood = e.best_log_likelihood;
  for (int c = 0; c < lodestone::kComponentCount; ++c)
    s.database[c] = db_.value(e.map_index, static_cast<lodestone::Component>(c));
  double worst = 0.0;
  for (lodestone::Component c : localizer_->model().components())
    worst = std::max(worst, std::abs(value(s.reading, c) - db_.value(e.map_index, c)));
  s.worstDeviation = worst / params_.model.sigma_ut;
  offMapHold_.update(sample.t, s.worstDeviation > kOffMapSigmas, s.offMap);
  s.bandZ = std::numeric_limits<double>::quiet_NaN();
  const double f = value(s.reading, lodestone::Component::F);
  if (bandMap_ && std::isfinite(f)) {
    const lodestone::GpPrediction p = bandMap_->map.predict(e.map_position.x, e.map_position.y);
    s.bandZ = (f - p.mean_ut) / bandMap_->map.reading_sd(p);
    bandHold_.update(sample.t, std::abs(s.bandZ) > kBandZ, s.outOfBand);
  }

  std::optional<lodestone::Point2> truth = truth_ ? truth_(sample) : std::nullopt;
  s.truth = truth ? std::optional(qt(*truth)) : std::nullopt;
  if (truth) {
    s.error = lodestone::distance(e.position, *truth);
    errorSum_ += s.error;
    ++s.errorCount;
    s.meanError = errorSum_ / static_cast<double>(s.errorCount);
  }
  if (trail_.empty() || sample.t - lastTrailT_ >= kTrailSpacingS - 1e-6 || sample.t < lastTrailT_) {
    lastTrailT_ = sample.t;
    trail_.push(s.position);
    if (s.truth) truthTrail_.push(*s.truth);
  }
  costNs_ += clock.nsecsElapsed();
  ++costCount_;
  s.costMicros = 1e-3 * static_cast<double>(costNs_) / static_cast<double>(costCount_);
  schedule();
}

void LiveLocalizationModel::schedule() {
  if (!publish_.isActive()) publish_.start();
}

void LiveLocalizationModel::flush() {
  publish_.stop();
  publish();
}

void LiveLocalizationModel::publish() {
  LiveSnapshot& s = snap_;
  s.kBest.clear();
  s.kBestPositions.clear();
  const std::vector<double>& w = weights();
  if (s.valid && !w.empty()) {
    const lodestone::Estimate& e = estimate_;
    // A fingerprint stands for its whole cell: add the variance of a uniform cell (c^2 / 12) so a
    // posterior on one cell still draws the area it cannot resolve.
    const double within = cell_ * cell_ / 12.0;
    s.covXX = e.cov_xx + within;
    s.covYY = e.cov_yy + within;
    s.covXY = e.cov_xy;
    s.ellipse = ellipseFromCovariance(s.covXX, s.covXY, s.covYY, kEllipse95);
    const int r = db_.room(e.map_index);
    s.mapRoom = r >= 0 && r < static_cast<int>(db_.room_names().size())
                    ? QString::fromStdString(db_.room_names()[static_cast<size_t>(r)]) : QString();
    std::vector<int> idx(w.size());
    std::iota(idx.begin(), idx.end(), 0);
    const auto k = static_cast<long>(std::min<size_t>(static_cast<size_t>(params_.k), idx.size()));
    std::partial_sort(idx.begin(), idx.begin() + k, idx.end(),
                      [&w](int a, int b) { return w[static_cast<size_t>(a)] > w[static_cast<size_t>(b)]; });
    for (long j = 0; j < k; ++j) {
      if (!(w[static_cast<size_t>(idx[j])] > 0.0)) break;
      s.kBest << idx[j];
      s.kBestPositions << qt(db_.position(static_cast<size_t>(idx[j])));
    }
    image_ = posterior_.render(w, posteriorLog10Min(), posteriorLog10Max());
  }
  emit updated();
}

}  // namespace lodestone::models
