// ProjectModel: owns the lodestone::Project being edited and the choice of current site; loads and
// saves project files through core/io. Every other model borrows the current site from here.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

#include "survey/project.h"

namespace lodestone::models {

class ProjectModel : public QObject {
  Q_OBJECT
  Q_PROPERTY(int currentSiteIndex READ currentSiteIndex WRITE setCurrentSiteIndex NOTIFY siteChanged)
  Q_PROPERTY(QString filePath READ filePath NOTIFY projectChanged)
  Q_PROPERTY(QString projectName READ projectName NOTIFY projectChanged)

 public:
  explicit ProjectModel(QObject* parent = nullptr);
  ~ProjectModel() override;

  const lodestone::Project& project() const { return project_; }
  // Replaces the whole project (the current site becomes its first site).
  void setProject(lodestone::Project project, const QString& filePath = {});

  // Replaces the project with the built-in synthetic demo (core/sim: a house and a street).
  void loadDemo();

  // True when this build has the project-file reader and writer (core/io).
  static bool canReadWriteFiles();
  // On failure the project is left unchanged and *error (if given) holds a message for the user.
  bool loadFile(const QString& path, QString* error = nullptr);
  bool saveFile(const QString& path, QString* error = nullptr);

  QString filePath() const { return filePath_; }
  QString projectName() const;
  QStringList siteNames() const;
  int siteCount() const { return static_cast<int>(project_.sites.size()); }
  int currentSiteIndex() const { return current_; }  // -1 when the project has no sites
  void setCurrentSiteIndex(int index);
  // The current site, or nullptr. Borrowers must not keep the pointer past aboutToChangeSite().
  const lodestone::SiteData* currentSite() const;
  QString currentSiteName() const;
  int fingerprintCount() const;  // of the current site

 signals:
  // Emitted before the current site's data is replaced or another site becomes current: item
  // models begin their reset here and end it on siteChanged().
  void aboutToChangeSite();
  void siteChanged();
  void projectChanged();

 private:
  lodestone::Project project_;
  QString filePath_;
  int current_ = -1;
};

}  // namespace lodestone::models
