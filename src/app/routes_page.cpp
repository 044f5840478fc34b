// RoutesPage: controls -> RouteModel; its results -> map overlay, Table XI view and Figure 15 chart.
#include "routes_page.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPainterPath>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableView>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QVBoxLayout>

#include "component_names.h"
#include "floor_plan_model.h"
#include "floor_plan_view.h"
#include "heatmap_model.h"
#include "project_model.h"
#include "route_model.h"

namespace lodestone::app {

using models::RouteModel;

namespace {
const QColor kTruth(20, 60, 220);
const QColor kEstimate(0, 160, 40);

QPainterPath polyline(const QList<QPointF>& site) {
  QPainterPath p;
  for (int i = 0; i < site.size(); ++i) {
    const QPointF s = FloorPlanView::toScene(site[i]);
    if (i == 0) p.moveTo(s);
    else p.lineTo(s);
  }
  return p;
}

QGroupBox* box(const QString& title, QWidget* content, QWidget* parent) {
  auto* g = new QGroupBox(title, parent);
  auto* l = new QVBoxLayout(g);
  l->addWidget(content);
  return g;
}
}  // namespace

RoutesPage::RoutesPage(models::ProjectModel* project, QWidget* parent)
    : QWidget(parent), project_(project), model_(new RouteModel(project, this)),
      plan_(new models::FloorPlanModel(project, this)), heatmap_(new models::HeatmapModel(project, this)) {
  setObjectName(QStringLiteral("routesPage"));
  view_ = new FloorPlanView(plan_, heatmap_, this);
  view_->setObjectName(QStringLiteral("routesMap"));
  auto pen = [](const QColor& c, double w) {
    QPen p(c, w, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    p.setCosmetic(true);  // pixels, whatever the zoom
    return p;
  };
  truth_ = view_->scene()->addPath(QPainterPath(), pen(kTruth, 3.0));
  truth_->setZValue(FloorPlanView::OverlayLayer);
  estimate_ = view_->scene()->addPath(QPainterPath(), pen(kEstimate, 2.0));
  estimate_->setZValue(FloorPlanView::OverlayLayer + 1);

  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("routeTable"));
  table_->setModel(model_);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setWordWrap(true);
  table_->horizontalHeader()->setDefaultAlignment(Qt::Alignment(Qt::AlignCenter) | Qt::Alignment(Qt::TextWordWrap));

  auto* chart = new QChart;
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(4, 4, 4, 4));
  routeLine_ = new QLineSeries(chart);
  routeLine_->setName(tr("route"));
  routeLine_->setPen(QPen(kTruth, 2.0));
  fingerprintLine_ = new QLineSeries(chart);
  fingerprintLine_->setName(tr("fingerprint at the same position"));
  fingerprintLine_->setPen(QPen(QColor(210, 40, 40), 2.0));
  x_ = new QValueAxis;
  x_->setTitleText(tr("Distance along the route [m]"));
  x_->setLabelFormat(QStringLiteral("%.0f"));
  y_ = new QValueAxis;
  y_->setLabelFormat(QStringLiteral("%.0f"));
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (auto* s : {routeLine_, fingerprintLine_}) {
    chart->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  chart_ = new QChartView(chart, this);
  chart_->setObjectName(QStringLiteral("routeProfileChart"));
  chart_->setRenderHint(QPainter::Antialiasing);
  chart_->setMinimumSize(320, 220);

  // Controls.
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  walk_ = new QComboBox(bar);
  walk_->setObjectName(QStringLiteral("routeWalk"));
  walk_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  connect(walk_, &QComboBox::currentIndexChanged, model_, &RouteModel::setWalkIndex);
  sigma_ = new QDoubleSpinBox(bar);
  sigma_->setRange(0.1, 20.0);
  sigma_->setDecimals(1);
  sigma_->setSingleStep(0.1);
  sigma_->setSuffix(QStringLiteral(" ") + models::fieldUnit());
  sigma_->setValue(model_->sigma());
  sigma_->setToolTip(tr("Standard deviation of the measurement model's Gaussian kernel (paper, Sec. III-A: 2 \u00b5T)"));
  connect(sigma_, &QDoubleSpinBox::valueChanged, model_, &RouteModel::setSigma);
  column_ = new QComboBox(bar);
  column_->setObjectName(QStringLiteral("routeColumn"));
  connect(column_, &QComboBox::currentIndexChanged, this, &RoutesPage::drawRoute);
  component_ = new QComboBox(bar);
  component_->setObjectName(QStringLiteral("routeComponent"));
  for (lodestone::Component c : models::displayComponents())
    component_->addItem(models::componentLabel(c), static_cast<int>(c));
  connect(component_, &QComboBox::currentIndexChanged, this, &RoutesPage::drawProfile);
  row->addWidget(new QLabel(tr("Route:"), bar));
  row->addWidget(walk_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("\u03c3:"), bar));
  row->addWidget(sigma_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("Map shows:"), bar));
  row->addWidget(column_);
  row->addStretch(1);

  auto* legend = new QLabel(tr("<span style='color:#143cdc'>\u2501 true route</span> &nbsp; "
                               "<span style='color:#00a028'>\u2501 estimated route</span>"), this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  correlation_ = new QLabel(this);
  correlation_->setObjectName(QStringLiteral("routeCorrelation"));
  correlation_->setWordWrap(true);

  auto* mapBox = new QWidget(this);
  auto* mapLayout = new QVBoxLayout(mapBox);
  mapLayout->setContentsMargins(0, 0, 0, 0);
  mapLayout->addWidget(view_, 1);
  mapLayout->addWidget(legend);
  auto* profile = new QWidget(this);
  auto* profileLayout = new QVBoxLayout(profile);
  auto* compRow = new QHBoxLayout;
  compRow->addWidget(new QLabel(tr("Component:"), profile));
  compRow->addWidget(component_);
  compRow->addStretch(1);
  profileLayout->addLayout(compRow);
  profileLayout->addWidget(chart_, 1);
  profileLayout->addWidget(correlation_);
  auto* right = new QSplitter(Qt::Vertical, this);
  right->addWidget(box(tr("Route estimation (paper, Table XI)"), table_, right));
  right->addWidget(box(tr("Field along the route and in the fingerprint map (Figure 15)"), profile, right));
  right->setChildrenCollapsible(false);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(box(tr("True and estimated route (Figure 16)"), mapBox, split));
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(bar);
  layout->addWidget(split, 1);
  layout->addWidget(status_);

  connect(model_, &RouteModel::resultsChanged, this, &RoutesPage::refresh);
  refresh();
}

int RoutesPage::shownColumn() const { return column_->currentData().isValid() ? column_->currentData().toInt() : -1; }

void RoutesPage::showColumn(int column) {
  const int i = column_->findData(column);
  if (i >= 0) column_->setCurrentIndex(i);
}

void RoutesPage::showComponent(int componentIndex) {
  const int i = component_->findData(componentIndex);
  if (i >= 0) component_->setCurrentIndex(i);
}

QString RoutesPage::correlationText() const { return correlation_->text(); }

void RoutesPage::refresh() {
  {
    const QSignalBlocker block(walk_);
    walk_->clear();
    walk_->addItems(model_->walkNames());
    walk_->setCurrentIndex(model_->walkIndex());
    walk_->setEnabled(walk_->count() > 0);
  }
  const int previous = shownColumn();
  {
    const QSignalBlocker block(column_);
    column_->clear();
    int best = -1;
    for (int c = 0; c < RouteModel::kColumns; ++c) {
      if (!model_->result(c)) continue;
      column_->addItem((RouteModel::roomKnownColumn(c) ? tr("room known, %1") : tr("global, %1")).arg(model_->columnLabel(c)), c);
      if (!RouteModel::roomKnownColumn(c)) best = c;  // the global column with most components
    }
    const int want = column_->findData(previous >= 0 && model_->result(previous) ? previous : best);
    column_->setCurrentIndex(std::max(0, want));
  }
  status_->setText(model_->errorString());
  drawRoute();
  drawProfile();
}

void RoutesPage::drawRoute() {
  const int c = shownColumn();
  truth_->setPath(c >= 0 ? polyline(model_->truth(c)) : QPainterPath());
  estimate_->setPath(c >= 0 ? polyline(model_->estimates(c)) : QPainterPath());
}

void RoutesPage::drawProfile() {
  const auto comp = static_cast<lodestone::Component>(component_->currentData().toInt());
  const QList<QPointF> route = model_->routeSeries(comp), fp = model_->fingerprintSeries(comp);
  routeLine_->replace(route);
  fingerprintLine_->replace(fp);
  double x1 = 1, y0 = 0, y1 = 1;
  if (!route.isEmpty()) {
    x1 = route.last().x();
    y0 = y1 = route.first().y();
    for (const auto* s : {&route, &fp})
      for (const QPointF& p : *s) {
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
      }
  }
  x_->setRange(0, std::max(1.0, std::ceil(x1)));
  y_->setRange(std::floor(y0 - 1), std::ceil(y1 + 1));
  y_->applyNiceNumbers();
  x_->applyNiceNumbers();
  y_->setTitleText(tr("%1 [%2]").arg(models::componentLabel(comp), models::fieldUnit()));
  chart_->chart()->setTitle(tr("%1 along the route").arg(models::componentLabel(comp)));
  auto fmt = [](const std::optional<double>& v) {
    return v ? QLocale().toString(*v, 'f', 2) : QStringLiteral("\u2013");
  };
  if (route.isEmpty()) {
    correlation_->setText(model_->profilePoints() == 0 && model_->walkIndex() >= 0
                              ? tr("No route point lies within %1 m of a fingerprint.").arg(model_->matchDistance())
                              : tr("The route has no %1 readings.").arg(models::componentLabel(comp)));
    return;
  }
  correlation_->setText(tr("Correlation of %1: r = %2. Mean over X', Y', Z': %3 (the paper: 0.93). "
                           "%4 route points matched to the fingerprint within %5 m, %6 farther left out.")
                            .arg(models::componentLabel(comp), fmt(model_->correlation(comp)), fmt(model_->meanXyzCorrelation()))
                            .arg(model_->profilePoints())
                            .arg(model_->matchDistance())
                            .arg(model_->profileSkipped()));
}

}  // namespace lodestone::app
