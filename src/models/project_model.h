// ProjectModel: owns the lodestone::Project being edited, the choice of current site, the open
// project file and the undo stack. Every edit (models/undo_commands.h) is committed to the file
// before memory changes, one transaction per edit, so there is never an "unsaved survey": an
// unsaved project gets an autosave file at its first edit. Every other model borrows the current
// site from here and listens to its signals.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include "field/field_components.h"
#include "gpmap/gp_model.h"
#include "survey/project.h"

class QUndoStack;

namespace lodestone {
class ProjectFile;
}

namespace lodestone::models {

class GpMapStore;

class ProjectModel : public QObject {
  Q_OBJECT
  Q_PROPERTY(int currentSiteIndex READ currentSiteIndex WRITE setCurrentSiteIndex NOTIFY siteChanged)
  Q_PROPERTY(QString filePath READ filePath NOTIFY projectChanged)
  Q_PROPERTY(QString projectName READ projectName NOTIFY projectChanged)

 public:
  explicit ProjectModel(QObject* parent = nullptr);
  ~ProjectModel() override;

  const lodestone::Project& project() const { return project_; }
  // Replaces the whole project (the current site becomes its first site), closes the open file and
  // clears the undo stack. `filePath` names where the project came from; the first edit writes the
  // project there (or, without a path, to a new autosave file).
  void setProject(lodestone::Project project, const QString& filePath = {});

  // Replaces the project with the built-in synthetic demo (core/sim: a house and a street).
  void loadDemo();

  static bool canReadWriteFiles() { return true; }
  // Opens the file and keeps it open (and locked against other windows) while it is the project.
  // On failure the project is left unchanged and *error (if given) holds a message for the user.
  bool loadFile(const QString& path, QString* error = nullptr);
  // Save As: writes the project to `path` and continues there. Saving to the open file is a no-op
  // (every edit is already in it).
  bool saveFile(const QString& path, QString* error = nullptr);

  QString filePath() const { return filePath_; }
  // True while edits go straight into an open project file.
  bool hasOpenFile() const { return file_ != nullptr; }
  // True when the open file is an autosave the user has not chosen a name for.
  bool isAutosave() const { return autosave_; }
  // Folder for the autosave files of unnamed projects (default: the application data folder).
  QString autosaveFolder() const { return autosaveFolder_; }
  void setAutosaveFolder(const QString& folder) { autosaveFolder_ = folder; }

  QString projectName() const;
  QStringList siteNames() const;
  int siteCount() const { return static_cast<int>(project_.sites.size()); }
  int currentSiteIndex() const { return current_; }  // -1 when the project has no sites
  void setCurrentSiteIndex(int index);
  // The current site, or nullptr. Borrowers must not keep the pointer past aboutToChangeSite().
  const lodestone::SiteData* currentSite() const;
  const lodestone::SiteData* site(int index) const;
  QString currentSiteName() const;
  int fingerprintCount() const;  // of the current site

  QUndoStack* undoStack() const { return undo_; }
  // The GP maps of this project's sites (models/gp_map_store.h), shared by every page.
  GpMapStore* gpMaps() const { return gpMaps_; }

  // The project file's GP fit cache (io/project_gp_cache.h). Reading needs an open file; storing
  // writes only into a file that is already open: a cache is no reason to create an autosave, and
  // a failed write is dropped (the map is refitted next time) rather than reported as a lost edit.
  // storeGpHyper returns whether the fit is now in the file.
  std::optional<lodestone::GpHyper> cachedGpHyper(int site, lodestone::Component c, std::uint64_t inputHash) const;
  bool storeGpHyper(int site, lodestone::Component c, std::uint64_t inputHash, const lodestone::GpHyper& h);

  // The edits the undo commands make. Each one commits to the project file first (opening an
  // autosave file if there is none yet) and changes memory only when that worked; on failure it
  // returns false / 0, emits editFailed() and leaves file and memory as they were.
  // addFingerprint inserts at `row` (-1: append) and returns the new id.
  std::int64_t addFingerprint(int site, lodestone::Fingerprint fp, int row = -1);
  // Removes the fingerprint with that id; *removed and *row (if given) say what and where it was.
  bool removeFingerprint(int site, std::int64_t id, lodestone::Fingerprint* removed = nullptr, int* row = nullptr);
  bool replaceFingerprint(int site, const lodestone::Fingerprint& fp);  // by fp.id
  // Many at once (one notification): all are appended, or on failure none (the ones already
  // committed are deleted again). Returns the new ids, empty on failure.
  std::vector<std::int64_t> addFingerprints(int site, std::vector<lodestone::Fingerprint> fps);
  bool removeFingerprints(int site, const std::vector<std::int64_t>& ids);
  std::int64_t addWalk(int site, lodestone::Walk walk);
  bool removeWalk(int site, std::int64_t id);
  bool updateSite(int site, const lodestone::Site& data);  // plan, rooms, obstacles, grid; same name
  // Site-level edits (models/project_model_sites.cpp). reframeSite moves site `site` to a new plan
  // frame (scale, origin, axis): every fingerprint, walk waypoint and pose, room, obstacle and the
  // grid origin keep their plan pixels (core reframe_site), written in ONE transaction, so a
  // failure or a crash half-way leaves the file and memory in the old frame.
  bool reframeSite(int site, const lodestone::FloorPlan& frame);
  // appendSite adds a site (its geometry, no data) as the last one and makes it current;
  // removeSite deletes a site with all its data. Not undoable by themselves: addSite is.
  bool appendSite(const lodestone::Site& site);
  bool removeSite(int site);
  // The undoable "Add floor": a new empty site named `name` (trimmed), current once added. Refuses
  // an empty or taken name with *error set, and adds nothing to the undo stack then.
  bool addSite(const QString& name, QString* error = nullptr);
  static QString checkSiteName(const lodestone::Project& project, const QString& name);  // "" = usable
  int fingerprintRow(int site, std::int64_t id) const;  // -1 when absent
  // Stores a sensor calibration (not an undoable edit: it records the sensor, not the survey).
  // Returns its id, 0 on failure (editFailed emitted).
  std::int64_t addCalibration(lodestone::CalibrationRecord record);

 signals:
  // Emitted before the current site's data is replaced or another site becomes current, and
  // before every edit of the current site: item models begin their reset here and end it on
  // siteChanged(), so every model that rebuilds on siteChanged() follows the edits.
  void aboutToChangeSite();
  void siteChanged();
  void projectChanged();
  // Finer-grained: after an edit of the fingerprints or walks of site `site`.
  void fingerprintsChanged(int site);
  void walksChanged(int site);
  // An edit could not be committed (disk full, file removed, ...): the message says why.
  void editFailed(const QString& message);
  // The open file changed (opened, autosave created, Save As).
  void fileChanged(const QString& path);

 private:
  bool ensureFile();  // opens or creates the file edits go to; false (editFailed emitted) on failure
  template <typename Edit>
  bool commit(int site, Edit&& edit);
  void beginEdit(int site);
  void endEdit(int site, bool walks);

  lodestone::Project project_;
  QString filePath_;
  std::unique_ptr<lodestone::ProjectFile> file_;
  bool autosave_ = false;
  QString autosaveFolder_;
  int current_ = -1;
  QUndoStack* undo_;
  GpMapStore* gpMaps_;
};

}  // namespace lodestone::models
