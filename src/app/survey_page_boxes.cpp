// SurveyPage's side-panel groups: capture settings and progress, the selected cell, walk mode.
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "capture_session.h"
#include "project_model.h"
#include "survey_cell_layer.h"
#include "survey_model.h"
#include "survey_page.h"
#include "survey_walk_model.h"

namespace lodestone::app {

using models::SurveyModel;

QWidget* SurveyPage::buildCaptureBox() {
  auto* box = new QGroupBox(tr("Capture"));
  auto* v = new QVBoxLayout(box);
  auto* form = new QFormLayout;
  samples_ = new QSpinBox;
  samples_->setObjectName(QStringLiteral("surveySamples"));
  samples_->setRange(10, 100000);
  samples_->setValue(survey_->samplesPerCapture());
  samples_->setSuffix(tr(" samples"));
  samples_->setToolTip(tr("Samples averaged per cell (the paper uses 200)."));
  connect(samples_, &QSpinBox::valueChanged, survey_, &SurveyModel::setSamplesPerCapture);
  form->addRow(tr("Per cell:"), samples_);
  threshold_ = new QDoubleSpinBox;
  threshold_->setObjectName(QStringLiteral("surveyThreshold"));
  threshold_->setRange(0.1, 50.0);
  threshold_->setDecimals(1);
  threshold_->setSingleStep(0.1);
  threshold_->setValue(survey_->stabilityThreshold());
  threshold_->setSuffix(tr(" \u00b5T"));
  threshold_->setToolTip(tr("A capture whose standard deviation exceeds this on any component is flagged as unstable."));
  connect(threshold_, &QDoubleSpinBox::valueChanged, survey_, &SurveyModel::setStabilityThreshold);
  form->addRow(tr("Stability limit (sd):"), threshold_);
  v->addLayout(form);
  capture_ = new QProgressBar;
  capture_->setObjectName(QStringLiteral("surveyCaptureProgress"));
  capture_->setRange(0, survey_->samplesPerCapture());
  capture_->setValue(0);
  capture_->setFormat(tr("%v / %m samples"));
  v->addWidget(capture_);
  holdStill_ = new QLabel(tr("Hold the sensor still"));
  holdStill_->setObjectName(QStringLiteral("surveyHoldStill"));
  holdStill_->setAlignment(Qt::AlignCenter);
  holdStill_->setStyleSheet(QStringLiteral("QLabel { background: #ffd700; color: black; font-weight: bold; padding: 6px; "
                                           "border-radius: 4px; }"));
  holdStill_->setVisible(false);
  v->addWidget(holdStill_);
  cancel_ = new QPushButton(tr("Cancel capture"));
  cancel_->setEnabled(false);
  connect(cancel_, &QPushButton::clicked, survey_, &SurveyModel::cancelCapture);
  v->addWidget(cancel_);
  auto* hint = new QLabel(tr("Click an empty cell on the plan to capture it; click a captured one to select it."));
  hint->setWordWrap(true);
  v->addWidget(hint);
  return box;
}

QWidget* SurveyPage::buildCellBox() {
  auto* box = new QGroupBox(tr("Selected cell"));
  auto* v = new QVBoxLayout(box);
  cellInfo_ = new QLabel;
  cellInfo_->setObjectName(QStringLiteral("surveyCellInfo"));
  cellInfo_->setWordWrap(true);
  cellInfo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(cellInfo_);
  note_ = new QLineEdit;
  note_->setObjectName(QStringLiteral("surveyNote"));
  note_->setPlaceholderText(tr("Note for this cell (e.g. \u201cnext to the radiator\u201d)"));
  connect(note_, &QLineEdit::editingFinished, this, [this] { survey_->setNote(survey_->selectedRow(), note_->text()); });
  v->addWidget(note_);
  auto* buttons = new QHBoxLayout;
  recapture_ = new QPushButton(tr("Re-capture"));
  recapture_->setObjectName(QStringLiteral("surveyRecapture"));
  delete_ = new QPushButton(tr("Delete"));
  delete_->setObjectName(QStringLiteral("surveyDelete"));
  buttons->addWidget(recapture_);
  buttons->addWidget(delete_);
  v->addLayout(buttons);
  connect(recapture_, &QPushButton::clicked, this, [this] {
    QString why;
    if (!survey_->capture(survey_->selectedRow(), &why) && !why.isEmpty()) showMessage(why);
  });
  connect(delete_, &QPushButton::clicked, this, [this] { survey_->deleteCell(survey_->selectedRow()); });
  return box;
}

void SurveyPage::updateCell() {
  const int row = survey_->selectedRow();
  const auto state = survey_->stateOf(row);
  const bool has = row >= 0 && (state == SurveyModel::CellState::Done || state == SurveyModel::CellState::Warned);
  recapture_->setEnabled(row >= 0 && !survey_->capturing());
  recapture_->setText(has ? tr("Re-capture") : tr("Capture"));
  delete_->setEnabled(has && !survey_->capturing());
  note_->setEnabled(has);
  if (row < 0) {
    cellInfo_->setText(tr("No cell selected."));
    note_->clear();
    return;
  }
  const QModelIndex i = survey_->index(row);
  const QPointF c = survey_->centreOf(row);
  QString text = tr("Cell at (%1, %2) m").arg(QLocale().toString(c.x(), 'f', 2)).arg(QLocale().toString(c.y(), 'f', 2));
  const auto* site = project_->currentSite();
  const int k = site ? project_->fingerprintRow(project_->currentSiteIndex(),
                                               survey_->data(i, SurveyModel::FingerprintIdRole).toLongLong())
                     : -1;
  if (k >= 0) {
    const lodestone::Fingerprint& fp = site->fingerprints[static_cast<size_t>(k)];
    using lodestone::Component;
    text += tr("\nF %1 \u00b5T (sd %2)\nX' %3, Y' %4, Z' %5 \u00b5T\n%6 samples, largest sd %7 \u00b5T%8\n%9, %10")
                .arg(QLocale().toString(lodestone::value(fp.mean, Component::F), 'f', 2))
                .arg(QLocale().toString(lodestone::value(fp.stddev, Component::F), 'f', 2))
                .arg(QLocale().toString(lodestone::value(fp.mean, Component::Xs), 'f', 1))
                .arg(QLocale().toString(lodestone::value(fp.mean, Component::Ys), 'f', 1))
                .arg(QLocale().toString(lodestone::value(fp.mean, Component::Zs), 'f', 1))
                .arg(fp.sample_count)
                .arg(QLocale().toString(survey_->data(i, SurveyModel::WorstSdRole).toDouble(), 'f', 2))
                .arg(state == SurveyModel::CellState::Warned ? tr(" \u2014 unstable") : QString())
                .arg(QString::fromStdString(fp.sensor_id))
                .arg(QDateTime::fromSecsSinceEpoch(static_cast<qint64>(fp.timestamp))
                         .toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")));
    if (!note_->hasFocus()) note_->setText(QString::fromStdString(fp.note));
  } else {
    text += state == SurveyModel::CellState::Capturing ? tr("\nCapturing\u2026") : tr("\nNot captured yet.");
    note_->clear();
  }
  cellInfo_->setText(text);
}

QWidget* SurveyPage::buildWalkBox() {
  auto* box = new QGroupBox(tr("Walk mode"));
  auto* v = new QVBoxLayout(box);
  walkInfo_ = new QLabel;
  walkInfo_->setObjectName(QStringLiteral("surveyWalkInfo"));
  walkInfo_->setWordWrap(true);
  v->addWidget(walkInfo_);
  auto* row = new QHBoxLayout;
  walkStart_ = new QPushButton(tr("Start walk"));
  walkStart_->setObjectName(QStringLiteral("surveyWalkStart"));
  walkFinish_ = new QPushButton(tr("Finish"));
  walkFinish_->setObjectName(QStringLiteral("surveyWalkFinish"));
  walkCancel_ = new QPushButton(tr("Cancel"));
  row->addWidget(walkStart_);
  row->addWidget(walkFinish_);
  row->addWidget(walkCancel_);
  v->addLayout(row);
  bin_ = new QPushButton(tr("Bin walks into cells"));
  bin_->setObjectName(QStringLiteral("surveyBinWalks"));
  bin_->setToolTip(tr("Average the walks' samples per grid cell into fingerprints for the cells not captured yet."));
  v->addWidget(bin_);
  connect(walkStart_, &QPushButton::clicked, this, [this] {
    QString why;
    if (!walks_->start(&why)) showMessage(why);
  });
  connect(walkFinish_, &QPushButton::clicked, this, [this] {
    QString why;
    if (!walks_->finish(&why) && !why.isEmpty()) showMessage(why);
  });
  connect(walkCancel_, &QPushButton::clicked, walks_, &models::SurveyWalkModel::cancel);
  connect(bin_, &QPushButton::clicked, this, [this] { walks_->binWalks(); });
  return box;
}

void SurveyPage::updateWalk() {
  const bool rec = walks_->recording();
  walkStart_->setEnabled(!rec);
  walkFinish_->setEnabled(rec);
  walkCancel_->setEnabled(rec);
  bin_->setEnabled(!rec && walks_->storedWalkCount() > 0);
  if (rec) {
    walkInfo_->setText(tr("Recording: %1 samples, %2 waypoints. Click the plan where you are as you pass landmarks.")
                           .arg(walks_->sampleCount())
                           .arg(walks_->waypointCount()));
  } else {
    walkInfo_->setText(tr("%n walk(s) stored for this site.", nullptr, walks_->storedWalkCount()));
  }
  QList<QPointF> points;
  for (const auto& w : walks_->current().waypoints) points << QPointF(w.position.x, w.position.y);
  if (points.size() != layerWaypoints_) {
    layerWaypoints_ = static_cast<int>(points.size());
    layer_->setWalk(points);
  }
}

}  // namespace lodestone::app
