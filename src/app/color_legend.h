// ColorLegend: a vertical colour bar with "nice" tick values and a title carrying the unit
// ("F [uT]"), for the heatmap. It only draws what it is given: ramp colours, a range and a title.
#pragma once

#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>

namespace lodestone::app {

class ColorLegend : public QWidget {
  Q_OBJECT

 public:
  explicit ColorLegend(QWidget* parent = nullptr);

  void setTitle(const QString& title);
  void setRange(double lo, double hi);
  void setRamp(const QList<QColor>& colours);  // evenly spaced, from lo (bottom) to hi (top)
  void setMessage(const QString& text);        // shown instead of the bar (e.g. "no data")

  QString title() const { return title_; }
  double rangeMin() const { return lo_; }
  double rangeMax() const { return hi_; }
  QList<double> ticks() const;  // the labelled values, ascending

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString label(double v) const;
  int labelWidth() const;

  QString title_;
  QString message_;
  double lo_ = 0.0, hi_ = 1.0;
  QList<QColor> ramp_;
};

}  // namespace lodestone::app
