// A small line chart painted with QPainter into a QImage, for the PDF report and the CLI, which
// cannot use Qt Charts (it needs Widgets). Used for the error CDFs (Figures 13, 14) and the field
// along a route (Figure 15). Axes start at the data's rounded range; ticks on a 1-2-5 step.
#pragma once

#include <optional>
#include <vector>

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>

namespace lodestone::report {

struct ChartSeries {
  QString name;
  QColor colour;
  Qt::PenStyle style = Qt::SolidLine;
  std::vector<QPointF> points;  // in data units, drawn in order
  bool steps = false;           // draw as a right-continuous step curve (an empirical CDF)
};

struct LineChart {
  QString title;
  QString x_label, y_label;
  std::vector<ChartSeries> series;
  double x_min = 0.0;            // x axis starts here unless fit_x_min
  bool fit_x_min = false;
  std::optional<double> y_min, y_max;  // fixed y range (e.g. 0-100 %); from the data when unset
};

// Renders at size (pixels); text scales with the height.
QImage render_line_chart(const LineChart& chart, QSize size);

// A "nice" tick step (1, 2 or 5 times a power of ten) giving at most max_ticks intervals over span.
double nice_step(double span, int max_ticks);

}  // namespace lodestone::report
