// CalibrationStore: project and QSettings storage of calibration records, and the SourceManager hook.
#include "calibration_store.h"

#include <QSettings>
#include <QUrl>
#include <QVariant>

#include "project_model.h"
#include "source_manager.h"

namespace lodestone::models {

namespace {

QString settingsGroup(const QString& sensorId) {
  // Sensor ids hold '/' and ':' ("serial:/dev/ttyACM0"); QSettings would read '/' as nesting.
  return QStringLiteral("calibrations/") + QString::fromLatin1(QUrl::toPercentEncoding(sensorId));
}

QVariantList doubles(const double* v, int n) {
  QVariantList out;
  for (int i = 0; i < n; ++i) out << v[i];
  return out;
}

bool readDoubles(const QVariant& v, double* out, int n) {
  const QVariantList list = v.toList();
  if (list.size() != n) return false;
  for (int i = 0; i < n; ++i) {
    bool ok = false;
    out[i] = list[i].toDouble(&ok);
    if (!ok) return false;
  }
  return true;
}

}  // namespace

CalibrationStore::CalibrationStore(ProjectModel* project, SourceManager* sources, QObject* parent)
    : QObject(parent), project_(project), sources_(sources) {
  if (sources_) {
    sources_->setCalibrationLookup([this](const QString& id) { return find(id); });
    sources_->reloadCalibration();
  }
  if (project_ && sources_)
    connect(project_, &ProjectModel::projectChanged, this, &CalibrationStore::refreshSourceCalibration);
}

CalibrationStore::~CalibrationStore() {
  if (sources_) sources_->setCalibrationLookup({});
}

std::optional<CalibrationRecord> CalibrationStore::fromProject(const QString& sensorId) const {
  if (!project_) return std::nullopt;
  const std::string id = sensorId.toStdString();
  const CalibrationRecord* best = nullptr;
  for (const CalibrationRecord& r : project_->project().calibrations)
    if (r.sensor_id == id && (!best || r.date >= best->date)) best = &r;  // the newest; later rows win ties
  if (!best) return std::nullopt;
  return *best;
}

std::optional<CalibrationRecord> CalibrationStore::find(const QString& sensorId) const {
  if (sensorId.isEmpty()) return std::nullopt;
  if (auto r = fromProject(sensorId)) return r;
  return fromSettings(sensorId);
}

std::optional<CalibrationRecord> CalibrationStore::fromSettings(const QString& sensorId) {
  QSettings s;
  s.beginGroup(settingsGroup(sensorId));
  if (!s.contains(QStringLiteral("offset"))) return std::nullopt;
  CalibrationRecord r;
  r.sensor_id = sensorId.toStdString();
  r.model = s.value(QStringLiteral("model")).toString().toStdString();
  double offset[3];
  if (!readDoubles(s.value(QStringLiteral("offset")), offset, 3) ||
      !readDoubles(s.value(QStringLiteral("matrix")), r.matrix.data(), 9))
    return std::nullopt;  // damaged or hand-edited: better uncalibrated than a wrong offset
  r.offset = Vec3(offset[0], offset[1], offset[2]);
  r.field_strength_ut = s.value(QStringLiteral("field_ut")).toDouble();
  r.fit_error_pct = s.value(QStringLiteral("fit_error_pct")).toDouble();
  r.gaps_pct = s.value(QStringLiteral("gaps_pct"), r.gaps_pct).toDouble();
  r.variance_pct = s.value(QStringLiteral("variance_pct"), r.variance_pct).toDouble();
  r.wobble_pct = s.value(QStringLiteral("wobble_pct"), r.wobble_pct).toDouble();
  r.residual_rms_ut = s.value(QStringLiteral("residual_rms_ut"), r.residual_rms_ut).toDouble();
  r.date = s.value(QStringLiteral("date")).toDouble();
  r.sample_count = s.value(QStringLiteral("sample_count")).toInt();
  r.model_key = s.value(QStringLiteral("model_key")).toString().toStdString();
  r.model_reason = s.value(QStringLiteral("model_reason")).toString().toStdString();
  r.accepted = s.value(QStringLiteral("accepted")).toBool();
  const QVariantList known = s.value(QStringLiteral("offset_known")).toList();
  for (int k = 0; k < 3 && known.size() == 3; ++k) r.offset_known[static_cast<std::size_t>(k)] = known[k].toBool();
  r.soft_iron_heading_only = s.value(QStringLiteral("soft_iron_heading_only")).toBool();
  if (r.model != "hard-iron" && r.model != "hard+soft") return std::nullopt;
  return r;
}

void CalibrationStore::writeSettings(const CalibrationRecord& r) {
  QSettings s;
  s.beginGroup(settingsGroup(QString::fromStdString(r.sensor_id)));
  s.setValue(QStringLiteral("model"), QString::fromStdString(r.model));
  s.setValue(QStringLiteral("offset"), doubles(r.offset.data(), 3));
  s.setValue(QStringLiteral("matrix"), doubles(r.matrix.data(), 9));
  s.setValue(QStringLiteral("field_ut"), r.field_strength_ut);
  s.setValue(QStringLiteral("fit_error_pct"), r.fit_error_pct);
  s.setValue(QStringLiteral("gaps_pct"), r.gaps_pct);
  s.setValue(QStringLiteral("variance_pct"), r.variance_pct);
  s.setValue(QStringLiteral("wobble_pct"), r.wobble_pct);
  s.setValue(QStringLiteral("residual_rms_ut"), r.residual_rms_ut);
  s.setValue(QStringLiteral("date"), r.date);
  s.setValue(QStringLiteral("sample_count"), r.sample_count);
  s.setValue(QStringLiteral("model_key"), QString::fromStdString(r.model_key));
  s.setValue(QStringLiteral("model_reason"), QString::fromStdString(r.model_reason));
  s.setValue(QStringLiteral("accepted"), r.accepted);
  s.setValue(QStringLiteral("offset_known"),
             QVariantList{r.offset_known[0], r.offset_known[1], r.offset_known[2]});
  s.setValue(QStringLiteral("soft_iron_heading_only"), r.soft_iron_heading_only);
  s.endGroup();
  s.sync();
}

bool CalibrationStore::save(CalibrationRecord& record, QString* error) {
  if (project_) {
    QString why;
    const auto failed = connect(project_, &ProjectModel::editFailed, this, [&why](const QString& m) { why = m; });
    const std::int64_t id = project_->addCalibration(record);
    disconnect(failed);
    if (id == 0) {
      if (error) *error = why.isEmpty() ? tr("The calibration could not be stored in the project.") : why;
      return false;
    }
    record.id = id;
  }
  writeSettings(record);
  refreshSourceCalibration();
  emit saved(record);
  return true;
}

void CalibrationStore::refreshSourceCalibration() {
  if (sources_) sources_->reloadCalibration();
}

}  // namespace lodestone::models
