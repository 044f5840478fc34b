// SurveyPage: layout and wiring of the survey workflow; the logic lives in SurveyModel,
// SurveyWalkModel and ProjectModel (undo stack, file commits).
#include "survey_page.h"

#include <cmath>

#include <QAction>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>

#include "capture_session.h"
#include "color_legend.h"
#include "floor_plan_model.h"
#include "floor_plan_view.h"
#include "heatmap_model.h"
#include "project_model.h"
#include "simulated_source.h"
#include "source_manager.h"
#include "survey_cell_layer.h"
#include "survey_guidance_model.h"
#include "survey_model.h"
#include "survey_walk_model.h"

namespace lodestone::app {

using models::SurveyModel;

SurveyPage::SurveyPage(models::ProjectModel* project, models::SourceManager* sources, QWidget* parent)
    : QWidget(parent), project_(project), sources_(sources),
      plan_(new models::FloorPlanModel(project, this)),
      heatmap_(new models::HeatmapModel(project, this)),
      survey_(new SurveyModel(project, sources, this)),
      walks_(new models::SurveyWalkModel(project, sources, this)),
      guidance_(new models::SurveyGuidanceModel(project, this)) {
  setObjectName(QStringLiteral("surveyPage"));
  view_ = new FloorPlanView(plan_, heatmap_, this);
  view_->setObjectName(QStringLiteral("surveyView"));
  view_->setUnsurveyedSlashesVisible(false);
  layer_ = new SurveyCellLayer(survey_);
  view_->scene()->addItem(layer_);
  legend_ = new ColorLegend(this);
  legend_->setObjectName(QStringLiteral("surveyLegend"));

  auto* canvas = new QHBoxLayout;
  canvas->addWidget(view_, 1);
  canvas->addWidget(legend_);
  auto* left = new QVBoxLayout;
  left->addLayout(canvas, 1);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("surveyMessage"));
  message_->setWordWrap(true);
  left->addWidget(message_);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 1);
  layout->addWidget(buildPanel());

  connect(view_, &FloorPlanView::clicked, this, &SurveyPage::onClicked);
  connect(survey_, &SurveyModel::progressChanged, this, &SurveyPage::updateProgress);
  connect(survey_, &SurveyModel::selectionChanged, this, &SurveyPage::updateCell);
  connect(survey_, &QAbstractItemModel::dataChanged, this, &SurveyPage::updateCell);
  connect(survey_, &QAbstractItemModel::modelReset, this, &SurveyPage::updateCell);
  connect(survey_, &SurveyModel::message, this, &SurveyPage::showMessage);
  connect(walks_, &models::SurveyWalkModel::message, this, &SurveyPage::showMessage);
  connect(walks_, &models::SurveyWalkModel::changed, this, &SurveyPage::updateWalk);
  connect(project_, &models::ProjectModel::editFailed, this, &SurveyPage::showMessage);
  connect(project_, &models::ProjectModel::fileChanged, this, &SurveyPage::updateFile);
  connect(heatmap_, &models::HeatmapModel::changed, this, &SurveyPage::updateLegend);
  connect(guidance_, &models::SurveyGuidanceModel::changed, this, &SurveyPage::updateGuidance);
  connect(sources_, &models::SourceManager::stateChanged, this, &SurveyPage::updateSensor);
  connect(sources_, &models::SourceManager::sourceChanged, this, &SurveyPage::updateSensor);

  connect(survey_, &SurveyModel::captureStarted, this, [this](int, const QPointF&) {
    capture_->setRange(0, survey_->samplesPerCapture());
    capture_->setValue(0);
    holdStill_->setVisible(true);
    cancel_->setEnabled(true);
  });
  connect(survey_, &SurveyModel::captureProgress, this, [this](int got, int wanted) {
    capture_->setRange(0, wanted);
    capture_->setValue(got);
    const auto left = survey_->session()->secondsLeft();
    capture_->setFormat(left ? tr("%v / %m samples, %1 s left").arg(QLocale().toString(std::ceil(*left), 'f', 0))
                             : tr("%v / %m samples"));
  });
  auto captureEnded = [this] {
    holdStill_->setVisible(false);
    cancel_->setEnabled(false);
    capture_->setFormat(tr("%v / %m samples"));
  };
  connect(survey_, &SurveyModel::captureAbandoned, this, captureEnded);
  connect(survey_, &SurveyModel::captureFinished, this, [this, captureEnded](int row, bool stable, const QString& text) {
    captureEnded();
    warnedRow_ = stable ? -1 : row;
    warningText_->setText(text);
    warning_->setVisible(!stable);
  });

  updateSensor();
  updateProgress();
  updateCell();
  updateWalk();
  updateLegend();
  updateGuidance();
  updateFile();
}

QWidget* SurveyPage::buildPanel() {
  auto* panel = new QWidget;
  auto* v = new QVBoxLayout(panel);
  v->setContentsMargins(0, 0, 0, 0);

  auto* sensorBox = new QGroupBox(tr("Sensor"));
  auto* sv = new QVBoxLayout(sensorBox);
  sensor_ = new QLabel;
  sensor_->setObjectName(QStringLiteral("surveySensor"));
  sensor_->setWordWrap(true);
  sv->addWidget(sensor_);
  useSim_ = new QPushButton(tr("Use the simulated sensor"));
  useSim_->setObjectName(QStringLiteral("surveyUseSimulator"));
  useSim_->setToolTip(tr("A sensor without hardware in the demo building's field; it moves to each cell you capture."));
  connect(useSim_, &QPushButton::clicked, this, [this] {
    sources_->setSource(std::make_unique<sensors::SimulatedSource>());
    sources_->start();
  });
  sv->addWidget(useSim_);
  v->addWidget(sensorBox);

  v->addWidget(buildCaptureBox());

  auto* progressBox = new QGroupBox(tr("Survey progress"));
  auto* pv = new QVBoxLayout(progressBox);
  surveyBar_ = new QProgressBar;
  surveyBar_->setObjectName(QStringLiteral("surveyProgressBar"));
  surveyBar_->setTextVisible(false);
  progress_ = new QLabel;
  progress_->setObjectName(QStringLiteral("surveyProgress"));
  timeLeft_ = new QLabel;
  timeLeft_->setObjectName(QStringLiteral("surveyTimeLeft"));
  pv->addWidget(surveyBar_);
  pv->addWidget(progress_);
  pv->addWidget(timeLeft_);
  v->addWidget(progressBox);
  v->addWidget(buildGuidanceBox());

  warning_ = new QFrame;
  warning_->setObjectName(QStringLiteral("surveyWarning"));
  warning_->setStyleSheet(QStringLiteral("#surveyWarning { background: #fff1dc; border: 1px solid #e67e00; border-radius: 4px; }"));
  auto* wv = new QVBoxLayout(warning_);
  warningText_ = new QLabel;
  warningText_->setWordWrap(true);
  auto* wb = new QHBoxLayout;
  auto* again = new QPushButton(tr("Re-capture"));
  again->setObjectName(QStringLiteral("surveyWarningRecapture"));
  auto* keep = new QPushButton(tr("Keep"));
  wb->addStretch();
  wb->addWidget(keep);
  wb->addWidget(again);
  wv->addWidget(warningText_);
  wv->addLayout(wb);
  warning_->setVisible(false);
  connect(again, &QPushButton::clicked, this, [this] {
    warning_->setVisible(false);
    if (warnedRow_ >= 0) survey_->capture(warnedRow_);
  });
  connect(keep, &QPushButton::clicked, warning_, &QWidget::hide);
  v->addWidget(warning_);

  v->addWidget(buildCellBox());
  v->addWidget(buildWalkBox());

  // Undo and redo with short button labels (the command names go in the tooltips and, once
  // done, in the message line, so the surveyor sees what was taken back).
  auto* undoRow = new QHBoxLayout;
  QUndoStack* stack = project_->undoStack();
  struct Step {
    QString label, done, object;
    QKeySequence key;
    bool undo;
  };
  for (const Step& step : {Step{tr("Undo"), tr("Undone: %1"), QStringLiteral("surveyUndo"), QKeySequence::Undo, true},
                           Step{tr("Redo"), tr("Redone: %1"), QStringLiteral("surveyRedo"), QKeySequence::Redo, false}}) {
    auto* action = new QAction(step.label, this);
    action->setObjectName(step.object);
    action->setShortcut(step.key);
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(action);
    auto* button = new QPushButton(step.label);
    undoRow->addWidget(button);
    auto sync = [stack, action, button, undo = step.undo] {
      const bool can = undo ? stack->canUndo() : stack->canRedo();
      const QString what = undo ? stack->undoText() : stack->redoText();
      action->setEnabled(can);
      button->setEnabled(can);
      action->setText(what.isEmpty() ? button->text() : button->text() + QStringLiteral(" ") + what);
      button->setToolTip(what);
    };
    connect(stack, &QUndoStack::indexChanged, this, sync);
    connect(stack, &QUndoStack::cleanChanged, this, sync);
    sync();
    connect(button, &QPushButton::clicked, action, &QAction::trigger);
    connect(action, &QAction::triggered, this, [this, stack, done = step.done, undo = step.undo] {
      const QString what = undo ? stack->undoText() : stack->redoText();
      if (undo) stack->undo(); else stack->redo();
      if (!what.isEmpty()) showMessage(done.arg(what));
    });
  }
  v->addLayout(undoRow);

  file_ = new QLabel;
  file_->setObjectName(QStringLiteral("surveyFile"));
  file_->setWordWrap(true);
  v->addWidget(file_);
  v->addStretch();

  auto* scroll = new QScrollArea;
  scroll->setWidget(panel);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFixedWidth(panel->sizeHint().width() + 24);
  return scroll;
}

void SurveyPage::onClicked(const QPointF& site) {
  QString why;
  if (walks_->recording()) {
    if (!walks_->addWaypoint(site, &why)) showMessage(why);
    return;
  }
  if (survey_->capturing()) {
    showMessage(tr("A capture is running: wait for it or cancel it first."));
    return;
  }
  if (!survey_->clickAt(site, &why) && !why.isEmpty()) showMessage(why);
}

void SurveyPage::showMessage(const QString& text) { message_->setText(text); }

void SurveyPage::updateSensor() {
  using State = sensors::SampleSource::State;
  if (!sources_->hasSource()) {
    sensor_->setText(tr("No sensor. Connect one on the Sensor page, or use the simulated sensor."));
  } else {
    sensor_->setText(tr("%1: %2").arg(sources_->sourceId(), sensors::SampleSource::stateName(sources_->state())));
  }
  useSim_->setVisible(!sources_->hasSource() || sources_->state() != State::Streaming);
}

void SurveyPage::updateProgress() {
  const lodestone::SurveyProgress p = survey_->progress();
  surveyBar_->setRange(0, std::max(1, p.total));
  surveyBar_->setValue(p.done);
  progress_->setText(survey_->progressText());
  timeLeft_->setText(survey_->timeLeftText());
}

void SurveyPage::updateLegend() {
  legend_->setTitle(heatmap_->title());
  legend_->setRange(heatmap_->rangeMin(), heatmap_->rangeMax());
  QList<QColor> ramp;
  constexpr int kSteps = 64;
  for (int i = 0; i < kSteps; ++i) ramp << heatmap_->rampColor(static_cast<double>(i) / (kSteps - 1));
  legend_->setRamp(ramp);
  legend_->setMessage(heatmap_->hasData() ? QString() : tr("No captures yet"));
}

void SurveyPage::updateFile() {
  if (!project_->hasOpenFile()) {
    file_->setText(tr("Not yet on disk: the first capture creates an autosave file."));
  } else if (project_->isAutosave()) {
    file_->setText(tr("Every cell is saved as it completes, to the autosave file %1. Use File \u2192 Save As to name it.")
                       .arg(QFileInfo(project_->filePath()).fileName()));
  } else {
    file_->setText(tr("Every cell is saved to %1 as it completes.").arg(QFileInfo(project_->filePath()).fileName()));
  }
  file_->setToolTip(project_->filePath());
}

}  // namespace lodestone::app
