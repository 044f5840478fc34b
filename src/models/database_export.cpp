// The GUI's database export over core io/db_export: format by extension, GUI-worded errors.
#include "database_export.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>

#include <exception>
#include <filesystem>

#include "io/db_export.h"
#include "io/io_error.h"
#include "project_model.h"

namespace lodestone::models {

namespace {

constexpr const char* kFolderKey = "paths/lastSaveFolder";

QString extensionOfFilter(const QString& filter) {
  const QRegularExpressionMatch m = QRegularExpression(QStringLiteral(R"(\*\.(\w+))")).match(filter);
  return m.hasMatch() ? m.captured(1) : QStringLiteral("csv");
}

void set(QString* out, const QString& text) {
  if (out) *out = text;
}

}  // namespace

QString databaseExportFilter() {
  return QCoreApplication::translate("DatabaseExport", "CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)");
}

QString proposedSaveFolder() {
  const QString last = QSettings().value(QLatin1String(kFolderKey)).toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  return docs.isEmpty() ? QDir::homePath() : docs;
}

void rememberSaveFolder(const QString& path) {
  QSettings().setValue(QLatin1String(kFolderKey), QFileInfo(path).absolutePath());
}

QString proposedExportPath(const QString& siteName, const QString& filter) {
  QString stem = siteName.trimmed();
  stem.replace(QRegularExpression(QStringLiteral(R"([/\\:*?"<>|]+)")), QStringLiteral("_"));
  if (stem.isEmpty()) stem = QCoreApplication::translate("DatabaseExport", "fingerprints");
  return QDir(proposedSaveFolder()).filePath(stem + QLatin1Char('.') + extensionOfFilter(filter));
}

bool exportSiteDatabase(const ProjectModel& project, int site, const QString& path, const QString& filter,
                        QString* message, QString* error, QString* writtenPath) {
  const auto& sites = project.project().sites;
  if (site < 0 || site >= static_cast<int>(sites.size())) {
    set(error, QCoreApplication::translate("DatabaseExport", "No site is open."));
    return false;
  }
  QString target = path;
  if (QFileInfo(target).suffix().isEmpty()) target += QLatin1Char('.') + extensionOfFilter(filter);
  set(writtenPath, target);
  const std::filesystem::path file = target.toStdString();
  const auto format = export_format_for_path(file);
  if (!format) {
    set(error, QCoreApplication::translate("DatabaseExport", "%1: choose a file ending in .csv, .json, .geojson or .gpkg.").arg(QFileInfo(target).fileName()));
    return false;
  }
  const SiteData& sd = sites[static_cast<std::size_t>(site)];
  try {
    export_site(file, sd, *format);
  } catch (const GeoReferenceRequired&) {
    set(error, QCoreApplication::translate("DatabaseExport", "%1 has no geo-reference, and GeoJSON coordinates are longitude and latitude. "
                           "Set one on the Floor plan page (Geo-reference\u2026), or export as GeoPackage, "
                           "which keeps the site's metres.")
                   .arg(QString::fromStdString(sd.site.name)));
    return false;
  } catch (const std::exception& e) {
    set(error, QString::fromStdString(e.what()));
    return false;
  }
  rememberSaveFolder(target);
  const int n = static_cast<int>(sd.fingerprints.size());
  const QString site_name = QString::fromStdString(sd.site.name), shown = QDir::toNativeSeparators(target);
  set(message, n == 1 ? QCoreApplication::translate("DatabaseExport", "Exported 1 fingerprint of %1 to %2.").arg(site_name, shown)
                      : QCoreApplication::translate("DatabaseExport", "Exported %1 fingerprints of %2 to %3.")
                            .arg(n)
                            .arg(site_name, shown));
  return true;
}

}  // namespace lodestone::models
