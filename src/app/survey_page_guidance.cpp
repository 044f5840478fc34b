// SurveyPage's "Map confidence" group: survey guidance from the Gaussian-process map (the logic is
// SurveyGuidanceModel's; this lays it out and draws the suggested cells on the plan).
#include <cmath>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "component_names.h"
#include "survey_cell_layer.h"
#include "survey_guidance_model.h"
#include "survey_page.h"

namespace lodestone::app {

QWidget* SurveyPage::buildGuidanceBox() {
  auto* box = new QGroupBox(tr("Map confidence"));
  box->setToolTip(tr("From the Gaussian-process map of F: the share of the walkable cells where the map's\n"
                     "predicted sd is at or below the target, and the cells that would help it most."));
  auto* v = new QVBoxLayout(box);
  confidenceBar_ = new QProgressBar;
  confidenceBar_->setObjectName(QStringLiteral("surveyConfidenceBar"));
  confidenceBar_->setRange(0, 100);
  confidenceBar_->setTextVisible(false);
  confidence_ = new QLabel;
  confidence_->setObjectName(QStringLiteral("surveyConfidence"));
  confidence_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  targetSd_ = new QDoubleSpinBox;
  targetSd_->setObjectName(QStringLiteral("surveyTargetSd"));
  targetSd_->setRange(0.1, 20.0);
  targetSd_->setDecimals(1);
  targetSd_->setSingleStep(0.1);
  targetSd_->setSuffix(QStringLiteral(" ") + models::fieldUnit());
  targetSd_->setValue(guidance_->targetSd());
  targetSd_->setKeyboardTracking(false);
  targetSd_->setToolTip(tr("How well the map must know the field (predicted sd) for a cell to count as known"));
  connect(targetSd_, &QDoubleSpinBox::valueChanged, guidance_, &models::SurveyGuidanceModel::setTargetSd);
  showNext_ = new QPushButton(tr("Show next cells"));
  showNext_->setObjectName(QStringLiteral("surveyShowNext"));
  showNext_->setCheckable(true);
  showNext_->setChecked(true);
  showNext_->setToolTip(tr("Ring the cells where a capture would reduce the map's uncertainty most,\n"
                           "numbered best first and at least 1 m apart; follow them or not"));
  connect(showNext_, &QPushButton::toggled, this, &SurveyPage::updateGuidance);
  row->addWidget(new QLabel(tr("Target sd:")));
  row->addWidget(targetSd_);
  row->addStretch(1);
  row->addWidget(showNext_);
  nextCells_ = new QLabel;
  nextCells_->setObjectName(QStringLiteral("surveyNextCells"));
  nextCells_->setWordWrap(true);
  v->addWidget(confidenceBar_);
  v->addWidget(confidence_);
  v->addLayout(row);
  v->addWidget(nextCells_);
  return box;
}

void SurveyPage::updateGuidance() {
  confidenceBar_->setValue(static_cast<int>(std::lround(guidance_->coveragePct())));
  confidence_->setText(guidance_->summary());
  const auto& next = guidance_->suggestions();
  QList<QPointF> marks;
  QStringList lines;
  const QLocale loc;
  for (int i = 0; i < next.size(); ++i) {
    marks << next[i].position;
    const QString where = tr("%1 (x %2, y %3 m)")
                              .arg(next[i].room.isEmpty() ? tr("cell") : next[i].room)
                              .arg(loc.toString(next[i].position.x(), 'f', 1))
                              .arg(loc.toString(next[i].position.y(), 'f', 1));
    lines << (std::isfinite(next[i].sdUt)
                  ? tr("%1. %2, sd %3 %4").arg(i + 1).arg(where, loc.toString(next[i].sdUt, 'f', 1), models::fieldUnit())
                  : tr("%1. %2").arg(i + 1).arg(where));
  }
  const bool show = showNext_->isChecked();
  nextCells_->setText(show && !lines.isEmpty() ? tr("Next cells to measure:\n%1").arg(lines.join(QLatin1Char('\n')))
                                               : QString());
  layer_->setSuggestions(show ? marks : QList<QPointF>{});
}

}  // namespace lodestone::app
