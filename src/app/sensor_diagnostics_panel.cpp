// SensorDiagnosticsPanel: static and interference test tabs.
#include "sensor_diagnostics_panel.h"

#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QTabWidget>
#include <QVBoxLayout>

#include "component_names.h"
#include "diagnostics_interference_model.h"
#include "diagnostics_static_test_model.h"

namespace lodestone::app {

using models::DiagnosticsInterferenceModel;
using models::DiagnosticsStaticTestModel;
namespace diag = lodestone::diagnostics;

namespace {
const QString kJsonFilter = QObject::tr("Static test (*.json);;All files (*)");

QTableView* makeTable(QAbstractItemModel* model, const QString& name, QWidget* parent) {
  auto* t = new QTableView(parent);
  t->setObjectName(name);
  t->setModel(model);
  t->verticalHeader()->hide();
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  return t;
}
}  // namespace

SensorDiagnosticsPanel::SensorDiagnosticsPanel(DiagnosticsStaticTestModel* staticTest,
                                               DiagnosticsInterferenceModel* interference, QWidget* parent)
    : QWidget(parent), static_(staticTest), interference_(interference) {
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("diagnosticsTabs"));
  tabs_->addTab(buildStaticTab(), tr("Static test"));
  tabs_->addTab(buildInterferenceTab(), tr("Interference test"));
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("diagnosticsMessage"));
  message_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_, 1);
  layout->addWidget(message_);

  connect(static_, &DiagnosticsStaticTestModel::progressChanged, this, &SensorDiagnosticsPanel::updateStatic);
  connect(static_, &DiagnosticsStaticTestModel::referenceChanged, this, &SensorDiagnosticsPanel::updateStatic);
  connect(static_, &DiagnosticsStaticTestModel::finished, this, [this] {
    showMessage(tr("Static test done: %1 samples.").arg(static_->done()), false);
    updateStatic();
  });
  connect(static_, &DiagnosticsStaticTestModel::failed, this, [this](const QString& why) {
    showMessage(why, true);
    updateStatic();
  });
  connect(interference_, &DiagnosticsInterferenceModel::updated, this, &SensorDiagnosticsPanel::updateInterference);
  connect(interference_, &DiagnosticsInterferenceModel::failed, this, [this](const QString& why) { showMessage(why, true); });
  updateStatic();
  updateInterference();
}

QWidget* SensorDiagnosticsPanel::buildStaticTab() {
  auto* w = new QWidget(this);
  samples_ = new QSpinBox(w);
  samples_->setObjectName(QStringLiteral("staticSamples"));
  samples_->setRange(2, 1000000);
  samples_->setValue(200);  // the paper's Table V: 200 samples
  samples_->setSuffix(tr(" samples"));
  label_ = new QLineEdit(w);
  label_->setObjectName(QStringLiteral("staticLabel"));
  label_->setPlaceholderText(tr("what is tested, e.g. “desk, no hand contact”"));
  staticStart_ = new QPushButton(tr("Start"), w);
  staticStart_->setObjectName(QStringLiteral("staticStart"));
  staticCancel_ = new QPushButton(tr("Cancel"), w);
  progress_ = new QProgressBar(w);
  progress_->setObjectName(QStringLiteral("staticProgress"));
  progress_->setFormat(tr("%v / %m samples"));
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("N:"), w));
  row->addWidget(samples_);
  row->addWidget(label_, 1);
  row->addWidget(staticStart_);
  row->addWidget(staticCancel_);
  staticTable_ = makeTable(static_, QStringLiteral("staticTable"), w);
  staticTable_->setToolTip(tr("Hold the sensor still, away from metal and electronics, during the test."));
  reference_ = new QLabel(w);
  reference_->setObjectName(QStringLiteral("staticReference"));
  reference_->setWordWrap(true);
  useAsRef_ = new QPushButton(tr("Use as reference"), w);
  useAsRef_->setToolTip(tr("Compare the next run with this one (Table V: reference \u00f7 run \u00d7 100 %)."));
  loadRef_ = new QPushButton(tr("Load reference\u2026"), w);
  clearRef_ = new QPushButton(tr("Clear reference"), w);
  save_ = new QPushButton(tr("Save result\u2026"), w);
  save_->setObjectName(QStringLiteral("staticSave"));
  auto* refRow = new QHBoxLayout;
  refRow->addWidget(useAsRef_);
  refRow->addWidget(loadRef_);
  refRow->addWidget(clearRef_);
  refRow->addStretch(1);
  refRow->addWidget(save_);
  auto* layout = new QVBoxLayout(w);
  layout->addLayout(row);
  layout->addWidget(progress_);
  layout->addWidget(staticTable_, 1);
  layout->addWidget(reference_);
  layout->addLayout(refRow);

  connect(staticStart_, &QPushButton::clicked, this, &SensorDiagnosticsPanel::startStaticTest);
  connect(staticCancel_, &QPushButton::clicked, static_, &DiagnosticsStaticTestModel::cancel);
  connect(useAsRef_, &QPushButton::clicked, this, [this] {
    if (static_->useResultAsReference()) showMessage(tr("This run is now the reference; run the test again to compare."), false);
  });
  connect(clearRef_, &QPushButton::clicked, static_, &DiagnosticsStaticTestModel::clearReference);
  connect(loadRef_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load a static test"), QString(), kJsonFilter);
    if (!path.isEmpty()) loadStaticReference(path);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save the static test"), QStringLiteral("static-test.json"), kJsonFilter);
    if (path.isEmpty()) return;
    if (!path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) path += QStringLiteral(".json");
    saveStaticResult(path);
  });
  return w;
}

QWidget* SensorDiagnosticsPanel::buildInterferenceTab() {
  auto* w = new QWidget(this);
  const diag::InterferenceParams defaults;
  const QString unit = QStringLiteral(" ") + models::fieldUnit();
  baseline_ = new QSpinBox(w);
  baseline_->setRange(2, 100000);
  baseline_->setValue(static_cast<int>(defaults.baseline_samples));
  baseline_->setSuffix(tr(" samples"));
  threshold_ = new QDoubleSpinBox(w);
  threshold_->setObjectName(QStringLiteral("interferenceThreshold"));
  threshold_->setRange(0.1, 100.0);
  threshold_->setDecimals(1);
  threshold_->setValue(defaults.threshold_ut);
  threshold_->setSuffix(unit);
  hysteresis_ = new QDoubleSpinBox(w);
  hysteresis_->setRange(0.0, 50.0);
  hysteresis_->setDecimals(1);
  hysteresis_->setValue(defaults.hysteresis_ut);
  hysteresis_->setSuffix(unit);
  hysteresis_->setToolTip(tr("An event ends when the deviation falls below threshold \u2212 hysteresis."));
  measure_ = new QComboBox(w);
  measure_->addItem(tr("vector |B \u2212 B\u2080|"), static_cast<int>(diag::InterferenceMeasure::Vector));
  measure_->addItem(tr("total intensity |F \u2212 F\u2080|"), static_cast<int>(diag::InterferenceMeasure::Total));
  auto* form = new QFormLayout;
  form->addRow(tr("Baseline"), baseline_);
  form->addRow(tr("Threshold"), threshold_);
  form->addRow(tr("Hysteresis"), hysteresis_);
  form->addRow(tr("Deviation of"), measure_);
  intStart_ = new QPushButton(tr("Take baseline and watch"), w);
  intStart_->setObjectName(QStringLiteral("interferenceStart"));
  intStop_ = new QPushButton(tr("Stop"), w);
  intSave_ = new QPushButton(tr("Save report\u2026"), w);
  phase_ = new QLabel(w);
  phase_->setObjectName(QStringLiteral("interferencePhase"));
  QFont big = phase_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.3);
  phase_->setFont(big);
  deviation_ = new QLabel(w);
  deviation_->setObjectName(QStringLiteral("interferenceDeviation"));
  auto* left = new QVBoxLayout;
  left->addLayout(form);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(intStart_);
  buttons->addWidget(intStop_);
  left->addLayout(buttons);
  left->addWidget(phase_);
  left->addWidget(deviation_);
  left->addStretch(1);

  events_ = makeTable(interference_, QStringLiteral("interferenceEvents"), w);
  speed_ = new QDoubleSpinBox(w);
  speed_->setRange(0.0, 1000.0);
  speed_->setDecimals(2);
  speed_->setSuffix(tr(" cm/s"));
  speed_->setToolTip(tr("Table VI: the object's approach speed, for the range at which it started to interfere."));
  contact_ = new QDoubleSpinBox(w);
  contact_->setRange(0.0, 100000.0);
  contact_->setDecimals(1);
  contact_->setSuffix(tr(" s"));
  contact_->setToolTip(tr("When the object reached the sensor, in seconds after the baseline."));
  range_ = new QLabel(w);
  range_->setObjectName(QStringLiteral("interferenceRange"));
  auto* rangeRow = new QHBoxLayout;
  rangeRow->addWidget(new QLabel(tr("Approach"), w));
  rangeRow->addWidget(speed_);
  rangeRow->addWidget(new QLabel(tr("contact at"), w));
  rangeRow->addWidget(contact_);
  rangeRow->addWidget(range_, 1);
  rangeRow->addWidget(intSave_);
  auto* right = new QVBoxLayout;
  right->addWidget(events_, 1);
  right->addLayout(rangeRow);
  auto* layout = new QHBoxLayout(w);
  layout->addLayout(left);
  layout->addLayout(right, 1);

  connect(intStart_, &QPushButton::clicked, this, &SensorDiagnosticsPanel::startInterferenceTest);
  connect(intStop_, &QPushButton::clicked, interference_, &DiagnosticsInterferenceModel::stop);
  connect(speed_, &QDoubleSpinBox::valueChanged, this, &SensorDiagnosticsPanel::updateRange);
  connect(contact_, &QDoubleSpinBox::valueChanged, this, &SensorDiagnosticsPanel::updateRange);
  connect(intSave_, &QPushButton::clicked, this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save the interference report"),
                                                QStringLiteral("interference-test.json"), kJsonFilter);
    if (path.isEmpty()) return;
    QString error;
    if (interference_->saveReport(path, &error)) showMessage(tr("Saved %1.").arg(path), false);
    else showMessage(error, true);
  });
  return w;
}

void SensorDiagnosticsPanel::setStaticSamples(int n) { samples_->setValue(n); }

bool SensorDiagnosticsPanel::startStaticTest() {
  QString error;
  if (!static_->start(samples_->value(), label_->text().trimmed(), &error)) {
    showMessage(error, true);
    return false;
  }
  progress_->setRange(0, samples_->value());
  showMessage(tr("Static test running: keep the sensor still."), false);
  updateStatic();
  return true;
}

bool SensorDiagnosticsPanel::saveStaticResult(const QString& path) {
  QString error;
  if (!static_->saveResult(path, &error)) {
    showMessage(tr("Cannot save the static test: %1").arg(error), true);
    return false;
  }
  showMessage(tr("Saved the static test to %1.").arg(path), false);
  return true;
}

bool SensorDiagnosticsPanel::loadStaticReference(const QString& path) {
  QString error;
  if (!static_->loadReference(path, &error)) {
    showMessage(tr("Cannot load the static test: %1").arg(error), true);
    return false;
  }
  showMessage(tr("Reference loaded: %1.").arg(static_->referenceName()), false);
  return true;
}

bool SensorDiagnosticsPanel::startInterferenceTest() {
  diag::InterferenceParams p;
  p.baseline_samples = static_cast<size_t>(baseline_->value());
  p.threshold_ut = threshold_->value();
  p.hysteresis_ut = hysteresis_->value();
  p.measure = static_cast<diag::InterferenceMeasure>(measure_->currentData().toInt());
  QString error;
  if (!interference_->start(p, &error)) {
    showMessage(error, true);
    return false;
  }
  showMessage(tr("Taking the baseline: keep objects away from the sensor."), false);
  return true;
}

QString SensorDiagnosticsPanel::message() const { return message_->text(); }

void SensorDiagnosticsPanel::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b03020; font-weight: bold") : QString());
}

void SensorDiagnosticsPanel::updateStatic() {
  const bool running = static_->running();
  staticStart_->setText(running ? tr("Restart") : tr("Start"));
  staticCancel_->setEnabled(running);
  progress_->setRange(0, std::max(1, static_->target()));
  progress_->setValue(static_->hasResult() ? static_->done() : 0);
  const bool done = static_->hasResult() && !running && static_->result().samples > 0;
  useAsRef_->setEnabled(done);
  save_->setEnabled(done);
  clearRef_->setEnabled(static_->hasReference());
  const bool ref = static_->hasReference();
  for (int c : {DiagnosticsStaticTestModel::RefMeanCol, DiagnosticsStaticTestModel::RefSdCol,
                DiagnosticsStaticTestModel::MeanRatioCol, DiagnosticsStaticTestModel::SdRatioCol,
                DiagnosticsStaticTestModel::ShiftCol})
    staticTable_->setColumnHidden(c, !ref);
  reference_->setText(ref ? tr("Reference: %1 (%2 samples). \u0394 columns as the paper's Table V: reference \u00f7 "
                               "this run \u00d7 100 %.")
                                .arg(static_->referenceName())
                                .arg(static_->reference()->samples)
                          : tr("No reference: use a run or load a saved one to compare two runs or two sensors."));
}

void SensorDiagnosticsPanel::updateInterference() {
  const auto* r = interference_->report();
  intStop_->setEnabled(interference_->running());
  intSave_->setEnabled(r != nullptr);
  if (!r) {
    phase_->setText(tr("Not running"));
    deviation_->setText(tr("Take a baseline with the sensor still, then bring the object closer."));
    updateRange();
    return;
  }
  const QString u = models::fieldUnit();
  switch (r->phase) {
    case diag::InterferencePhase::Baseline:
      phase_->setText(tr("Baseline %1 %").arg(qRound(interference_->baselineProgress() * 100.0)));
      phase_->setStyleSheet(QString());
      deviation_->setText(tr("Keep objects away from the sensor."));
      break;
    case diag::InterferencePhase::Clear:
      phase_->setText(interference_->running() ? tr("Clear") : tr("Stopped (clear)"));
      phase_->setStyleSheet(QStringLiteral("color: #00795a"));
      break;
    case diag::InterferencePhase::Interfered:
      phase_->setText(interference_->running() ? tr("Interference") : tr("Stopped (interference)"));
      phase_->setStyleSheet(QStringLiteral("color: #b03020"));
      break;
  }
  if (r->phase != diag::InterferencePhase::Baseline)
    deviation_->setText(tr("Deviation %1 %2 (max %3 %2); baseline F %4 \u00b1 %5 %2")
                            .arg(QLocale().toString(r->deviation_ut, 'f', 2))
                            .arg(u)
                            .arg(QLocale().toString(r->max_deviation_ut, 'f', 2))
                            .arg(QLocale().toString(r->baseline[lodestone::Component::F].mean_ut, 'f', 2))
                            .arg(QLocale().toString(r->baseline[lodestone::Component::F].sd_ut, 'f', 2)));
  updateRange();
}

void SensorDiagnosticsPanel::updateRange() {
  const double cm = interference_->rangeCm(speed_->value(), contact_->value());
  range_->setText(std::isfinite(cm) ? tr("range \u2248 %1 cm").arg(QLocale().toString(cm, 'f', 1))
                                    : tr("range: needs an event, a speed and a contact time"));
}

}  // namespace lodestone::app
