// SensorLiveView: charts and readouts of the live sensor.
#include "sensor_live_view.h"

#include <cmath>

#include <QGraphicsLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <QVBoxLayout>

#include "component_names.h"
#include "sensor_monitor_model.h"

namespace lodestone::app {

using models::SensorMonitorModel;

namespace {

// Colour-blind-safe (Okabe-Ito) for X', Y', Z'; F in black, as a reference line is drawn.
const std::array<QColor, 4> kColors{QColor(0xD5, 0x5E, 0x00), QColor(0x00, 0x9E, 0x73), QColor(0x00, 0x72, 0xB2),
                                    QColor(0x20, 0x20, 0x20)};

QValueAxis* makeAxis(const QString& title) {
  auto* a = new QValueAxis;
  a->setTitleText(title);
  a->setLabelFormat(QStringLiteral("%.1f"));
  return a;
}

QChart* makeChart(const QString& title) {
  auto* chart = new QChart;
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setTitle(title);
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  chart->setBackgroundRoundness(0);
  return chart;
}

QChartView* makeView(QChart* chart, const QString& name, QWidget* parent) {
  auto* v = new QChartView(chart, parent);
  v->setObjectName(name);
  v->setRenderHint(QPainter::Antialiasing, false);  // a few thousand segments at 25 Hz
  v->setMinimumSize(260, 180);
  return v;
}

// Ticks on round numbers (1, 2 or 5 x 10^k, about five of them) anchored at zero, whatever the range.
double tickStep(double span) {
  const double raw = span / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

void setRange(QValueAxis* axis, models::AxisRange r) {
  if (axis->min() == r.lo && axis->max() == r.hi) return;
  axis->setRange(r.lo, r.hi);
  if (r.hi > r.lo) {
    const double step = tickStep(r.hi - r.lo);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    axis->setLabelFormat(step >= 1.0 ? QStringLiteral("%.0f") : QStringLiteral("%.1f"));
  }
}

}  // namespace

SensorLiveView::SensorLiveView(SensorMonitorModel* monitor, QWidget* parent) : QWidget(parent), monitor_(monitor) {
  const QString unit = models::fieldUnit();
  auto* readouts = new QHBoxLayout;
  const std::array<lodestone::Component, 5> shown{lodestone::Component::Xs, lodestone::Component::Ys,
                                                  lodestone::Component::Zs, lodestone::Component::F,
                                                  lodestone::Component::Hs};
  for (size_t i = 0; i < shown.size(); ++i) {
    auto* box = new QVBoxLayout;
    auto* name = new QLabel(tr("%1 (%2)").arg(models::componentLabel(shown[i]), unit), this);
    name->setToolTip(models::componentDescription(shown[i]));
    auto* value = new QLabel(QStringLiteral("\u2014"), this);
    value->setObjectName(QStringLiteral("current%1").arg(i));
    QFont f = value->font();
    f.setPointSizeF(f.pointSizeF() * 1.8);
    f.setBold(true);
    value->setFont(f);
    value->setMinimumWidth(value->fontMetrics().horizontalAdvance(QStringLiteral("-000.00")));
    if (i < 4) value->setStyleSheet(QStringLiteral("color: %1").arg(kColors[i].name()));
    box->addWidget(name);
    box->addWidget(value);
    readouts->addLayout(box);
    values_[i] = value;
  }
  readouts->addStretch(1);

  // X', Y', Z' over time.
  QChart* cc = makeChart(tr("X\u2032, Y\u2032, Z\u2032 (sensor frame)"));
  tAxis_ = makeAxis(tr("time (s)"));
  cAxis_ = makeAxis(tr("field (%1)").arg(unit));
  cc->addAxis(tAxis_, Qt::AlignBottom);
  cc->addAxis(cAxis_, Qt::AlignLeft);
  const QStringList names{QStringLiteral("X\u2032"), QStringLiteral("Y\u2032"), QStringLiteral("Z\u2032"),
                          QStringLiteral("F")};
  for (int k = 0; k < 3; ++k) {
    auto* s = new QLineSeries;
    s->setName(names[k]);
    s->setPen(QPen(kColors[static_cast<size_t>(k)], 1.5));
    cc->addSeries(s);
    s->attachAxis(tAxis_);
    s->attachAxis(cAxis_);
    lines_[static_cast<size_t>(k)] = s;
  }
  cc->legend()->setAlignment(Qt::AlignTop);
  components_ = makeView(cc, QStringLiteral("componentsChart"), this);

  // F over time, on its own axis so that the sensor noise (~0.5 uT) is visible.
  QChart* fc = makeChart(tr("F, total intensity"));
  ftAxis_ = makeAxis(tr("time (s)"));
  fAxis_ = makeAxis(tr("F (%1)").arg(unit));
  fc->addAxis(ftAxis_, Qt::AlignBottom);
  fc->addAxis(fAxis_, Qt::AlignLeft);
  auto* fs = new QLineSeries;
  fs->setName(names[3]);
  fs->setPen(QPen(kColors[3], 1.5));
  fc->addSeries(fs);
  fs->attachAxis(ftAxis_);
  fs->attachAxis(fAxis_);
  fc->legend()->hide();
  lines_[3] = fs;
  field_ = makeView(fc, QStringLiteral("fieldChart"), this);

  // X' against Y'.
  QChart* sc = makeChart(tr("Y\u2032 against X\u2032"));
  sxAxis_ = makeAxis(tr("X\u2032 (%1)").arg(unit));
  syAxis_ = makeAxis(tr("Y\u2032 (%1)").arg(unit));
  sc->addAxis(sxAxis_, Qt::AlignBottom);
  sc->addAxis(syAxis_, Qt::AlignLeft);
  scatter_ = new QScatterSeries;
  scatter_->setMarkerSize(4.0);
  scatter_->setPen(Qt::NoPen);
  scatter_->setBrush(kColors[2]);
  sc->addSeries(scatter_);
  scatter_->attachAxis(sxAxis_);
  scatter_->attachAxis(syAxis_);
  sc->legend()->hide();
  scatterView_ = makeView(sc, QStringLiteral("scatterChart"), this);
  scatterView_->setToolTip(tr("Turn the sensor flat on the table: without a hard-iron offset the points "
                              "lie on a circle around the origin."));

  auto* grid = new QGridLayout;
  grid->addWidget(components_, 0, 0);
  grid->addWidget(scatterView_, 0, 1, 2, 1);
  grid->addWidget(field_, 1, 0);
  grid->setColumnStretch(0, 3);
  grid->setColumnStretch(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(readouts);
  layout->addLayout(grid, 1);

  connect(monitor_, &SensorMonitorModel::refreshed, this, &SensorLiveView::redraw);
  redraw();
}

void SensorLiveView::redraw() {
  ++redraws_;
  for (int k = 0; k < SensorMonitorModel::kSeriesCount; ++k) lines_[static_cast<size_t>(k)]->replace(monitor_->series(k));
  scatter_->replace(monitor_->scatter());
  setRange(tAxis_, monitor_->timeRange());
  setRange(ftAxis_, monitor_->timeRange());
  setRange(cAxis_, monitor_->componentRange());
  setRange(fAxis_, monitor_->fieldRange());
  setRange(sxAxis_, monitor_->scatterXRange());
  setRange(syAxis_, monitor_->scatterYRange());
  const auto v = monitor_->current();
  const std::array<lodestone::Component, 5> shown{lodestone::Component::Xs, lodestone::Component::Ys,
                                                  lodestone::Component::Zs, lodestone::Component::F,
                                                  lodestone::Component::Hs};
  for (size_t i = 0; i < shown.size(); ++i) {
    const double x = lodestone::value(v, shown[i]);
    values_[i]->setText(monitor_->hasSample() && std::isfinite(x) ? QLocale().toString(x, 'f', 2)
                                                                  : QStringLiteral("\u2014"));
  }
}

int SensorLiveView::seriesPointCount(int series) const {
  return series >= 0 && series < 4 ? static_cast<int>(lines_[static_cast<size_t>(series)]->count()) : 0;
}

int SensorLiveView::scatterPointCount() const { return static_cast<int>(scatter_->count()); }

QString SensorLiveView::currentText(int component) const {
  return component >= 0 && component < 5 ? values_[static_cast<size_t>(component)]->text() : QString();
}

}  // namespace lodestone::app
