// ColorLegend: ticks at 1-2-5 steps (about six labels), decimals chosen from the step so labels
// never read "48.300000"; every size is derived from the font so nothing is clipped.
#include "color_legend.h"

#include <algorithm>
#include <cmath>

#include <QFontMetrics>
#include <QLinearGradient>
#include <QLocale>
#include <QPainter>

namespace lodestone::app {

namespace {
constexpr int kBarWidth = 18;
constexpr int kTickLength = 5;
constexpr int kMargin = 6;

double niceStep(double span, int targetTicks) {
  const double raw = span / std::max(1, targetTicks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}
}  // namespace

ColorLegend::ColorLegend(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
}

void ColorLegend::setTitle(const QString& title) {
  title_ = title;
  updateGeometry();
  update();
}

void ColorLegend::setRange(double lo, double hi) {
  lo_ = lo;
  hi_ = hi > lo ? hi : lo + 1.0;
  updateGeometry();
  update();
}

void ColorLegend::setRamp(const QList<QColor>& colours) {
  ramp_ = colours;
  update();
}

void ColorLegend::setMessage(const QString& text) {
  message_ = text;
  update();
}

QList<double> ColorLegend::ticks() const {
  QList<double> out;
  const double step = niceStep(hi_ - lo_, 6);
  for (double v = std::ceil(lo_ / step - 1e-9) * step; v <= hi_ + 1e-9 * step; v += step) out << v;
  return out;
}

QString ColorLegend::label(double v) const {
  const double step = niceStep(hi_ - lo_, 6);
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 4);
  const double shown = std::abs(v) < step * 1e-6 ? 0.0 : v;  // no "-0.0"
  return QLocale().toString(shown, 'f', decimals);
}

int ColorLegend::labelWidth() const {
  const QFontMetrics fm(font());
  int w = 0;
  for (double v : ticks()) w = std::max(w, fm.horizontalAdvance(label(v)));
  return w;
}

QSize ColorLegend::sizeHint() const {
  const QFontMetrics fm(font());
  const int body = kMargin + kBarWidth + kTickLength + 3 + labelWidth() + kMargin;
  return {std::max(body, fm.horizontalAdvance(title_) + 2 * kMargin), 320};
}

QSize ColorLegend::minimumSizeHint() const { return {sizeHint().width(), 160}; }

void ColorLegend::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm(font());
  const QColor text = palette().color(QPalette::WindowText);
  p.setPen(text);
  p.drawText(QRect(0, kMargin, width(), fm.height()), Qt::AlignHCenter | Qt::AlignVCenter, title_);
  const int top = kMargin + fm.height() + fm.height() / 2 + 4;
  const int bottom = height() - kMargin - fm.height() / 2;
  const QRect bar(kMargin, top, kBarWidth, std::max(10, bottom - top));
  if (!message_.isEmpty() || ramp_.isEmpty()) {
    // The legend is a narrow column: a sentence such as "No fingerprints yet" is written along it,
    // bottom to top, instead of being word-wrapped into clipped fragments.
    p.save();
    p.translate(0, top + bar.height());
    p.rotate(-90.0);
    p.drawText(QRect(0, 0, bar.height(), width()), Qt::AlignHCenter | Qt::AlignVCenter | Qt::TextWordWrap, message_);
    p.restore();
    return;
  }
  QLinearGradient g(bar.bottomLeft(), bar.topLeft());
  for (qsizetype i = 0; i < ramp_.size(); ++i)
    g.setColorAt(ramp_.size() > 1 ? static_cast<double>(i) / static_cast<double>(ramp_.size() - 1) : 0.0, ramp_[i]);
  p.fillRect(bar, g);
  p.setPen(text);
  p.drawRect(bar.adjusted(0, 0, -1, -1));
  for (double v : ticks()) {
    const double f = (v - lo_) / (hi_ - lo_);
    const int y = bar.bottom() - static_cast<int>(std::lround(f * (bar.height() - 1)));
    p.drawLine(bar.right() + 1, y, bar.right() + kTickLength, y);
    const QRect box(bar.right() + kTickLength + 3, y - fm.height() / 2, labelWidth() + 2, fm.height());
    p.drawText(box, Qt::AlignLeft | Qt::AlignVCenter, label(v));
  }
}

}  // namespace lodestone::app
