// MainWindow: a side list of workflow pages over a QStackedWidget, the File menu (open, save as,
// export the database), a site selector and a status bar with the site and its fingerprint count. Pages plug in with addPage().
#pragma once

#include <QMainWindow>

class QComboBox;
class QLabel;
class QListWidget;
class QStackedWidget;

namespace lodestone::models {
class ProjectModel;
class SourceManager;
}

namespace lodestone::app {

class EvaluationPage;
class FloorPlanPage;
class LocalizePage;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(models::ProjectModel* project, QWidget* parent = nullptr);

  // Appends a page to the side list; later workflow steps (sensor, calibration, survey, ...) use this.
  void addPage(QWidget* page, const QString& title);
  void showPage(QWidget* page);
  FloorPlanPage* floorPlanPage() const { return floorPlan_; }
  EvaluationPage* evaluationPage() const { return evaluation_; }
  LocalizePage* localizePage() const { return localize_; }
  // The active sensor every page shares (connected on the Sensor page).
  models::SourceManager* sources() const { return sources_; }

  // Opens a project file; on failure explains why in a message box and keeps the current project.
  bool openFile(const QString& path);
  void showError(const QString& title, const QString& message);
  // File > Export database... without the file dialog: the current site to `path` (format by
  // extension, else by `filter`). True with the confirmation naming the file in the status bar
  // (and in *message); false with the reason in *error.
  bool exportDatabaseTo(const QString& path, const QString& filter, QString* message = nullptr,
                        QString* error = nullptr);

 private slots:
  void open();
  void saveAs();
  void exportDatabase();
  void updateSites();
  void updateStatus();

 private:
  void buildMenus();

  models::ProjectModel* project_;
  models::SourceManager* sources_;
  QListWidget* nav_;
  QStackedWidget* pages_;
  QComboBox* site_;
  QLabel* status_;
  FloorPlanPage* floorPlan_;
  EvaluationPage* evaluation_;
  LocalizePage* localize_;
};

}  // namespace lodestone::app
