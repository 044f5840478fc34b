// LocalizePage: owns the sources and wires them, the settings and the view to LiveLocalizationModel;
// the page formats and forwards, the model computes.
#include "localize_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>

#include "color_legend.h"
#include "component_names.h"
#include "field/colormap.h"
#include "floor_plan_model.h"
#include "floor_plan_view.h"
#include "live_localization_model.h"
#include "localize_readout.h"
#include "posterior_layer.h"
#include "project_model.h"
#include "replay_source.h"
#include "simulated_source.h"
#include "source_manager.h"

namespace lodestone::app {

using models::LiveLocalizationModel;
using sensors::SampleSource;

namespace {
constexpr int kKindStride = 1000;  // combo data = kind * stride + walk index
constexpr double kWalkSpeed = 1.0;  // m/s, as the demo walks were recorded
}  // namespace

LocalizePage::LocalizePage(models::ProjectModel* project, models::SourceManager* sensors, QWidget* parent)
    : QWidget(parent),
      project_(project),
      plan_(new models::FloorPlanModel(project, this)),
      model_(new LiveLocalizationModel(project, this)),
      sim_(new sensors::SimulatedSource({}, this)),
      sensors_(sensors) {
  setObjectName(QStringLiteral("localizePage"));
  view_ = new FloorPlanView(plan_, nullptr, this);
  view_->setObjectName(QStringLiteral("localizeView"));
  layer_ = new PosteriorLayer(model_, view_, this);
  readout_ = new LocalizeReadout(model_, this);
  legend_ = new ColorLegend(this);
  legend_->setTitle(tr("log\u2081\u2080 posterior"));
  legend_->setRange(LiveLocalizationModel::posteriorLog10Min(), LiveLocalizationModel::posteriorLog10Max());
  QList<QColor> ramp;
  for (int i = 0; i < 64; ++i) {
    const lodestone::Rgba c = lodestone::viridis(i / 63.0);
    ramp << QColor(c.r, c.g, c.b);
  }
  legend_->setRamp(ramp);
  legend_->setToolTip(tr("Posterior probability of each cell, log scale; cells below 10\u207b\u00b9\u2070 are not drawn."));

  auto* canvas = new QWidget(this);
  auto* canvasLayout = new QHBoxLayout(canvas);
  canvasLayout->setContentsMargins(0, 0, 0, 0);
  canvasLayout->addWidget(view_, 1);
  canvasLayout->addWidget(legend_);
  auto* side = new QScrollArea(this);
  side->setWidget(readout_);
  side->setWidgetResizable(true);
  side->setFrameShape(QFrame::NoFrame);
  side->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Room for the panel and a vertical scroll bar, so a short window never hides a column.
  side->setMinimumWidth(readout_->sizeHint().width() + side->verticalScrollBar()->sizeHint().width() + 4);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(canvas);
  split->addWidget(side);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setChildrenCollapsible(false);

  reason_ = new QLabel(this);
  reason_->setObjectName(QStringLiteral("componentReason"));
  reason_->setWordWrap(true);
  // Said plainly because the page looks confident: one reading matches every place with that field.
  auto* ambiguity = new QLabel(tr("Each reading is located on its own (the paper's Algorithm 1). Many places share "
                                  "the same field, so on a moving device the estimate can sit between them; the "
                                  "ellipse shows how unsure it is. To follow a walk, use tracking "
                                  "(lodestone-cli track: a particle filter with the device's motion)."),
                               this);
  ambiguity->setObjectName(QStringLiteral("singleReadingNote"));
  ambiguity->setWordWrap(true);
  hint_ = new QLabel(this);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(LocalizeReadout::symbolLegend(this), 1);
  bottom->addWidget(hint_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildSourceBar());
  layout->addWidget(buildSettingsBar());
  layout->addWidget(reason_);
  layout->addWidget(ambiguity);
  layout->addWidget(split, 1);
  layout->addLayout(bottom);

  connect(model_, &LiveLocalizationModel::settingsChanged, this, &LocalizePage::syncSettings);
  connect(view_, &FloorPlanView::clicked, this, &LocalizePage::placeSimulator);
  connect(sim_, &SampleSource::stateChanged, this, &LocalizePage::updateState);
  connect(sim_, &sensors::SimulatedSource::pathFinished, this, [this] {
    if (walkPath_.empty()) return;
    sim_->setPath(walkPath_, kWalkSpeed);  // the demo keeps walking its tour, statistics and all
  });
  connect(project_, &models::ProjectModel::siteChanged, this, [this] {
    stop();
    updateSources();
  });
  if (sensors_) {
    connect(sensors_, &models::SourceManager::sourceChanged, this, [this] {
      if (selectedKind() == SourceKind::ActiveSensor) stop();  // the device it listened to is gone
      updateSensorEntry();
    });
    connect(sensors_, &models::SourceManager::stateChanged, this, &LocalizePage::updateState);
  }
  updateSources();
  syncSettings();
}

LocalizePage::~LocalizePage() {
  disconnect(sensorLink_);
  model_->setSource(nullptr);
}

bool LocalizePage::isSimulator() const {
  const SourceKind kind = selectedKind();
  return kind == SourceKind::SimulatorWalk || kind == SourceKind::SimulatorStand;
}

void LocalizePage::updateSensorEntry() {
  const int i = source_->findData(static_cast<int>(SourceKind::ActiveSensor) * kKindStride);
  if (i < 0) return;
  source_->setItemText(i, sensors_->hasSource() ? tr("Active sensor: %1").arg(sensors_->sourceId())
                                                : tr("Active sensor (connect one on the Sensor page)"));
}

LocalizePage::SourceKind LocalizePage::selectedKind() const {
  return static_cast<SourceKind>(source_->currentData().toInt() / kKindStride);
}

int LocalizePage::selectedWalk() const { return source_->currentData().toInt() % kKindStride; }

bool LocalizePage::selectSource(SourceKind kind, int walk) {
  const int i = source_->findData(static_cast<int>(kind) * kKindStride + (kind == SourceKind::SimulatorStand ? 0 : walk));
  if (i < 0) return false;
  source_->setCurrentIndex(i);
  return true;
}

bool LocalizePage::running() const {
  if (selectedKind() == SourceKind::ActiveSensor && !sensorLink_) return false;
  return active_ && active_->state() == SampleSource::State::Streaming;
}

void LocalizePage::updateSources() {
  const QSignalBlocker block(source_);
  source_->clear();
  const lodestone::SiteData* sd = project_->currentSite();
  const int walks = sd ? static_cast<int>(sd->walks.size()) : 0;
  auto name = [sd](int w) { return QString::fromStdString(sd->walks[static_cast<size_t>(w)].name); };
  const int walk = static_cast<int>(SourceKind::SimulatorWalk) * kKindStride;
  const int replay = static_cast<int>(SourceKind::Replay) * kKindStride;
  for (int w = 0; w < walks; ++w)
    if (!sd->walks[static_cast<size_t>(w)].waypoints.empty())
      source_->addItem(tr("Simulator walking \u201c%1\u201d at 1 m/s").arg(name(w)), walk + w);
  source_->addItem(tr("Simulator standing at a clicked point"), static_cast<int>(SourceKind::SimulatorStand) * kKindStride);
  for (int w = 0; w < walks; ++w) source_->addItem(tr("Replay of \u201c%1\u201d").arg(name(w)), replay + w);
  if (sensors_) {
    source_->addItem(QString(), static_cast<int>(SourceKind::ActiveSensor) * kKindStride);
    updateSensorEntry();
  }
  // The standing simulator starts in the middle of the surveyed area until the user clicks.
  const QRectF b = plan_->bounds();
  standAt_ = b.isEmpty() ? QPointF(0, 0) : b.center();
  source_->setCurrentIndex(0);
  sourceSelected();
}

void LocalizePage::sourceSelected() {
  const SourceKind kind = selectedKind();
  const bool sim = isSimulator();
  speed_->setEnabled(kind == SourceKind::Replay);
  rate_->setEnabled(sim);
  // The simulator never turns the device, so it can truthfully declare its orientation; a replayed
  // walk faced where it went, and a real device is the user's call.
  {
    const QSignalBlocker block(orientation_);
    orientation_->setChecked(sim);
  }
  declareOrientation(sim);  // re-words the declaration even when the box did not change
  hint_->setText(kind == SourceKind::SimulatorStand ? tr("Click the plan to place the simulated device.")
                                                    : tr("Drag to pan, wheel to zoom, double-click to fit."));
  updateState();
}

void LocalizePage::syncSettings() {
  reason_->setText(tr("<b>Comparing %1.</b> %2").arg(model_->activeLabel().toHtmlEscaped(),
                                                      model_->componentReason().toHtmlEscaped()));
  const QSignalBlocker b0(sigma_), b1(room_), b2(components_), b3(method_);
  method_->setCurrentIndex(method_->findData(static_cast<int>(model_->method())));
  sigma_->setValue(model_->sigma());
  components_->setCurrentIndex(components_->findData(QVariant::fromValue(model_->choice())));
  QStringList rooms{tr("Any room")};
  rooms << model_->roomNames();
  QStringList shown;
  for (int i = 0; i < room_->count(); ++i) shown << room_->itemText(i);
  if (shown != rooms) {
    room_->clear();
    room_->addItems(rooms);
  }
  room_->setCurrentIndex(model_->room() + 1);
}

void LocalizePage::start() {
  stop();
  const lodestone::SiteData* sd = project_->currentSite();
  const SourceKind kind = selectedKind();
  const auto walk = static_cast<size_t>(selectedWalk());
  if (kind == SourceKind::ActiveSensor) {
    if (!sensors_ || !sensors_->hasSource()) {
      state_->setText(tr("No sensor is connected: connect one on the Sensor page first."));
      return;
    }
    // The model takes SourceManager's samples, which carry the sensor's calibration; it borrows no
    // source, so no ground truth is claimed for a real device.
    model_->setSource(nullptr);
    model_->reset();
    sensorLink_ = connect(sensors_, &models::SourceManager::sampleReceived, model_,
                          &LiveLocalizationModel::processSample);
    active_ = sensors_->source();
    if (sensors_->state() != SampleSource::State::Streaming) sensors_->start();
    updateState();
    return;
  }
  SampleSource* src = sim_;
  if (kind == SourceKind::Replay) {
    if (!sd || walk >= sd->walks.size()) return;
    if (replay_) {
      if (model_->source() == replay_) model_->setSource(nullptr);
      replay_->deleteLater();
    }
    replay_ = new sensors::ReplaySource(sd->walks[walk], this);
    replay_->setSpeed(speed_->currentData().toDouble());
    connect(replay_, &SampleSource::stateChanged, this, &LocalizePage::updateState);
    src = replay_;
  } else {
    sim_->setRate(rate_->currentData().toDouble());
    walkPath_.clear();
    if (kind == SourceKind::SimulatorWalk && sd && walk < sd->walks.size()) {
      for (const auto& wp : sd->walks[walk].waypoints) walkPath_.push_back(wp.position);
      sim_->setPath(walkPath_, kWalkSpeed);
    } else {
      sim_->setPosition({standAt_.x(), standAt_.y()});
    }
  }
  const bool again = model_->source() == src;
  model_->setSource(src);
  if (again) model_->reset();
  active_ = src;
  src->start();
  updateState();
}

void LocalizePage::declareOrientation(bool fixed) {
  const bool sim = isSimulator();
  model_->setOrientationFixed(fixed, sim ? tr("the simulator holds the device level at a fixed heading, facing +y "
                                              "as in the survey")
                                         : tr("you declared the device held level facing +y, as in the survey"));
}

void LocalizePage::stop() {
  if (sensorLink_) {
    disconnect(sensorLink_);  // stops localizing; the shared sensor keeps streaming for other pages
    sensorLink_ = {};
    active_ = nullptr;
  } else if (active_) {
    active_->stop();
  }
  updateState();
}

void LocalizePage::placeSimulator(const QPointF& site) {
  standAt_ = site;
  if (selectedKind() != SourceKind::SimulatorStand) return;
  if (running() && active_ == sim_ && !sim_->walking())
    sim_->setPosition({site.x(), site.y()});  // keeps the statistics: the same device moved
  else
    start();
}

void LocalizePage::updateState() {
  const bool on = running();
  stop_->setEnabled(on);
  start_->setText(on ? tr("Restart") : tr("Start"));
  if (!active_) {
    state_->setText(tr("Stopped"));
    return;
  }
  const QString id = active_->id();
  switch (active_->state()) {
    case SampleSource::State::Streaming: state_->setText(tr("Streaming from %1").arg(id)); break;
    case SampleSource::State::Connecting: state_->setText(tr("Connecting to %1\u2026").arg(id)); break;
    case SampleSource::State::Error: state_->setText(tr("%1 failed").arg(id)); break;
    case SampleSource::State::Disconnected:
      state_->setText(active_ == replay_ && replay_->emitted() >= replay_->walk().samples.size()
                          ? tr("Replay finished (%1)").arg(id)
                          : tr("Stopped (%1)").arg(id));
      break;
  }
}

bool LocalizePage::isDemoProject() const {
  // The built-in demo is the project without a file whose name core/sim gives it.
  return project_->filePath().isEmpty() && project_->projectName() == QStringLiteral("Lodestone demo") &&
         project_->currentSiteName() == QStringLiteral("House");
}

void LocalizePage::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (!autoStart_ || autoStarted_ || !isDemoProject()) return;
  autoStarted_ = true;
  if (selectSource(SourceKind::SimulatorWalk, 0)) start();
}

}  // namespace lodestone::app
