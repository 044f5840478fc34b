// ReportPage: the evaluation report of the whole project (Tables IX, X and XI, the error CDFs, the
// heatmaps and route maps, each labelled with its settings) as the same document the PDF prints,
// an error-CDF chart (Qt Charts) per figure, and export to PDF and CSV. A view over ReportModel.
#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTextBrowser;
QT_END_NAMESPACE

namespace lodestone::models {
class ProjectModel;
class ReportModel;
}  // namespace lodestone::models

namespace lodestone::app {

class ErrorCdfChart;

class ReportPage : public QWidget {
  Q_OBJECT

 public:
  explicit ReportPage(models::ProjectModel* project, QWidget* parent = nullptr);

  models::ReportModel* model() const { return model_; }
  QTextBrowser* browser() const { return browser_; }
  ErrorCdfChart* chart() const { return chart_; }
  QComboBox* figureSelector() const { return figure_; }
  QString statusText() const;
  // What the buttons do, without the file dialogs (tests call these).
  bool exportPdfTo(const QString& path);
  bool exportCsvTo(const QString& path);

 public slots:
  void rebuild();

 protected:
  void showEvent(QShowEvent* event) override;  // builds on first show, not at start-up

 private:
  void showFigure(int i);
  void exportPdf();
  void exportCsv();

  models::ReportModel* model_;
  QTextBrowser* browser_;
  ErrorCdfChart* chart_;
  QComboBox* figure_;
  QComboBox* protocol_;
  QDoubleSpinBox* sigma_;
  QDoubleSpinBox* every_;
  QPushButton* build_;
  QPushButton* pdf_;
  QPushButton* csv_;
  QProgressBar* progress_;
  QLabel* status_;
};

}  // namespace lodestone::app
