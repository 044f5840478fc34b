// CalibrationPage: layout, and the refresh that copies the wizard's state into the widgets.
#include "calibration_page.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include "calibration_indicators.h"
#include "calibration_projection_view.h"
#include "core_text.h"
#include "calibration_wizard.h"
#include "source_manager.h"

namespace lodestone::app {

using models::CalibrationWizard;
using Step = CalibrationWizard::Step;

namespace {
QString num(double v, int decimals = 2) { return QLocale().toString(v, 'f', decimals); }
}  // namespace

CalibrationPage::CalibrationPage(models::ProjectModel* project, models::SourceManager* sources, QWidget* parent)
    : QWidget(parent), wizard_(new CalibrationWizard(sources, project, this)) {
  setObjectName(QStringLiteral("calibrationPage"));
  auto* root = new QVBoxLayout(this);

  auto* stepRow = new QHBoxLayout;
  for (int i = 0; i < 5; ++i) {
    steps_[static_cast<std::size_t>(i)] = new QLabel(
        tr("%1. %2").arg(i + 1).arg(CalibrationWizard::stepName(static_cast<Step>(i))), this);
    steps_[static_cast<std::size_t>(i)]->setAlignment(Qt::AlignCenter);
    steps_[static_cast<std::size_t>(i)]->setMargin(4);
    stepRow->addWidget(steps_[static_cast<std::size_t>(i)], 1);
  }
  root->addLayout(stepRow);

  auto* body = new QHBoxLayout;
  auto* plots = new QGridLayout;
  for (std::size_t i = 0; i < 3; ++i) {
    projections_[i] = new CalibrationProjectionView(this);
    projections_[i]->setObjectName(QStringLiteral("projection%1").arg(i));
  }
  coverage_ = new CalibrationCoverageView(this);
  coverage_->setObjectName(QStringLiteral("coverageView"));
  plots->addWidget(projections_[0], 0, 0);
  plots->addWidget(projections_[1], 0, 1);
  plots->addWidget(projections_[2], 1, 0);
  plots->addWidget(coverage_, 1, 1);
  body->addLayout(plots, 3);

  auto* side = new QVBoxLayout;
  field_ = new QLabel(this);
  field_->setWordWrap(true);
  side->addWidget(field_);
  auto* metrics = new QGroupBox(tr("Quality"), this);
  auto* metricsLayout = new QVBoxLayout(metrics);
  lights_ = new CalibrationLightsView(metrics);
  metricsLayout->addWidget(lights_);
  side->addWidget(metrics);
  hint_ = new QLabel(this);
  hint_->setObjectName(QStringLiteral("calibrationHint"));
  hint_->setWordWrap(true);
  QFont hintFont = hint_->font();
  hintFont.setBold(true);
  hint_->setFont(hintFont);
  side->addWidget(hint_);
  auto* reviewBox = new QGroupBox(tr("Result"), this);
  auto* reviewLayout = new QVBoxLayout(reviewBox);
  review_ = new QLabel(reviewBox);
  review_->setObjectName(QStringLiteral("calibrationReview"));
  review_->setWordWrap(true);
  review_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  reviewLayout->addWidget(review_);
  headingOnly_ = new QCheckBox(tr("Use the soft-iron matrix for compass headings only"), reviewBox);
  headingOnly_->setToolTip(tr("Survey and localization data always get the hard-iron correction only: the "
                              "building's soft-iron distortions are what localization measures."));
  reviewLayout->addWidget(headingOnly_);
  side->addWidget(reviewBox);

  auto* buttons = new QGridLayout;
  start_ = button(tr("Start"), "calStart");
  rotate_ = button(tr("Rotate"), "calRotate");
  finish_ = button(tr("Review"), "calReview");
  back_ = button(tr("Back to rotating"), "calBack");
  save_ = button(tr("Save"), "calSave");
  send_ = button(tr("Send calibration"), "calSend");
  cancel_ = button(tr("Cancel"), "calCancel");
  buttons->addWidget(start_, 0, 0);
  buttons->addWidget(rotate_, 0, 1);
  buttons->addWidget(finish_, 1, 0);
  buttons->addWidget(back_, 1, 1);
  buttons->addWidget(save_, 2, 0);
  buttons->addWidget(send_, 2, 1);
  buttons->addWidget(cancel_, 3, 0, 1, 2);
  side->addLayout(buttons);
  device_ = new QLabel(this);
  device_->setWordWrap(true);
  side->addWidget(device_);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("calibrationError"));
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #b02020;"));
  side->addWidget(error_);
  side->addStretch(1);
  body->addLayout(side, 1);
  root->addLayout(body, 1);

  connect(start_, &QPushButton::clicked, wizard_, &CalibrationWizard::begin);
  connect(rotate_, &QPushButton::clicked, wizard_, &CalibrationWizard::startRotation);
  connect(finish_, &QPushButton::clicked, wizard_, &CalibrationWizard::finishRotation);
  connect(back_, &QPushButton::clicked, wizard_, &CalibrationWizard::backToRotation);
  connect(save_, &QPushButton::clicked, wizard_, &CalibrationWizard::save);
  connect(send_, &QPushButton::clicked, wizard_, &CalibrationWizard::sendToDevice);
  connect(cancel_, &QPushButton::clicked, wizard_, &CalibrationWizard::cancel);
  connect(headingOnly_, &QCheckBox::toggled, wizard_, &CalibrationWizard::setHeadingOnlySoftIron);
  refreshTimer_.setSingleShot(true);
  refreshTimer_.setInterval(50);
  connect(&refreshTimer_, &QTimer::timeout, this, &CalibrationPage::refresh);
  connect(wizard_, &CalibrationWizard::liveChanged, this, &CalibrationPage::scheduleRefresh);
  connect(wizard_, &CalibrationWizard::stepChanged, this, &CalibrationPage::refresh);
  connect(wizard_, &CalibrationWizard::resultChanged, this, &CalibrationPage::refresh);
  connect(wizard_, &CalibrationWizard::errorOccurred, error_, &QLabel::setText);
  connect(wizard_->uploader(), &models::CalibrationUploader::statusChanged, this, &CalibrationPage::refresh);
  if (sources) connect(sources, &models::SourceManager::sourceChanged, this, &CalibrationPage::refresh);
  refresh();
}

void CalibrationPage::scheduleRefresh() {
  if (!refreshTimer_.isActive()) refreshTimer_.start();
}

QPushButton* CalibrationPage::button(const QString& text, const char* name) {
  auto* b = new QPushButton(text, this);
  b->setObjectName(QString::fromLatin1(name));
  return b;
}

void CalibrationPage::refresh() {
  refreshTimer_.stop();
  const Step step = wizard_->step();
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const bool current = static_cast<int>(i) == static_cast<int>(step);
    const bool done = static_cast<int>(i) < static_cast<int>(step);
    steps_[i]->setStyleSheet(current ? QStringLiteral("background: #2d6cc0; color: white; font-weight: bold; border-radius: 3px;")
                             : done  ? QStringLiteral("color: #2d6cc0;")
                                     : QStringLiteral("color: gray;"));
  }
  const bool review = step == Step::Review || step == Step::Saved;
  const lodestone::RotationPlane planes[3] = {lodestone::RotationPlane::XY, lodestone::RotationPlane::XZ,
                                              lodestone::RotationPlane::YZ};
  for (std::size_t i = 0; i < 3; ++i) projections_[i]->setPlot(wizard_->projection(planes[i]), review);
  coverage_->setCoverage(wizard_->coverage());
  lights_->setLights(wizard_->lights(), review ? wizard_->result() && wizard_->result()->accepted : wizard_->accepted());
  models::SourceManager* sources = wizard_->sources();
  if (step != Step::Connect) field_->setText(wizard_->fieldMessage());
  else if (sources && sources->hasSource())
    field_->setText(tr("Sensor: %1 (%2)%3")
                        .arg(sources->sourceId(), sensors::SampleSource::stateName(sources->state()),
                             sources->isCalibrated() ? tr(", calibrated") : tr(", not calibrated")));
  else field_->setText(tr("No sensor connected."));
  field_->setStyleSheet(step != Step::Connect && !wizard_->liveFieldInRange() ? QStringLiteral("color: #b02020;")
                                                                               : QString());
  hint_->setText(wizard_->hint());
  if (step == Step::Connect) error_->clear();
  refreshReview();

  start_->setEnabled(step == Step::Connect || step == Step::Saved);
  rotate_->setEnabled(step == Step::LiveCheck);
  finish_->setEnabled(step == Step::Rotate && wizard_->liveFit().has_value());
  back_->setEnabled(step == Step::Review);
  save_->setEnabled(wizard_->canSave());
  send_->setEnabled(wizard_->canSendToDevice() &&
                    wizard_->uploader()->status() != models::CalibrationUploader::Status::Waiting);
  send_->setToolTip(wizard_->canSendToDevice() ? tr("Store this calibration in the device (MotionCal firmware)")
                                               : tr("Only MotionCal-firmware devices can store a calibration"));
  cancel_->setEnabled(step != Step::Connect);
  headingOnly_->setEnabled(step == Step::Review && wizard_->result() &&
                           lodestone::has_soft_iron(wizard_->result()->calibration.model));
  device_->setText(wizard_->uploader()->message());
}

void CalibrationPage::refreshReview() {
  const auto& r = wizard_->result();
  if (!r) {
    review_->setText(wizard_->step() == Step::Rotate && !wizard_->liveFitError().isEmpty()
                         ? tr("No fit yet: %1").arg(wizard_->liveFitError())
                         : tr("The fit appears here after rotating."));
    return;
  }
  const lodestone::Calibration& c = r->calibration;
  const auto comp = [&](int k) {
    return c.offset_known[static_cast<std::size_t>(k)] ? num(c.offset[k]) : tr("unknown (rotation axis)");
  };
  QString text =
      tr("<b>Model:</b> %1 (%2 samples)<br><i>%3</i><br>")
          .arg(QString::fromUtf8(lodestone::model_key(c.model).data()))
          .arg(r->samples)
          .arg(models::translated(r->reason_message).toHtmlEscaped());  // every calibrate() path sets it
  text += tr("<b>Offset (\u00b5T):</b> x' %1, y' %2, z' %3<br>").arg(comp(0), comp(1), comp(2));
  text += tr("<b>Field:</b> %1 \u00b5T<br>").arg(num(c.field_ut));
  text += tr("<b>Soft-iron matrix:</b><br><tt>");
  for (int i = 0; i < 3; ++i)
    text += QStringLiteral("%1 %2 %3<br>").arg(num(c.matrix(i, 0), 4), num(c.matrix(i, 1), 4), num(c.matrix(i, 2), 4));
  text += QStringLiteral("</tt>");
  text += tr("<b>Residuals:</b> RMS %1 \u00b5T (fit error %2 %)")
              .arg(num(r->quality.residual_rms_ut), num(r->quality.fit_error_pct));
  if (!r->circle) text += tr(", max %1 \u00b5T").arg(num(r->fit.max_residual_ut));
  if (!r->accepted) text += tr("<br><b>Not acceptable:</b> %1").arg(wizard_->shortfalls().join(tr("; ")).toHtmlEscaped());
  if (wizard_->step() == Step::Saved) text += tr("<br><b>Saved</b> to the project and this sensor's settings.");
  review_->setText(text);
}

}  // namespace lodestone::app
