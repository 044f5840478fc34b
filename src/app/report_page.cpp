// ReportPage: settings -> ReportModel -> document view, CDF chart and exports.
#include "report_page.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QDir>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>

#include "component_names.h"
#include "error_cdf_chart.h"
#include "project_model.h"
#include "report_model.h"

namespace lodestone::app {

using models::ReportModel;

ReportPage::ReportPage(models::ProjectModel* project, QWidget* parent)
    : QWidget(parent), model_(new ReportModel(project, this)) {
  setObjectName(QStringLiteral("reportPage"));
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  protocol_ = new QComboBox(bar);
  protocol_->addItem(tr("Leave one out"), static_cast<int>(lodestone::Protocol::LeaveOneOut));
  protocol_->addItem(tr("Include self (paper)"), static_cast<int>(lodestone::Protocol::IncludeSelf));
  protocol_->setToolTip(tr("Tables IX and X: whether each test fingerprint is left out of the database it is located against"));
  connect(protocol_, &QComboBox::currentIndexChanged, this,
          [this](int i) { model_->setProtocol(static_cast<lodestone::Protocol>(protocol_->itemData(i).toInt())); });
  sigma_ = new QDoubleSpinBox(bar);
  sigma_->setRange(0.1, 20.0);
  sigma_->setDecimals(1);
  sigma_->setSingleStep(0.1);
  sigma_->setSuffix(QStringLiteral(" ") + models::fieldUnit());
  sigma_->setValue(model_->settings().sigma_ut);
  connect(sigma_, &QDoubleSpinBox::valueChanged, model_, &ReportModel::setSigma);
  every_ = new QDoubleSpinBox(bar);
  every_->setRange(0.0, 60.0);
  every_->setDecimals(1);
  every_->setSuffix(tr(" s"));
  every_->setSpecialValueText(tr("every sample"));
  every_->setToolTip(tr("Table XI: one route point per interval"));
  connect(every_, &QDoubleSpinBox::valueChanged, model_, &ReportModel::setEvery);
  build_ = new QPushButton(tr("Update report"), bar);
  connect(build_, &QPushButton::clicked, this, &ReportPage::rebuild);
  pdf_ = new QPushButton(tr("Export PDF\u2026"), bar);
  connect(pdf_, &QPushButton::clicked, this, &ReportPage::exportPdf);
  csv_ = new QPushButton(tr("Export CSV\u2026"), bar);
  connect(csv_, &QPushButton::clicked, this, &ReportPage::exportCsv);
  row->addWidget(new QLabel(tr("Protocol:"), bar));
  row->addWidget(protocol_);
  row->addSpacing(8);
  row->addWidget(new QLabel(tr("\u03c3:"), bar));
  row->addWidget(sigma_);
  row->addSpacing(8);
  row->addWidget(new QLabel(tr("Route points:"), bar));
  row->addWidget(every_);
  row->addSpacing(8);
  row->addWidget(build_);
  row->addStretch(1);
  row->addWidget(pdf_);
  row->addWidget(csv_);

  browser_ = new QTextBrowser(this);
  browser_->setObjectName(QStringLiteral("reportBrowser"));
  browser_->setDocument(model_->document());
  chart_ = new ErrorCdfChart(6, this);  // Table XI has six columns; Tables IX/X use the first three
  chart_->setObjectName(QStringLiteral("reportCdfChart"));
  figure_ = new QComboBox(this);
  figure_->setObjectName(QStringLiteral("reportFigure"));
  connect(figure_, &QComboBox::currentIndexChanged, this, &ReportPage::showFigure);
  auto* side = new QWidget(this);
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->setContentsMargins(0, 0, 0, 0);
  sideLayout->addWidget(new QLabel(tr("Error CDF of:"), side));
  sideLayout->addWidget(figure_);
  sideLayout->addWidget(chart_, 1);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(browser_);
  split->addWidget(side);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setChildrenCollapsible(false);

  progress_ = new QProgressBar(this);
  progress_->setVisible(false);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("reportStatus"));
  status_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(bar);
  layout->addWidget(split, 1);
  layout->addWidget(progress_);
  layout->addWidget(status_);

  connect(model_, &ReportModel::progress, this, [this](int done, int total, const QString& what) {
    progress_->setVisible(done < total);
    progress_->setRange(0, total);
    progress_->setValue(done);
    status_->setText(tr("Evaluating %1\u2026").arg(what));
    QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);  // the bar moves while the report is computed
  });
  connect(model_, &ReportModel::outdatedChanged, this, [this](bool outdated) {
    if (outdated) status_->setText(tr("The project or a setting changed: press Update report."));
  });
  pdf_->setEnabled(false);
  csv_->setEnabled(false);
}

QString ReportPage::statusText() const { return status_->text(); }

void ReportPage::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (!model_->report()) rebuild();
}

void ReportPage::rebuild() {
  build_->setEnabled(false);
  const bool ok = model_->build();
  build_->setEnabled(true);
  progress_->setVisible(false);
  pdf_->setEnabled(ok);
  csv_->setEnabled(ok);
  {
    const QSignalBlocker block(figure_);
    figure_->clear();
    figure_->addItems(model_->cdfNames());
  }
  showFigure(figure_->currentIndex());
  if (!ok) {
    status_->setText(model_->errorString());
    return;
  }
  int routes = 0;
  for (const auto& s : model_->report()->sites) routes += static_cast<int>(s.routes.size());
  status_->setText(tr("Report of %n site(s)", nullptr, static_cast<int>(model_->report()->sites.size())) +
                   tr(" and %n route(s).", nullptr, routes));
}

void ReportPage::showFigure(int i) {
  QStringList names;
  const QList<QList<QPointF>> curves = model_->cdfCurves(i, &names);
  chart_->setCurves(curves, names);
  // Table XI's room-known curves dotted, so they do not look like the global ones; curves a figure
  // does not have (Tables IX and X use three of the six) leave no legend entry.
  const QList<QAbstractSeries*> all = chart_->chart()->series();
  for (int k = 0; k < all.size(); ++k) {
    auto* line = qobject_cast<QLineSeries*>(all[k]);
    if (!line) continue;
    if (k >= 3) {
      QPen pen = line->pen();
      pen.setStyle(Qt::DotLine);
      line->setPen(pen);
    }
    for (QLegendMarker* m : chart_->chart()->legend()->markers(line)) m->setVisible(k < curves.size() && !curves[k].isEmpty());
  }
}

bool ReportPage::exportPdfTo(const QString& path) {
  QString error;
  if (!model_->exportPdf(path, &error)) {
    status_->setText(error);
    return false;
  }
  status_->setText(tr("Wrote %1.").arg(path));
  return true;
}

bool ReportPage::exportCsvTo(const QString& path) {
  QString error;
  const QFileInfo fi(path);
  const QString cdf = fi.dir().filePath(fi.completeBaseName() + QStringLiteral("-cdf.csv"));
  if (!model_->exportCsv(path, cdf, &error)) {
    status_->setText(error);
    return false;
  }
  status_->setText(tr("Wrote %1 and %2.").arg(path, cdf));
  return true;
}

void ReportPage::exportPdf() {
  QString path = QFileDialog::getSaveFileName(this, tr("Export report as PDF"), QString(), tr("PDF files (*.pdf)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
  if (!exportPdfTo(path)) QMessageBox::warning(this, tr("Cannot export the report"), status_->text());
}

void ReportPage::exportCsv() {
  QString path = QFileDialog::getSaveFileName(this, tr("Export report tables as CSV"), QString(), tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".csv");
  if (!exportCsvTo(path)) QMessageBox::warning(this, tr("Cannot export the report"), status_->text());
}

}  // namespace lodestone::app
