// The SLAM page: controls on the left (input, run, speed, parameters, counters, pose cells), the
// Figure-19 map view and the Figure-18 charts on the right. Redraws are coalesced to 10 Hz.
#include "slam_page.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QTimer>
#include <QVBoxLayout>

#include "project_model.h"
#include "slam_map_view.h"
#include "slam_match_charts.h"
#include "slam_model.h"
#include "slam_params_panel.h"
#include "source_manager.h"
#include "sim/robot_run.h"

namespace lodestone::app {

namespace {
enum SourceKind { Robot = 0, SiteWalk = 1, WalkFile = 2, Live = 3 };
constexpr int kKindRole = Qt::UserRole, kIndexRole = Qt::UserRole + 1;
constexpr int kPoseCellPx = 150;
}  // namespace

SlamPage::SlamPage(models::ProjectModel* project, models::SourceManager* sources, QWidget* parent)
    : QWidget(parent), project_(project), sources_(sources), model_(new models::SlamModel(this)) {
  setObjectName(QStringLiteral("slamPage"));
  auto* controls = new QWidget(this);
  auto* side = new QVBoxLayout(controls);
  side->setContentsMargins(0, 0, 0, 0);

  auto* inputBox = new QGroupBox(tr("Input"), controls);
  auto* inputLayout = new QVBoxLayout(inputBox);
  source_ = new QComboBox(inputBox);
  source_->setObjectName(QStringLiteral("slamSource"));
  source_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  source_->setMinimumContentsLength(26);
  source_->setToolTip(tr("What RatSLAM runs on: the simulated robot in the demo house, a walk of the current site, "
                         "or a walk CSV file."));
  inputLayout->addWidget(source_);
  auto* odoRow = new QHBoxLayout;
  odoRow->addWidget(new QLabel(tr("Odometry"), inputBox));
  odometry_ = new QComboBox(inputBox);
  odometry_->setObjectName(QStringLiteral("slamOdometry"));
  odometry_->addItem(tr("wheel v, w columns"), int(OdometrySource::Columns));
  odometry_->addItem(tr("pedestrian dead reckoning"), int(OdometrySource::Pdr));
  odometry_->addItem(tr("ground truth + noise (simulated)"), int(OdometrySource::TruthNoise));
  odometry_->setToolTip(tr("Odometry of a replayed walk: its v, w columns, steps detected on its accelerometer, "
                           "or simulated from its ground truth with the Kok-Solin noise and bias model (labelled "
                           "as simulated in every export)."));
  odoRow->addWidget(odometry_, 1);
  inputLayout->addLayout(odoRow);
  side->addWidget(inputBox);

  auto* runBox = new QGroupBox(tr("Run"), controls);
  auto* runLayout = new QGridLayout(runBox);
  start_ = new QPushButton(tr("Start"), runBox);
  pause_ = new QPushButton(tr("Pause"), runBox);
  step_ = new QPushButton(tr("Step"), runBox);
  reset_ = new QPushButton(tr("Reset"), runBox);
  start_->setObjectName(QStringLiteral("slamStart"));
  step_->setToolTip(tr("Run one step (one sample) of RatSLAM."));
  reset_->setToolTip(tr("Back to step 0 with the parameters shown."));
  runLayout->addWidget(start_, 0, 0);
  runLayout->addWidget(pause_, 0, 1);
  runLayout->addWidget(step_, 1, 0);
  runLayout->addWidget(reset_, 1, 1);
  runLayout->addWidget(new QLabel(tr("Speed"), runBox), 2, 0);
  speed_ = new QComboBox(runBox);
  speed_->addItem(tr("real time"), 1.0);
  speed_->addItem(tr("5\u00d7"), 5.0);
  speed_->addItem(tr("20\u00d7"), 20.0);
  speed_->addItem(tr("as fast as possible"), 0.0);
  speed_->setCurrentIndex(2);
  runLayout->addWidget(speed_, 2, 1);
  export_ = new QPushButton(tr("Export run\u2026"), runBox);
  export_->setToolTip(tr("Write the experience map (JSON, CSV), trajectories, template and experience ids over "
                         "time, the parameters and the summary into a folder."));
  runLayout->addWidget(export_, 3, 0, 1, 2);
  side->addWidget(runBox);

  auto* paramBox = new QGroupBox(tr("Parameters"), controls);
  auto* paramLayout = new QVBoxLayout(paramBox);
  params_ = new SlamParamsPanel(paramBox);
  paramLayout->addWidget(params_);
  pending_ = new QLabel(tr("Changed parameters apply at Reset."), paramBox);
  pending_->setStyleSheet(QStringLiteral("color: #a05000"));
  pending_->setVisible(false);
  paramLayout->addWidget(pending_);
  side->addWidget(paramBox);

  side->addStretch();

  auto* scroll = new QScrollArea(this);
  scroll->setWidget(controls);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumWidth(controls->sizeHint().width() + 20);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

  map_ = new SlamMapView(this);
  templates_ = new SlamMatchChart(tr("View templates over time"), tr("template id"), this);
  experiences_ = new SlamMatchChart(tr("Experiences over time"), tr("experience id"), this);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("slamStatus"));
  status_->setWordWrap(true);
  auto* stateBox = new QGroupBox(tr("State"), this);
  auto* stateLayout = new QVBoxLayout(stateBox);
  counters_ = new QLabel(stateBox);
  counters_->setObjectName(QStringLiteral("slamCounters"));
  counters_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  counters_->setWordWrap(true);
  stateLayout->addWidget(counters_);
  poseCells_ = new QLabel(stateBox);
  poseCells_->setFixedSize(kPoseCellPx, kPoseCellPx);
  poseCells_->setToolTip(tr("Pose cell activity summed over heading (x right, y up; wraps on both axes)."));
  auto* pcTitle = new QLabel(tr("Pose cells (x-y, summed over \u03b8)"), stateBox);
  pcTitle->setWordWrap(true);
  stateLayout->addWidget(pcTitle);
  stateLayout->addWidget(poseCells_);
  stateLayout->addStretch();
  stateBox->setFixedWidth(kPoseCellPx + 30);
  auto* charts = new QHBoxLayout;
  charts->addWidget(templates_, 1);
  charts->addWidget(experiences_, 1);
  charts->addWidget(stateBox);
  auto* right = new QVBoxLayout;
  right->addWidget(status_);
  right->addWidget(map_, 3);
  right->addLayout(charts, 2);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(scroll);
  layout->addLayout(right, 1);

  refresh_ = new QTimer(this);
  refresh_->setSingleShot(true);
  refresh_->setInterval(100);
  connect(refresh_, &QTimer::timeout, this, &SlamPage::refreshNow);
  connect(model_, &models::SlamModel::updated, this, &SlamPage::scheduleRefresh);
  connect(model_, &models::SlamModel::stateChanged, this, &SlamPage::updateButtons);
  connect(model_, &models::SlamModel::stateChanged, this, &SlamPage::refreshNow);
  connect(model_, &models::SlamModel::errorOccurred, this, [this](const QString& m) { setStatus(m, true); });
  connect(start_, &QPushButton::clicked, this, [this] {
    if (model_->paramsPending() || model_->finished()) model_->reset();
    model_->start();
  });
  connect(pause_, &QPushButton::clicked, model_, &models::SlamModel::pause);
  connect(step_, &QPushButton::clicked, model_, &models::SlamModel::step);
  connect(reset_, &QPushButton::clicked, model_, &models::SlamModel::reset);
  connect(export_, &QPushButton::clicked, this, &SlamPage::onExport);
  connect(speed_, &QComboBox::currentIndexChanged, this, &SlamPage::applySpeed);
  connect(params_, &SlamParamsPanel::paramsEdited, this, [this](const RatSlamParams& p) {
    QString error;
    if (!model_->setParams(p, &error)) setStatus(tr("Parameters not accepted: %1").arg(error), true);
    pending_->setVisible(model_->paramsPending());
  });
  connect(source_, &QComboBox::activated, this, &SlamPage::onSourceActivated);
  connect(odometry_, &QComboBox::activated, this, &SlamPage::onOdometryActivated);
  if (project_) connect(project_, &models::ProjectModel::siteChanged, this, &SlamPage::buildSources);
  if (project_) connect(project_, &models::ProjectModel::projectChanged, this, &SlamPage::buildSources);

  buildSources();
  useRobot();
}

void SlamPage::buildSources() {
  const int kind = source_->currentData(kKindRole).toInt();
  const int robotRun = source_->currentData(kIndexRole).toInt();
  source_->clear();
  source_->addItem(tr("Demo robot: 4 laps of the house"), Robot);
  source_->setItemData(0, -1, kIndexRole);
  const std::vector<RobotRunOptions> paper = paper_robot_runs();
  for (std::size_t i = 0; i < paper.size(); ++i) {
    source_->addItem(tr("Demo robot, paper %1").arg(QString::fromStdString(paper[i].name)), Robot);
    source_->setItemData(source_->count() - 1, int(i), kIndexRole);
  }
  if (const SiteData* site = project_ ? project_->currentSite() : nullptr)
    for (std::size_t i = 0; i < site->walks.size(); ++i) {
      source_->addItem(tr("Walk: %1").arg(QString::fromStdString(site->walks[i].name)), SiteWalk);
      source_->setItemData(source_->count() - 1, int(i), kIndexRole);
    }
  source_->addItem(tr("Walk CSV file\u2026"), WalkFile);
  source_->addItem(tr("Live sensor (unavailable)"), Live);
  source_->setItemData(source_->count() - 1, models::SlamModel::liveSourceUnavailableReason(sources_), Qt::ToolTipRole);
  if (kind == Robot) source_->setCurrentIndex(std::max(0, robotRun + 1));
}

void SlamPage::onSourceActivated(int index) {
  const int kind = source_->itemData(index, kKindRole).toInt();
  if (kind == Robot) {
    useRobot(source_->itemData(index, kIndexRole).toInt());
  } else if (kind == SiteWalk) {
    const int w = source_->itemData(index, kIndexRole).toInt();
    useSiteWalk(w, OdometrySource(odometry_->currentData().toInt()));
  } else if (kind == WalkFile) {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open walk CSV"), walkFile_, tr("Walk CSV (*.csv)"));
    if (!path.isEmpty()) useWalkFile(path);
  } else {
    setStatus(models::SlamModel::liveSourceUnavailableReason(sources_), true);
  }
}

void SlamPage::onOdometryActivated() {
  const auto src = OdometrySource(odometry_->currentData().toInt());
  const int kind = source_->currentData(kKindRole).toInt();
  if (kind == SiteWalk) useSiteWalk(source_->currentData(kIndexRole).toInt(), src);
  else if (kind == WalkFile && !walkFile_.isEmpty()) useWalkFile(walkFile_, src);
}

bool SlamPage::useRobot(int run) {
  const std::vector<RobotRunOptions> paper = paper_robot_runs();
  const bool isPaper = run >= 0 && run < int(paper.size());
  const RobotRunOptions options = isPaper ? paper[std::size_t(run)] : RobotRunOptions{};
  model_->setInput(models::robotRunInput(make_robot_run(DemoField{}, options)));
  source_->setCurrentIndex(isPaper ? run + 1 : 0);
  odometry_->setEnabled(false);
  const QString what = isPaper ? QString::fromStdString(options.name) : tr("4 laps through the house");
  setStatus(tr("Demo robot: %1 at 0.5 m/s, 5 Hz; wheel odometry with noise and a gyro that "
               "over-reads turns by 5 %. Ground truth known.").arg(what));
  applySpeed();
  refreshNow();
  return true;
}

bool SlamPage::useSiteWalk(int index, OdometrySource source) {
  const SiteData* site = project_ ? project_->currentSite() : nullptr;
  if (!site || index < 0 || std::size_t(index) >= site->walks.size()) return false;
  QString error;
  auto in = models::walkInput(site->walks[std::size_t(index)], source, model_->params().odometry, {}, &error);
  if (!in) {
    setStatus(error, true);
    return false;
  }
  for (int i = 0; i < source_->count(); ++i)
    if (source_->itemData(i, kKindRole).toInt() == SiteWalk && source_->itemData(i, kIndexRole).toInt() == index)
      source_->setCurrentIndex(i);
  odometry_->setEnabled(true);
  odometry_->setCurrentIndex(odometry_->findData(int(source)));
  const QString note = QString::fromStdString(in->odometry.note);
  setStatus(tr("%1: %2 samples, odometry %3%4").arg(in->name).arg(in->size())
                .arg(QString::fromStdString(in->provenance.odometry_source), note.isEmpty() ? QString() : QStringLiteral(" (") + note + QLatin1Char(')')));
  model_->setInput(std::move(*in));
  applySpeed();
  return true;
}

bool SlamPage::useWalkFile(const QString& csvPath, std::optional<OdometrySource> source) {
  QString error;
  OdometrySource used = OdometrySource::TruthNoise;
  auto in = models::walkFileInput(csvPath, source, model_->params().odometry, &error, &used);
  if (!in) {
    setStatus(error, true);
    return false;
  }
  walkFile_ = csvPath;
  for (int i = 0; i < source_->count(); ++i)
    if (source_->itemData(i, kKindRole).toInt() == WalkFile) {
      source_->setItemText(i, tr("Walk CSV: %1 (choose again to open another)").arg(QFileInfo(csvPath).fileName()));
      source_->setCurrentIndex(i);
    }
  odometry_->setEnabled(true);
  odometry_->setCurrentIndex(odometry_->findData(int(used)));
  const QString note = QString::fromStdString(in->odometry.note);
  setStatus(tr("%1: %2 samples, odometry %3%4").arg(in->name).arg(in->size())
                .arg(QString::fromStdString(in->provenance.odometry_source), note.isEmpty() ? QString() : QStringLiteral(" (") + note + QLatin1Char(')')));
  model_->setInput(std::move(*in));
  applySpeed();
  return true;
}

bool SlamPage::exportTo(const QString& dir) {
  QString error;
  if (!model_->exportRun(dir, &error)) {
    setStatus(error, true);
    return false;
  }
  setStatus(tr("Exported the run (map, trajectories, matches, parameters, summary) to %1").arg(dir));
  return true;
}

void SlamPage::onExport() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export RatSLAM run to folder"));
  if (!dir.isEmpty()) exportTo(dir);
}

// Real time is the input's own sample rate.
void SlamPage::applySpeed() {
  const auto& t = model_->input().t;
  const double rate = t.size() > 1 && t.back() > t.front() ? double(t.size() - 1) / (t.back() - t.front()) : 5.0;
  model_->setStepsPerSecond(speed_->currentData().toDouble() * rate);
}

void SlamPage::scheduleRefresh() {
  if (!refresh_->isActive()) refresh_->start();
}

void SlamPage::updateButtons() {
  const bool has = model_->hasInput(), run = model_->running();
  start_->setEnabled(has && !run);
  start_->setText(model_->finished() ? tr("Restart") : tr("Start"));
  pause_->setEnabled(run);
  step_->setEnabled(has && !run && !model_->finished());
  export_->setEnabled(model_->position() > 0 && !run);
  pending_->setVisible(model_->paramsPending());
}

void SlamPage::refreshNow() {
  refresh_->stop();
  const RatSlamReport r = model_->report();
  SlamMapData d;
  d.odometry = model_->odometryPath();
  d.ratslam = model_->ratslamPath();
  d.odometryTruth = model_->truthAlignedTo(d.odometry);
  d.ratslamTruth = model_->truthAlignedTo(d.ratslam);
  d.experiences = model_->experiencePositions();
  d.links = model_->linkLines();
  d.current = model_->currentExperience();
  if (r.has_truth) {
    d.ateOdometry = r.ate_odometry_m;
    d.ateRatslam = r.ate_ratslam_m;
  }
  map_->setData(std::move(d));
  const models::SlamMatchSeries m = model_->matchSeries();
  templates_->setSeries(m.templates, m.falseTemplates, r.has_truth);
  experiences_->setSeries(m.experiences, m.falseExperiences, r.has_truth);
  poseCells_->setPixmap(QPixmap::fromImage(model_->poseCellImage().scaled(kPoseCellPx, kPoseCellPx)));
  auto num = [](double v) { return std::isfinite(v) ? QLocale().toString(v, 'f', 2) : QStringLiteral("\u2013"); };
  QString text = tr("step %1 of %2\ntemplates %3\nexperiences %4\nlinks %5\nloop closures %6")
                     .arg(model_->position()).arg(model_->input().size())
                     .arg(r.templates).arg(r.experiences).arg(r.links).arg(r.loop_closures);
  if (r.has_truth)
    text += tr("\nfalse matches %1 %\nATE odometry %2 m\nATE RatSLAM %3 m")
                .arg(num(r.false_match_pct), num(r.ate_odometry_m), num(r.ate_ratslam_m));
  else
    text += tr("\nno ground truth:\nno trajectory error");
  if (r.fast_steps) text += tr("\n%1 steps moved > 1 cell").arg(r.fast_steps);
  counters_->setText(text);
  updateButtons();
}

void SlamPage::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

}  // namespace lodestone::app
