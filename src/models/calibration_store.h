// CalibrationStore: where a sensor's calibration is kept and found again. Saved to the project
// (ProjectModel::addCalibration commits it to the project file at once) and to the application
// settings per sensor id, so a sensor stays calibrated across projects. It installs
// itself as the SourceManager's calibration lookup: the project's latest record for the sensor
// wins, else the settings'.
#pragma once

#include <optional>

#include <QObject>
#include <QPointer>
#include <QString>

#include "survey/project.h"

namespace lodestone::models {

class ProjectModel;
class SourceManager;

class CalibrationStore : public QObject {
  Q_OBJECT

 public:
  // Either pointer may be null (no project, or no sensor to hook); both are borrowed.
  CalibrationStore(ProjectModel* project, SourceManager* sources, QObject* parent = nullptr);
  ~CalibrationStore() override;  // removes its lookup from the SourceManager

  // The latest record for `sensorId`: the project's newest, else the settings'.
  std::optional<lodestone::CalibrationRecord> find(const QString& sensorId) const;
  std::optional<lodestone::CalibrationRecord> fromProject(const QString& sensorId) const;
  // QSettings group "calibrations/<sensor id, percent-encoded>" of the default QSettings().
  static std::optional<lodestone::CalibrationRecord> fromSettings(const QString& sensorId);
  static void writeSettings(const lodestone::CalibrationRecord& record);

  // Writes `record` to the project (and its file) and the settings, then makes it the
  // SourceManager's calibration if it is for the active sensor; sets record.id. On a project-file
  // error nothing is changed (settings included) and *error says why. Without a project: settings only.
  bool save(lodestone::CalibrationRecord& record, QString* error = nullptr);

 signals:
  void saved(const lodestone::CalibrationRecord& record);

 private:
  void refreshSourceCalibration();

  QPointer<ProjectModel> project_;
  QPointer<SourceManager> sources_;
};

}  // namespace lodestone::models
