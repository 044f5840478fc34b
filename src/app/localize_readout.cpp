// LocalizeReadout: formats LiveLocalizationModel's snapshot; the numbers all come from the model.
#include "localize_readout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include "component_names.h"
#include "live_localization_model.h"
#include "posterior_layer.h"

namespace lodestone::app {

namespace {

using lodestone::Component;
// The rows of the comparison: heading-invariant components first, then the sensor frame.
constexpr std::array<Component, 6> kRows = {Component::F, Component::H, Component::V,
                                            Component::Xs, Component::Ys, Component::Zs};

QString ut(double v) { return std::isfinite(v) ? QLocale().toString(v, 'f', 1) : QStringLiteral("\u2014"); }
QString metres(double v) { return QObject::tr("%1 m").arg(QLocale().toString(v, 'f', 2)); }

QLabel* valueLabel(QWidget* parent) {
  auto* l = new QLabel(QStringLiteral("\u2014"), parent);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

QGroupBox* group(const QString& title, QLayout* content, QWidget* parent) {
  auto* g = new QGroupBox(title, parent);
  g->setLayout(content);
  return g;
}

}  // namespace

LocalizeReadout::LocalizeReadout(models::LiveLocalizationModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setObjectName(QStringLiteral("localizeReadout"));
  auto* est = new QFormLayout;
  est->addRow(tr("Position:"), position_ = valueLabel(this));
  est->addRow(tr("Best cell:"), bestCell_ = valueLabel(this));
  est->addRow(tr("95 % ellipse:"), ellipse_ = valueLabel(this));
  est->addRow(tr("Database:"), database_ = valueLabel(this));
  database_->setWordWrap(true);
  database_->setToolTip(tr("The fingerprints of the current site; choose the site in the tool bar."));

  table_ = new QTableWidget(static_cast<int>(kRows.size()), 3, this);
  table_->setObjectName(QStringLiteral("readingTable"));
  table_->setHorizontalHeaderLabels({tr("Reading"), tr("Database"), tr("\u0394")});
  QStringList rows;
  for (Component c : kRows) rows << models::componentLabel(c);
  table_->setVerticalHeaderLabels(rows);
  for (int r = 0; r < table_->rowCount(); ++r) {
    table_->verticalHeaderItem(r)->setToolTip(models::componentDescription(kRows[static_cast<size_t>(r)]));
    for (int c = 0; c < 3; ++c) {
      auto* item = new QTableWidgetItem(QStringLiteral("\u2014"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setFocusPolicy(Qt::NoFocus);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  int h = table_->horizontalHeader()->sizeHint().height() + 2 * table_->frameWidth();
  for (int r = 0; r < table_->rowCount(); ++r) h += table_->verticalHeader()->sectionSizeHint(r);
  table_->setFixedHeight(h);
  table_->setToolTip(tr("The last reading and the best-matching cell of the database, in \u00b5T; the bold "
                        "rows are the components being compared."));
  auto* cmp = new QVBoxLayout;
  cmp->addWidget(table_);

  auto* err = new QFormLayout;
  err->addRow(tr("Now:"), error_ = valueLabel(this));
  err->addRow(tr("Mean:"), meanError_ = valueLabel(this));

  fit_ = new QLabel(this);
  fit_->setObjectName(QStringLiteral("offMapWarning"));
  fit_->setWordWrap(true);
  fit_->setMargin(6);
  fit_->setToolTip(models::LiveLocalizationModel::offMapRule() + QStringLiteral("\n\n") +
                   models::LiveLocalizationModel::bandRule());
  // Four lines always: a word-wrapped label in a scroll area is otherwise squeezed to one.
  fit_->setMinimumHeight(4 * fontMetrics().lineSpacing() + 2 * fit_->margin() + 4);
  fit_->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);

  auto* proc = new QFormLayout;
  proc->addRow(tr("Samples:"), samples_ = valueLabel(this));
  proc->addRow(tr("Rate:"), rate_ = valueLabel(this));
  proc->addRow(tr("Cost:"), cost_ = valueLabel(this));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(group(tr("Estimate"), est, this));
  layout->addWidget(group(tr("Reading vs database [\u00b5T]"), cmp, this));
  layout->addWidget(group(tr("Error to the true position"), err, this));
  layout->addWidget(fit_);
  layout->addWidget(group(tr("Processing"), proc, this));
  layout->addStretch(1);
  connect(model_, &models::LiveLocalizationModel::updated, this, &LocalizeReadout::refresh);
  connect(model_, &models::LiveLocalizationModel::settingsChanged, this, &LocalizeReadout::refresh);
  refresh();
}

QWidget* LocalizeReadout::symbolLegend(QWidget* parent) {
  using S = PosteriorLayer::Symbol;
  auto* strip = new QWidget(parent);
  strip->setObjectName(QStringLiteral("symbolLegend"));
  auto* row = new QHBoxLayout(strip);
  row->setContentsMargins(0, 0, 0, 0);
  const int px = strip->fontMetrics().height() + 2;
  const std::array<std::pair<S, QString>, 6> entries = {{{S::Estimate, tr("estimate")},
                                                         {S::Trail, tr("recent estimates")},
                                                         {S::Ellipse, tr("95 % uncertainty")},
                                                         {S::KBest, tr("best cells")},
                                                         {S::Truth, tr("true position")},
                                                         {S::TruthTrail, tr("true track")}}};
  for (const auto& [sym, text] : entries) {
    auto* icon = new QLabel(strip);
    icon->setPixmap(PosteriorLayer::symbol(sym, px));
    row->addWidget(icon);
    row->addWidget(new QLabel(text, strip));
    row->addSpacing(10);
  }
  row->addStretch(1);
  return strip;
}

QString LocalizeReadout::warningText() const {
  return model_->snapshot().offMap || model_->snapshot().outOfBand ? fit_->text() : QString();
}

QString LocalizeReadout::errorText() const { return error_->text() + QStringLiteral("; ") + meanError_->text(); }

void LocalizeReadout::refresh() {
  const models::LiveSnapshot& s = model_->snapshot();
  database_->setText(tr("%1, %n cell(s); comparing %2, \u03c3 %3 \u00b5T", nullptr, model_->fingerprintCount())
                         .arg(model_->databaseName(), model_->activeLabel())
                         .arg(QLocale().toString(model_->sigma(), 'f', 1)));
  samples_->setText(s.rejected ? tr("%1 (%2 not localized)").arg(s.samples).arg(s.rejected) : QString::number(s.samples));
  rate_->setText(s.rateHz > 0 ? tr("%1 Hz").arg(QLocale().toString(s.rateHz, 'f', 1)) : QStringLiteral("\u2014"));
  cost_->setText(s.costMicros > 0 ? tr("%1 \u00b5s per sample").arg(QLocale().toString(s.costMicros, 'f', 1))
                                  : QStringLiteral("\u2014"));
  const auto used = lodestone::components_for(model_->activeSet(), true);
  const auto usedDb = lodestone::components_for(model_->activeSet(), false);
  for (int r = 0; r < table_->rowCount(); ++r) {
    const Component c = kRows[static_cast<size_t>(r)];
    const bool inUse = s.valid && (std::find(used.begin(), used.end(), c) != used.end() ||
                                   std::find(usedDb.begin(), usedDb.end(), c) != usedDb.end());
    const double a = lodestone::value(s.reading, c);
    const double b = s.valid ? lodestone::value(s.database, c) : std::numeric_limits<double>::quiet_NaN();
    const std::array<QString, 3> text = {s.samples ? ut(a) : QStringLiteral("\u2014"), ut(b), ut(a - b)};
    for (int col = 0; col < 3; ++col) {
      QTableWidgetItem* item = table_->item(r, col);
      item->setText(text[static_cast<size_t>(col)]);
      QFont f = item->font();
      f.setBold(inUse);
      item->setFont(f);
    }
  }
  if (!s.valid) {
    for (QLabel* l : {position_, bestCell_, ellipse_}) l->setText(QStringLiteral("\u2014"));
    error_->setText(QStringLiteral("\u2014"));
    meanError_->setText(QStringLiteral("\u2014"));
    fit_->setText(s.rejected ? s.lastError : tr("Waiting for samples\u2026"));
    fit_->setStyleSheet(QStringLiteral("background: palette(window); border: 1px solid palette(mid);"));
    return;
  }
  position_->setText(tr("x %1, y %2 m")
                         .arg(QLocale().toString(s.position.x(), 'f', 2))
                         .arg(QLocale().toString(s.position.y(), 'f', 2)));
  bestCell_->setText(s.mapRoom.isEmpty() ? tr("(%1, %2)").arg(s.mapPosition.x()).arg(s.mapPosition.y())
                                         : tr("(%1, %2) in %3").arg(s.mapPosition.x()).arg(s.mapPosition.y()).arg(s.mapRoom));
  ellipse_->setText(tr("semi-axes %1 \u00d7 %2 m, %3\u00b0")
                        .arg(QLocale().toString(s.ellipse.semiMajor, 'f', 2))
                        .arg(QLocale().toString(s.ellipse.semiMinor, 'f', 2))
                        .arg(QLocale().toString(s.ellipse.angleRad * 180.0 / std::numbers::pi, 'f', 0)));
  if (s.errorCount > 0 && s.truth) {
    error_->setText(metres(s.error));
    meanError_->setText(tr("%1 over %n sample(s)", nullptr, static_cast<int>(s.errorCount)).arg(metres(s.meanError)));
  } else {
    error_->setText(tr("unknown: the source gives no true position"));
    meanError_->setText(QStringLiteral("\u2014"));
  }
  if (s.offMap) {
    fit_->setText(tr("\u26a0 Off the map: even the best match is %1 \u03c3 away. Outside the surveyed area, "
                     "an uncalibrated sensor, or a changed room?")
                      .arg(QLocale().toString(s.worstDeviation, 'f', 1)));
    fit_->setStyleSheet(QStringLiteral("background: #fde2e1; color: #8a1c1c; border: 1px solid #d9534f;"));
  } else if (s.outOfBand) {
    fit_->setText(tr("\u26a0 Outside the map's band: F differs from the Gaussian-process map at the best match "
                     "by %1 sd. Has the room changed since the survey, or does the sensor have an offset?")
                      .arg(QLocale().toString(s.bandZ, 'f', 1)));
    fit_->setStyleSheet(QStringLiteral("background: #fff1dc; color: #7a4100; border: 1px solid #e67e00;"));
  } else {
    fit_->setText(tr("\u2713 The reading fits the map: best match within %1 \u03c3.")
                      .arg(QLocale().toString(s.worstDeviation, 'f', 1)));
    fit_->setStyleSheet(QStringLiteral("background: #e3f4e4; color: #1e5e24; border: 1px solid #7cbf80;"));
  }
}

}  // namespace lodestone::app
