// FloorPlanPage: wires the controls to HeatmapModel, the models to FloorPlanView and ColorLegend,
// and a table selection to the view's highlight.
#include "floor_plan_page.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

#include "color_legend.h"
#include "component_names.h"
#include "fingerprint_table_model.h"
#include "floor_plan_model.h"
#include "floor_plan_view.h"
#include "heatmap_model.h"
#include "project_model.h"

namespace lodestone::app {

using models::HeatmapModel;

FloorPlanPage::FloorPlanPage(models::ProjectModel* project, QWidget* parent)
    : QWidget(parent),
      project_(project),
      plan_(new models::FloorPlanModel(project, this)),
      heatmap_(new HeatmapModel(project, this)),
      fingerprints_(new models::FingerprintTableModel(project, this)),
      sorted_(new QSortFilterProxyModel(this)) {
  setObjectName(QStringLiteral("floorPlanPage"));
  view_ = new FloorPlanView(plan_, heatmap_, this);
  legend_ = new ColorLegend(this);
  legend_->setObjectName(QStringLiteral("colorLegend"));

  sorted_->setSourceModel(fingerprints_);
  sorted_->setSortRole(models::FingerprintTableModel::RawValueRole);
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("fingerprintTable"));
  table_->setModel(sorted_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(-1, Qt::AscendingOrder);  // survey order until the user sorts
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  // The sensor-frame components are a right-click away on the header; F and its spread show.
  using FT = models::FingerprintTableModel;
  for (int c : {FT::Xs, FT::Ys, FT::Zs, FT::Hs}) table_->setColumnHidden(c, true);
  table_->horizontalHeader()->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(table_->horizontalHeader(), &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    QMenu menu(this);
    for (int c = 0; c < fingerprints_->columnCount(); ++c) {
      QAction* a = menu.addAction(fingerprints_->headerData(c, Qt::Horizontal).toString());
      a->setCheckable(true);
      a->setChecked(!table_->isColumnHidden(c));
      connect(a, &QAction::toggled, table_, [this, c](bool on) { table_->setColumnHidden(c, !on); });
    }
    menu.exec(table_->horizontalHeader()->mapToGlobal(pos));
  });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &FloorPlanPage::selectFingerprint);

  // Wide enough for the visible columns without a horizontal scroll bar; the plan takes the rest.
  table_->resizeColumnsToContents();
  connect(fingerprints_, &QAbstractItemModel::modelReset, table_, &QTableView::resizeColumnsToContents);
  int tableWidth = 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width();
  for (int c = 0; c < fingerprints_->columnCount(); ++c)
    if (!table_->isColumnHidden(c)) tableWidth += table_->columnWidth(c);
  table_->setMinimumWidth(tableWidth);

  readout_ = new QLabel(tr("Move the mouse over the plan to read the field; drag to pan, wheel to zoom."), this);
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* canvas = new QWidget(this);
  auto* canvasLayout = new QHBoxLayout(canvas);
  canvasLayout->setContentsMargins(0, 0, 0, 0);
  canvasLayout->addWidget(view_, 1);
  canvasLayout->addWidget(legend_);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(canvas);
  split->addWidget(table_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildControls());
  layout->addWidget(split, 1);
  layout->addWidget(readout_);

  connect(heatmap_, &HeatmapModel::changed, this, &FloorPlanPage::syncFromModel);
  connect(project_, &models::ProjectModel::siteChanged, this, &FloorPlanPage::updateComponentList);
  connect(view_, &FloorPlanView::hovered, this, &FloorPlanPage::showHover);
  updateComponentList();
  syncFromModel();
}

QWidget* FloorPlanPage::buildControls() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);

  component_ = new QComboBox(bar);
  component_->setObjectName(QStringLiteral("componentSelector"));
  for (lodestone::Component c : models::displayComponents()) {
    component_->addItem(models::componentLabel(c), static_cast<int>(c));
    component_->setItemData(component_->count() - 1, models::componentDescription(c), Qt::ToolTipRole);
  }
  connect(component_, &QComboBox::currentIndexChanged, this, [this](int i) {
    heatmap_->setComponent(static_cast<lodestone::Component>(component_->itemData(i).toInt()));
  });

  mode_ = new QComboBox(bar);
  mode_->setObjectName(QStringLiteral("modeSelector"));
  mode_->addItem(tr("Cells"), QVariant::fromValue(HeatmapModel::Mode::Cells));
  mode_->addItem(tr("Interpolated (IDW)"), QVariant::fromValue(HeatmapModel::Mode::Interpolated));
  mode_->setToolTip(tr("Cells: each fingerprint fills its grid cell (paper, Figure 7).\n"
                       "Interpolated: inverse-distance weighting, never extrapolated past 2 m."));
  connect(mode_, &QComboBox::currentIndexChanged, this,
          [this](int i) { heatmap_->setMode(mode_->itemData(i).value<HeatmapModel::Mode>()); });

  autoRange_ = new QCheckBox(tr("Auto range"), bar);
  autoRange_->setToolTip(tr("Off: a fixed colour scale, to compare sites or surveys"));
  auto makeSpin = [bar] {
    auto* s = new QDoubleSpinBox(bar);
    s->setRange(-200.0, 200.0);
    s->setDecimals(1);
    s->setSingleStep(0.5);
    s->setSuffix(QStringLiteral(" ") + models::fieldUnit());
    s->setKeyboardTracking(false);
    return s;
  };
  min_ = makeSpin();
  max_ = makeSpin();
  auto applyRange = [this] { heatmap_->setFixedRange(min_->value(), max_->value()); };
  connect(autoRange_, &QCheckBox::toggled, this, [this, applyRange](bool on) {
    if (on)
      heatmap_->setAutoRange(true);
    else
      applyRange();
  });
  connect(min_, &QDoubleSpinBox::valueChanged, this, applyRange);
  connect(max_, &QDoubleSpinBox::valueChanged, this, applyRange);

  reversed_ = new QCheckBox(tr("Reverse colours"), bar);
  connect(reversed_, &QCheckBox::toggled, heatmap_, &HeatmapModel::setReversed);
  auto* fit = new QPushButton(tr("Fit"), bar);
  fit->setToolTip(tr("Show the whole site (or double-click the plan)"));
  connect(fit, &QPushButton::clicked, view_, &FloorPlanView::fitSite);

  row->addWidget(new QLabel(tr("Component:"), bar));
  row->addWidget(component_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Map:"), bar));
  row->addWidget(mode_);
  row->addSpacing(12);
  row->addWidget(autoRange_);
  row->addWidget(min_);
  row->addWidget(new QLabel(QStringLiteral("\u2013"), bar));
  row->addWidget(max_);
  row->addSpacing(12);
  row->addWidget(reversed_);
  row->addStretch(1);
  row->addWidget(fit);
  return bar;
}

void FloorPlanPage::syncFromModel() {
  {
    const QSignalBlocker b0(component_), b1(autoRange_), b2(min_), b3(max_), b4(reversed_), b5(mode_);
    component_->setCurrentIndex(component_->findData(static_cast<int>(heatmap_->component())));
    mode_->setCurrentIndex(mode_->findData(QVariant::fromValue(heatmap_->mode())));
    autoRange_->setChecked(heatmap_->autoRange());
    min_->setEnabled(!heatmap_->autoRange());
    max_->setEnabled(!heatmap_->autoRange());
    min_->setValue(heatmap_->rangeMin());
    max_->setValue(heatmap_->rangeMax());
    reversed_->setChecked(heatmap_->reversed());
  }
  legend_->setTitle(heatmap_->title());
  legend_->setRange(heatmap_->rangeMin(), heatmap_->rangeMax());
  QList<QColor> ramp;
  constexpr int kSteps = 64;
  for (int i = 0; i < kSteps; ++i) ramp << heatmap_->rampColor(static_cast<double>(i) / (kSteps - 1));
  legend_->setRamp(ramp);
  legend_->setMessage(heatmap_->hasData() ? QString() : heatmap_->errorString());
}

void FloorPlanPage::updateComponentList() {
  // Z and H need gravity; a site surveyed without an accelerometer cannot show them.
  auto* items = qobject_cast<QStandardItemModel*>(component_->model());
  for (int i = 0; i < component_->count(); ++i) {
    const auto c = static_cast<lodestone::Component>(component_->itemData(i).toInt());
    if (items) items->item(i)->setEnabled(heatmap_->componentAvailable(c));
  }
}

void FloorPlanPage::showHover(const QPointF& site) {
  const double v = heatmap_->valueAt(site);
  QString text = tr("x %1 m, y %2 m").arg(site.x(), 0, 'f', 2).arg(site.y(), 0, 'f', 2);
  if (std::isfinite(v))
    text += tr(" \u2014 %1 = %2 %3")
                .arg(models::componentLabel(heatmap_->component()))
                .arg(v, 0, 'f', 1)
                .arg(models::fieldUnit());
  readout_->setText(text);
}

void FloorPlanPage::selectFingerprint() {
  const QModelIndex current = table_->currentIndex();
  if (!current.isValid()) {
    view_->setHighlight(std::nullopt);
    return;
  }
  view_->setHighlight(current.data(models::FingerprintTableModel::PositionRole).toPointF());
}

}  // namespace lodestone::app
