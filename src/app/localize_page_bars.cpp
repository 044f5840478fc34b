// LocalizePage's two control rows (source, settings), apart from the page's logic so each file stays
// readable; they only forward to the page and to LiveLocalizationModel.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "component_names.h"
#include "floor_plan_view.h"
#include "live_localization_model.h"
#include "localize_page.h"

namespace lodestone::app {

using models::LiveLocalizationModel;

QWidget* LocalizePage::buildSourceBar() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  source_ = new QComboBox(bar);
  source_->setObjectName(QStringLiteral("sourceSelector"));
  source_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  source_->setToolTip(tr("The simulator reads the demo house's synthetic field; a replay plays a recorded walk "
                         "of this site back with its ground truth."));
  connect(source_, &QComboBox::currentIndexChanged, this, &LocalizePage::sourceSelected);
  speed_ = new QComboBox(bar);
  speed_->addItem(tr("1\u00d7"), 1.0);
  speed_->addItem(tr("4\u00d7"), 4.0);
  rate_ = new QComboBox(bar);
  for (int hz : {10, 50, 200}) rate_->addItem(tr("%1 Hz").arg(hz), static_cast<double>(hz));
  rate_->setToolTip(tr("Sample rate of the simulated magnetometer"));
  start_ = new QPushButton(tr("Start"), bar);
  start_->setObjectName(QStringLiteral("startButton"));
  stop_ = new QPushButton(tr("Stop"), bar);
  stop_->setObjectName(QStringLiteral("stopButton"));
  connect(start_, &QPushButton::clicked, this, &LocalizePage::start);
  connect(stop_, &QPushButton::clicked, this, &LocalizePage::stop);
  state_ = new QLabel(bar);
  state_->setObjectName(QStringLiteral("sourceState"));
  auto* fit = new QPushButton(tr("Fit"), bar);
  fit->setToolTip(tr("Show the whole site (or double-click the plan)"));
  connect(fit, &QPushButton::clicked, view_, &FloorPlanView::fitSite);
  row->addWidget(new QLabel(tr("Source:"), bar));
  row->addWidget(source_);
  row->addWidget(new QLabel(tr("Speed:"), bar));
  row->addWidget(speed_);
  row->addWidget(new QLabel(tr("Rate:"), bar));
  row->addWidget(rate_);
  row->addSpacing(8);
  row->addWidget(start_);
  row->addWidget(stop_);
  row->addSpacing(8);
  row->addWidget(state_, 1);
  row->addWidget(fit);
  return bar;
}

QWidget* LocalizePage::buildSettingsBar() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  components_ = new QComboBox(bar);
  components_->setObjectName(QStringLiteral("componentChoice"));
  components_->addItem(tr("Automatic"), QVariant::fromValue(LiveLocalizationModel::Choice::Automatic));
  components_->addItem(tr("F"), QVariant::fromValue(LiveLocalizationModel::Choice::F));
  components_->addItem(tr("H, Z"), QVariant::fromValue(LiveLocalizationModel::Choice::HZ));
  components_->addItem(tr("X', Y', Z'"), QVariant::fromValue(LiveLocalizationModel::Choice::XYZ));
  connect(components_, &QComboBox::currentIndexChanged, this, [this](int i) {
    model_->setChoice(components_->itemData(i).value<LiveLocalizationModel::Choice>());
  });
  sigma_ = new QDoubleSpinBox(bar);
  sigma_->setRange(0.1, 20.0);
  sigma_->setDecimals(1);
  sigma_->setSingleStep(0.1);
  sigma_->setSuffix(QStringLiteral(" ") + models::fieldUnit());
  sigma_->setKeyboardTracking(false);
  sigma_->setToolTip(tr("Standard deviation of the measurement model (paper, Sec. III-A: 2 \u00b5T)"));
  connect(sigma_, &QDoubleSpinBox::valueChanged, model_, &LiveLocalizationModel::setSigma);
  room_ = new QComboBox(bar);
  room_->setObjectName(QStringLiteral("roomChoice"));
  room_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  room_->setToolTip(tr("Restrict the estimate to one room when it is known (paper, Table X)"));
  connect(room_, &QComboBox::currentIndexChanged, this, [this](int i) { model_->setRoom(i - 1); });
  orientation_ = new QCheckBox(tr("Orientation fixed as surveyed"), bar);
  orientation_->setToolTip(tr("The device is held level facing +y, as during the survey, so X', Y', Z' "
                              "can be compared directly."));
  connect(orientation_, &QCheckBox::toggled, this, &LocalizePage::declareOrientation);
  method_ = new QComboBox(bar);
  method_->setObjectName(QStringLiteral("estimateMethod"));
  method_->addItem(tr("Weighted mean"), static_cast<int>(lodestone::EstimateMethod::WeightedMean));
  method_->addItem(tr("Best cell"), static_cast<int>(lodestone::EstimateMethod::Map));
  method_->addItem(tr("Mean of %1 best").arg(model_->k()), static_cast<int>(lodestone::EstimateMethod::KBest));
  method_->setToolTip(tr("Weighted mean of all cells (paper, equation (8)); the most probable cell; or the "
                         "weighted mean of the best cells. An ambiguous posterior pulls the weighted mean "
                         "towards the middle of the site."));
  connect(method_, &QComboBox::currentIndexChanged, this, [this](int i) {
    model_->setMethod(static_cast<lodestone::EstimateMethod>(method_->itemData(i).toInt()));
  });
  row->addWidget(new QLabel(tr("Components:"), bar));
  row->addWidget(components_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Estimate:"), bar));
  row->addWidget(method_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("\u03c3:"), bar));
  row->addWidget(sigma_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Room:"), bar));
  row->addWidget(room_);
  row->addSpacing(12);
  row->addWidget(orientation_);
  row->addStretch(1);
  return bar;
}

}  // namespace lodestone::app
