// SlamModel: the step loop over the core RatSlam, its timer and budget, and the conversions of the
// core's trace and map into what the SLAM page draws.
#include "slam_model.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "field/colormap.h"
#include "ratslam/trajectory_metrics.h"
#include "source_manager.h"

namespace lodestone::models {

SlamModel::SlamModel(QObject* parent) : QObject(parent) {
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &SlamModel::tick);
  rebuild();
}

SlamModel::~SlamModel() = default;

void SlamModel::rebuild() {
  slam_ = std::make_unique<RatSlam>(params_, make_magnetic_local_view(params_.local_view));
  pending_ = false;
  credit_ = 0.0;
  computeS_ = 0.0;
}

void SlamModel::setInput(SlamInput input) {
  const bool was = running();
  timer_.stop();
  input_ = std::move(input);
  rebuild();
  emit inputChanged();
  emit updated();
  if (was) emit stateChanged();
}

QString SlamModel::liveSourceUnavailableReason(const SourceManager* sources) {
  const QString what = sources && sources->hasSource()
                           ? tr("The connected source (%1) delivers magnetometer and IMU samples without odometry.")
                                 .arg(sources->sourceId())
                           : tr("No live source is connected.");
  return what + QLatin1Char(' ') +
         tr("RatSLAM needs odometry with every reading, and pedestrian dead reckoning needs the whole walk "
            "(to pick the heading axis), so live SLAM is not available yet: record the walk, then replay it "
            "here with PDR or wheel odometry.");
}

bool SlamModel::setParams(const RatSlamParams& params, QString* error) {
  try {
    validate(params);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  params_ = params;
  if (position() == 0) {
    rebuild();
    emit updated();
  } else {
    pending_ = true;
  }
  emit paramsChanged();
  return true;
}

const RatSlamParams& SlamModel::runParams() const {
  return slam_->params();
}

void SlamModel::setStepsPerSecond(double sps) {
  sps_ = std::max(0.0, sps);
  credit_ = 0.0;
}

void SlamModel::start() {
  if (!hasInput() || finished() || running()) return;
  credit_ = 0.0;
  clock_.start();
  published_.start();
  timer_.start();
  emit stateChanged();
}

void SlamModel::pause() {
  if (!running()) return;
  timer_.stop();
  emit stateChanged();
  emit updated();
}

void SlamModel::reset() {
  const bool was = running();
  timer_.stop();
  rebuild();
  emit updated();
  if (was) emit stateChanged();
}

std::size_t SlamModel::runSteps(std::size_t n, qint64 budgetMs) {
  QElapsedTimer t;
  t.start();
  std::size_t done = 0;
  while (done < n && !finished()) {
    const std::size_t k = position();
    if (k >= input_.odometry.steps.size() || k >= input_.samples.size()) {
      timer_.stop();
      emit errorOccurred(tr("The input has odometry or readings for only part of its %1 steps.").arg(input_.size()));
      emit stateChanged();
      break;
    }
    try {
      slam_->step(input_.odometry.steps[k], &input_.samples[k], input_.t[k]);
    } catch (const std::exception& e) {
      timer_.stop();
      emit errorOccurred(tr("RatSLAM stopped at step %1: %2").arg(k).arg(QString::fromUtf8(e.what())));
      emit stateChanged();
      break;
    }
    ++done;
    if (budgetMs >= 0 && t.elapsed() >= budgetMs) break;
  }
  computeS_ += double(t.nsecsElapsed()) * 1e-9;
  return done;
}

std::size_t SlamModel::advance(std::size_t n) {
  if (!hasInput()) return 0;
  const std::size_t done = runSteps(n, -1);
  emit updated();
  if (finished()) emit stateChanged();
  return done;
}

void SlamModel::tick() {
  std::size_t want = input_.size();
  if (sps_ > 0) {
    credit_ += sps_ * double(clock_.restart()) * 1e-3;
    want = static_cast<std::size_t>(credit_);
    credit_ -= double(want);
  }
  runSteps(want, kBudgetMs);
  if (sps_ > 0) credit_ = std::min(credit_, sps_);  // a slow machine does not owe a backlog
  if (finished()) {
    timer_.stop();
    emit updated();
    emit stateChanged();
  } else if (published_.elapsed() >= kPublishMs) {
    published_.restart();
    emit updated();
  }
}

RatSlamReport SlamModel::report() const {
  std::vector<std::optional<Point2>> truth;
  if (input_.hasTruth()) truth.assign(input_.truth.begin(), input_.truth.begin() + std::ptrdiff_t(position()));
  return make_report(*slam_, truth);
}

QVector<QPointF> SlamModel::experiencePositions() const {
  QVector<QPointF> out;
  for (const Experience& e : slam_->experience_map().experiences()) out.append({e.map.x, e.map.y});
  return out;
}

QVector<QLineF> SlamModel::linkLines() const {
  QVector<QLineF> out;
  const auto& exps = slam_->experience_map().experiences();
  for (const ExperienceLink& l : slam_->experience_map().links())
    out.append(QLineF(exps[l.from].map.x, exps[l.from].map.y, exps[l.to].map.x, exps[l.to].map.y));
  return out;
}

int SlamModel::currentExperience() const {
  const auto c = slam_->experience_map().current();
  return c ? int(*c) : -1;
}

QVector<QPointF> SlamModel::odometryPath() const {
  QVector<QPointF> out;
  for (const RatSlamStep& s : slam_->trace()) out.append({s.odometry.x, s.odometry.y});
  return out;
}

QVector<QPointF> SlamModel::ratslamPath() const {
  QVector<QPointF> out;
  for (const Pose2& p : slam_->final_trajectory()) out.append({p.x, p.y});
  return out;
}

QVector<QPointF> SlamModel::truthAlignedTo(const QVector<QPointF>& estimate) const {
  const std::size_t n = std::min<std::size_t>(std::size_t(estimate.size()), position());
  if (!input_.hasTruth() || n < 2) return {};
  std::vector<Point2> truth, est;
  for (std::size_t k = 0; k < n; ++k) {
    truth.push_back(*input_.truth[k]);
    est.push_back({estimate[qsizetype(k)].x(), estimate[qsizetype(k)].y()});
  }
  const RigidAlignment2D a = align_rigid_2d(truth, est);
  QVector<QPointF> out;
  for (const Point2& p : truth) {
    const Point2 q = a.apply(p);
    out.append({q.x, q.y});
  }
  return out;
}

SlamMatchSeries SlamModel::matchSeries() const {
  SlamMatchSeries m;
  const auto& tr = slam_->trace();
  std::vector<std::optional<Point2>> truth;
  if (input_.hasTruth()) truth.assign(input_.truth.begin(), input_.truth.begin() + std::ptrdiff_t(tr.size()));
  const FalseMatchMarks marks = false_matches(*slam_, truth);
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const RatSlamStep& s = tr[k];
    if (s.template_id) {
      const QPointF p(s.t_s, double(*s.template_id));
      m.templates.append(p);
      if (marks.template_false[k]) m.falseTemplates.append(p);
    }
    if (s.experience_id) {
      const QPointF p(s.t_s, double(*s.experience_id));
      m.experiences.append(p);
      if (marks.experience_false[k]) m.falseExperiences.append(p);
    }
  }
  return m;
}

QImage SlamModel::poseCellImage() const {
  const PoseCellNetwork& pc = slam_->pose_cells();
  const int n = pc.params().dim_xy;
  const std::vector<double> v = pc.xy_projection();
  const double hi = *std::max_element(v.begin(), v.end());
  QImage img(n, n, QImage::Format_RGB32);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const Rgba c = viridis(hi > 0 ? v[std::size_t(y * n + x)] / hi : 0.0);
      img.setPixel(x, n - 1 - y, qRgb(c.r, c.g, c.b));
    }
  return img;
}

bool SlamModel::exportRun(const QString& dir, QString* error) const {
  if (position() == 0) {
    if (error) *error = tr("Nothing to export: the run has not started.");
    return false;
  }
  std::vector<std::optional<Point2>> truth;
  if (input_.hasTruth()) truth.assign(input_.truth.begin(), input_.truth.begin() + std::ptrdiff_t(position()));
  RunProvenance prov = input_.provenance;
  prov.view = slam_->local_view().name();
  const double rate = computeS_ > 0 ? double(position()) / computeS_ : 0.0;
  try {
    export_ratslam_run(dir.toStdString(), *slam_, truth, prov, rate);
  } catch (const std::exception& e) {
    if (error) *error = tr("Export to %1 failed: %2").arg(dir, QString::fromUtf8(e.what()));
    return false;
  }
  return true;
}

}  // namespace lodestone::models
