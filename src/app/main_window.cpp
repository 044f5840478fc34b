// MainWindow: page navigation, file actions with clear error dialogs, and site selection.
#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>

#include "calibration_page.h"
#include "database_export.h"
#include "evaluation_page.h"
#include "floor_plan_page.h"
#include "language.h"
#include "localize_page.h"
#include "report_page.h"
#include "routes_page.h"
#include "slam_page.h"
#include "statistics_page.h"
#include "project_model.h"
#include "sensor_page.h"
#include "source_manager.h"
#include "survey_page.h"

namespace lodestone::app {

namespace {
QString fileFilter() {
  return QObject::tr("Lodestone projects (*.lodestone);;All files (*)");
}
}  // namespace

MainWindow::MainWindow(models::ProjectModel* project, QWidget* parent) : QMainWindow(parent), project_(project),
      sources_(new models::SourceManager(this)) {
  setObjectName(QStringLiteral("mainWindow"));
  nav_ = new QListWidget(this);
  nav_->setObjectName(QStringLiteral("pageList"));
  nav_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
  nav_->setFixedWidth(nav_->fontMetrics().horizontalAdvance(QStringLiteral("Calibration  ")) + 32);
  pages_ = new QStackedWidget(this);
  auto* central = new QWidget(this);
  auto* layout = new QHBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(nav_);
  layout->addWidget(pages_, 1);
  setCentralWidget(central);
  connect(nav_, &QListWidget::currentRowChanged, pages_, &QStackedWidget::setCurrentIndex);

  auto* bar = addToolBar(tr("Site"));
  bar->setObjectName(QStringLiteral("siteToolBar"));
  bar->setMovable(false);
  bar->addWidget(new QLabel(tr("Site: "), bar));
  site_ = new QComboBox(bar);
  site_->setObjectName(QStringLiteral("siteSelector"));
  site_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  bar->addWidget(site_);
  connect(site_, &QComboBox::currentIndexChanged, project_, &models::ProjectModel::setCurrentSiteIndex);

  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("siteStatus"));
  statusBar()->addPermanentWidget(status_);
  buildMenus();

  floorPlan_ = new FloorPlanPage(project_, this);
  addPage(new SensorPage(sources_, this), tr("Sensor"));
  addPage(new CalibrationPage(project_, sources_, this), tr("Calibration"));
  addPage(floorPlan_, tr("Floor plan"));
  addPage(new SurveyPage(project_, sources_, this), tr("Survey"));
  evaluation_ = new EvaluationPage(project_, this);
  addPage(evaluation_, tr("Evaluation"));
  addPage(new RoutesPage(project_, this), tr("Routes"));
  addPage(new ReportPage(project_, this), tr("Report"));
  addPage(new StatisticsPage(project_, this), tr("Statistics"));
  localize_ = new LocalizePage(project_, sources_, this);
  addPage(localize_, tr("Localize"));
  addPage(new SlamPage(project_, sources_, this), tr("SLAM"));
  nav_->setCurrentRow(0);

  connect(project_, &models::ProjectModel::projectChanged, this, &MainWindow::updateSites);
  connect(project_, &models::ProjectModel::siteChanged, this, &MainWindow::updateStatus);
  updateSites();
  updateStatus();
  resize(1280, 800);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open\u2026"), this, &MainWindow::open);
  open->setShortcut(QKeySequence::Open);
  QAction* saveAs = file->addAction(tr("Save &As\u2026"), this, &MainWindow::saveAs);
  saveAs->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  QAction* exportDb = file->addAction(tr("&Export database\u2026"), this, &MainWindow::exportDatabase);
  exportDb->setObjectName(QStringLiteral("exportDatabaseAction"));
  exportDb->setStatusTip(tr("Write the current site's fingerprints as CSV, JSON, GeoJSON or GeoPackage"));
  if (!models::ProjectModel::canReadWriteFiles()) {
    const QString why = tr("This build of Lodestone cannot read or write project files.");
    for (QAction* a : {open, saveAs}) {
      a->setEnabled(false);
      a->setStatusTip(why);
    }
  }
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
  quit->setShortcut(QKeySequence::Quit);

  // Settings > Language: saved and applied at the next start (every page builds its texts once).
  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  QMenu* language = settings->addMenu(tr("&Language"));
  language->setObjectName(QStringLiteral("languageMenu"));
  auto* group = new QActionGroup(language);
  const QString saved = savedLanguage();
  for (const LanguageChoice& choice : languageChoices()) {
    QAction* a = language->addAction(choice.nativeName);
    a->setCheckable(true);
    a->setChecked(choice.code == saved);
    a->setData(choice.code);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, choice] {
      if (choice.code == savedLanguage()) return;
      saveLanguage(choice.code);
      QMessageBox::information(this, tr("Language"),
                               tr("Lodestone will use %1 the next time it starts.").arg(choice.nativeName));
    });
  }
}

void MainWindow::addPage(QWidget* page, const QString& title) {
  pages_->addWidget(page);
  nav_->addItem(title);
}

void MainWindow::showPage(QWidget* page) {
  const int i = pages_->indexOf(page);
  if (i >= 0) nav_->setCurrentRow(i);
}

bool MainWindow::openFile(const QString& path) {
  QString error;
  if (project_->loadFile(path, &error)) return true;
  showError(tr("Cannot open project"), error);
  return false;
}

void MainWindow::showError(const QString& title, const QString& message) {
  QMessageBox::warning(this, title, message);
}

void MainWindow::open() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(), fileFilter());
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::saveAs() {
  // The demo lives in a hidden application folder: propose the documents (or last-used) folder.
  const QString name = QFileInfo(project_->filePath()).fileName();
  const QString proposed = QDir(models::proposedSaveFolder())
                               .filePath(name.isEmpty() ? project_->projectName() + QStringLiteral(".lodestone") : name);
  QString path = QFileDialog::getSaveFileName(this, tr("Save project as"), proposed, fileFilter());
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".lodestone");
  QString error;
  if (!project_->saveFile(path, &error)) {
    showError(tr("Cannot save project"), error);
    return;
  }
  models::rememberSaveFolder(path);
}

void MainWindow::exportDatabase() {
  if (project_->currentSiteIndex() < 0) {
    showError(tr("Cannot export the database"), tr("The project has no site."));
    return;
  }
  const QString filters = models::databaseExportFilter();
  QString filter = filters.section(QStringLiteral(";;"), 0, 0);
  const QString path = QFileDialog::getSaveFileName(this, tr("Export database"),
                                                    models::proposedExportPath(project_->currentSiteName(), filter),
                                                    filters, &filter);
  if (path.isEmpty()) return;
  QString message, error;
  if (!exportDatabaseTo(path, filter, &message, &error)) {
    showError(tr("Cannot export the database"), error);
    return;
  }
  QMessageBox::information(this, tr("Database exported"), message);
}

bool MainWindow::exportDatabaseTo(const QString& path, const QString& filter, QString* message, QString* error) {
  QString text, why;
  const bool ok = models::exportSiteDatabase(*project_, project_->currentSiteIndex(), path, filter, &text, &why);
  if (ok) statusBar()->showMessage(text, 10000);
  if (message) *message = text;
  if (error) *error = why;
  return ok;
}

void MainWindow::updateSites() {
  {
    const QSignalBlocker block(site_);
    site_->clear();
    site_->addItems(project_->siteNames());
    site_->setCurrentIndex(project_->currentSiteIndex());
  }
  const QString file = project_->filePath();
  setWindowTitle(file.isEmpty() ? tr("%1 \u2014 Lodestone").arg(project_->projectName())
                                : tr("%1 \u2014 Lodestone").arg(QFileInfo(file).fileName()));
  updateStatus();
}

void MainWindow::updateStatus() {
  {
    const QSignalBlocker block(site_);
    site_->setCurrentIndex(project_->currentSiteIndex());
  }
  if (project_->currentSiteIndex() < 0) {
    status_->setText(tr("No site"));
    return;
  }
  const int n = project_->fingerprintCount();
  status_->setText(n == 1 ? tr("Site %1 \u2014 1 fingerprint").arg(project_->currentSiteName())
                          : tr("Site %1 \u2014 %2 fingerprints").arg(project_->currentSiteName()).arg(n));
}

}  // namespace lodestone::app
