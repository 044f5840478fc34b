// FloorPlanPage: wires the controls to HeatmapModel, the models to FloorPlanView and ColorLegend,
// and a table selection to the view's highlight.
#include "floor_plan_page.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

#include "color_legend.h"
#include "component_names.h"
#include "fingerprint_table_model.h"
#include "floor_plan_model.h"
#include "floor_plan_tools.h"
#include "floor_plan_view.h"
#include "heatmap_export.h"
#include "heatmap_model.h"
#include "plan_editor.h"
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
  tools_ = new FloorPlanTools(project_, plan_, view_, this);
  layout->addWidget(tools_);
  layout->addWidget(buildControls());
  layout->addWidget(buildMapControls());
  layout->addWidget(split, 1);
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(view_, &QWidget::customContextMenuRequested, this, &FloorPlanPage::showViewMenu);
  layout->addWidget(readout_);

  connect(heatmap_, &HeatmapModel::changed, this, &FloorPlanPage::syncFromModel);
  connect(project_, &models::ProjectModel::siteChanged, this, &FloorPlanPage::updateComponentList);
  connect(project_, &models::ProjectModel::siteChanged, this, &FloorPlanPage::updateCompareList);
  connect(project_, &models::ProjectModel::projectChanged, this, &FloorPlanPage::updateCompareList);
  updateCompareList();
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
  // One list for the four maps; the last two are the same Gaussian-process map, its mean or its sd.
  mode_->addItem(tr("Cells"), 0);
  mode_->addItem(tr("Interpolated (IDW)"), 1);
  mode_->addItem(tr("Gaussian process"), 2);
  mode_->addItem(tr("Gaussian process: uncertainty (sd)"), 3);
  mode_->setToolTip(tr("Cells: each fingerprint fills its grid cell (paper, Figure 7).\n"
                       "Interpolated: inverse-distance weighting, never extrapolated past 2 m.\n"
                       "Gaussian process: the field predicted between the fingerprints, with its\n"
                       "uncertainty: the sd view shows where the map is weak and needs more cells."));
  connect(mode_, &QComboBox::currentIndexChanged, this, [this](int i) {
    const int code = mode_->itemData(i).toInt();
    heatmap_->setShowUncertainty(code == 3);
    heatmap_->setMode(code == 0   ? HeatmapModel::Mode::Cells
                      : code == 1 ? HeatmapModel::Mode::Interpolated
                                  : HeatmapModel::Mode::GaussianProcess);
  });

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
    const int code = heatmap_->mode() == HeatmapModel::Mode::Cells          ? 0
                     : heatmap_->mode() == HeatmapModel::Mode::Interpolated ? 1
                     : heatmap_->showUncertainty()                          ? 3
                                                                            : 2;
    mode_->setCurrentIndex(mode_->findData(code));
    autoRange_->setChecked(heatmap_->autoRange());
    min_->setEnabled(!heatmap_->autoRange() && !heatmap_->isUncertainty());
    max_->setEnabled(!heatmap_->autoRange() && !heatmap_->isUncertainty());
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
  // A difference map is always centred on 0; an sd map always runs from 0 to its largest sd.
  autoRange_->setEnabled(!heatmap_->isDifference() && !heatmap_->isUncertainty());
  const bool gpDifference = heatmap_->isDifference() && heatmap_->mode() == HeatmapModel::Mode::GaussianProcess;
  threshold_->setEnabled(heatmap_->isDifference() && !gpDifference);  // regions use |z|, not |delta|
  if (gpDifference && heatmap_->hasData())
    diffSummary_->setText(tr("%n changed region(s) circled: fingerprints the other survey's map does not explain "
                             "(|z| > %1)",
                             nullptr, static_cast<int>(heatmap_->changeRegions().size()))
                              .arg(QLocale().toString(HeatmapModel::kChangeZ, 'f', 0)));
  else if (heatmap_->isDifference())
    diffSummary_->setText(tr("%1 of %2 cells changed by more than %3 %4")
                              .arg(heatmap_->changedCells().size())
                              .arg(heatmap_->comparedCellCount())
                              .arg(QLocale().toString(heatmap_->changeThreshold(), 'f', 1))
                              .arg(models::fieldUnit()));
  else
    diffSummary_->clear();
}

QWidget* FloorPlanPage::buildMapControls() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  points_ = new QCheckBox(tr("Points"), bar);
  points_->setObjectName(QStringLiteral("showPoints"));
  points_->setToolTip(tr("Mark where each fingerprint was measured"));
  points_->setChecked(view_->pointsVisible());
  connect(points_, &QCheckBox::toggled, view_, &FloorPlanView::setPointsVisible);
  mapOpacity_ = new QSlider(Qt::Horizontal, bar);
  mapOpacity_->setObjectName(QStringLiteral("mapOpacity"));
  mapOpacity_->setRange(0, 100);
  mapOpacity_->setValue(75);
  mapOpacity_->setFixedWidth(90);
  mapOpacity_->setToolTip(tr("Opacity of the field map over the plan"));
  connect(mapOpacity_, &QSlider::valueChanged, this, [this](int v) { view_->setMapOpacity(v / 100.0); });

  compare_ = new QComboBox(bar);
  compare_->setObjectName(QStringLiteral("compareSelector"));
  compare_->setToolTip(tr("Show this survey minus another survey of the same site, per grid cell "
                          "(paper, Figures 9–10)"));
  connect(compare_, &QComboBox::currentIndexChanged, this,
          [this](int i) { heatmap_->setCompareSite(i < 0 ? -1 : compare_->itemData(i).toInt()); });
  threshold_ = new QDoubleSpinBox(bar);
  threshold_->setObjectName(QStringLiteral("changeThreshold"));
  threshold_->setRange(0.0, 100.0);
  threshold_->setDecimals(1);
  threshold_->setSingleStep(0.5);
  threshold_->setPrefix(QStringLiteral("|\u0394| > "));
  threshold_->setSuffix(QStringLiteral(" ") + models::fieldUnit());
  threshold_->setValue(heatmap_->changeThreshold());
  threshold_->setKeyboardTracking(false);
  threshold_->setToolTip(tr("Cells whose change exceeds this are outlined in red"));
  connect(threshold_, &QDoubleSpinBox::valueChanged, heatmap_, &HeatmapModel::setChangeThreshold);
  diffSummary_ = new QLabel(bar);
  diffSummary_->setObjectName(QStringLiteral("differenceSummary"));

  auto* exportButton = new QPushButton(tr("Export PNG\u2026"), bar);
  exportButton->setObjectName(QStringLiteral("exportPngButton"));
  exportButton->setToolTip(tr("Save the plan, the map, the legend and the scale bar as one image"));
  connect(exportButton, &QPushButton::clicked, this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Export heatmap"), QString(), tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) path += QStringLiteral(".png");
    QString error;
    if (!exportPng(path, &error)) QMessageBox::warning(this, tr("Cannot export the heatmap"), error);
  });

  row->addWidget(points_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Map opacity:"), bar));
  row->addWidget(mapOpacity_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Compare with:"), bar));
  row->addWidget(compare_);
  row->addWidget(threshold_);
  row->addWidget(diffSummary_);
  row->addStretch(1);
  row->addWidget(exportButton);
  return bar;
}

void FloorPlanPage::updateCompareList() {
  const QSignalBlocker block(compare_);
  compare_->clear();
  compare_->addItem(tr("\u2014 (field map)"), -1);
  const QStringList names = project_->siteNames();
  const QList<int> same = heatmap_->comparableSites();
  for (int i : same) compare_->addItem(names[i], i);
  // Only re-surveys of this floor: another site's frame starting at the same (0, 0) would give a
  // plausible-looking but meaningless difference map.
  compare_->setEnabled(!same.isEmpty());
  compare_->setToolTip(same.isEmpty() ? tr("No other site of this project surveys this floor (their rooms or "
                                           "surveyed cells overlap by less than half), so there is nothing to compare with.")
                                      : tr("Show this survey minus another survey of the same site, per grid cell "
                                           "(paper, Figures 9–10)"));
  const int at = compare_->findData(heatmap_->compareSite());
  compare_->setCurrentIndex(at < 0 ? 0 : at);
  if (at < 0) heatmap_->setCompareSite(-1);
}

void FloorPlanPage::showViewMenu(const QPoint& pos) {
  const QPointF site = FloorPlanView::toSite(view_->mapToScene(pos));
  QMenu menu(this);
  const auto& obstacles = plan_->obstacles();
  for (int i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].containsPoint(site, Qt::OddEvenFill))
      menu.addAction(tr("Remove this obstacle"), this, [this, i] { tools_->editor()->removeObstacle(i); });
  const auto& rooms = plan_->rooms();
  for (int i = 0; i < rooms.size(); ++i)
    if (rooms[i].outline.containsPoint(site, Qt::OddEvenFill))
      menu.addAction(tr("Remove room %1").arg(rooms[i].name), this, [this, i] { tools_->editor()->removeRoom(i); });
  if (menu.isEmpty()) return;
  menu.exec(view_->viewport()->mapToGlobal(pos));
}

QString FloorPlanPage::exportTitle() const {
  QString what = heatmap_->title();
  if (heatmap_->isDifference())
    what = tr("%1 minus %2").arg(what, project_->siteNames().value(heatmap_->compareSite()));
  const QString map = heatmap_->isDifference() && heatmap_->mode() == HeatmapModel::Mode::GaussianProcess
                          ? tr("difference of the Gaussian-process maps")
                      : heatmap_->isDifference()                             ? tr("difference per cell")
                      : heatmap_->mode() == HeatmapModel::Mode::Cells        ? tr("cell map")
                      : heatmap_->mode() == HeatmapModel::Mode::Interpolated ? tr("interpolated (IDW)")
                      : heatmap_->isUncertainty()                            ? tr("Gaussian-process uncertainty")
                                                                             : tr("Gaussian-process map");
  return tr("%1 \u2014 %2, %3").arg(project_->currentSiteName(), what, map);
}

QImage FloorPlanPage::exportImage() const { return renderHeatmapExport(view_, legend_, exportTitle()); }

bool FloorPlanPage::exportPng(const QString& path, QString* error) const {
  return saveHeatmapExport(exportImage(), path, error);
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
  QString text =
      tr("x %1 m, y %2 m").arg(QLocale().toString(site.x(), 'f', 2)).arg(QLocale().toString(site.y(), 'f', 2));
  if (std::isfinite(v) && heatmap_->isUncertainty())
    text += tr(" \u2014 sd of %1 = %2 %3")
                .arg(models::componentLabel(heatmap_->component()))
                .arg(QLocale().toString(v, 'f', 2))
                .arg(models::fieldUnit());
  else if (std::isfinite(v))
    text += tr(" \u2014 %1 = %2 %3")
                .arg(models::componentLabel(heatmap_->component()))
                .arg(QLocale().toString(v, 'f', 1))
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
