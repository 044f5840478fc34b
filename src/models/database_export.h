// File > Export database...: a site's fingerprint database as CSV, JSON, GeoJSON or GeoPackage,
// through the same core code as `lodestone-cli export` (core io/db_export), with the GUI's wording
// for what can go wrong, and where to propose saving it.
#pragma once

#include <QString>

namespace lodestone::models {

class ProjectModel;

// "CSV (*.csv);;JSON (*.json);;GeoJSON (*.geojson);;GeoPackage (*.gpkg)" (translated names).
QString databaseExportFilter();
// The folder to propose: the last folder a file was saved to, else the user's documents folder
// (never the hidden folder of the autosaved demo).
QString proposedSaveFolder();
// Remembers the folder of `path` for proposedSaveFolder().
void rememberSaveFolder(const QString& path);
// "<folder>/<site name>.<ext>" for the filter chosen (the site name made safe for a file name).
QString proposedExportPath(const QString& siteName, const QString& filter);

// Writes site `site` of `project` to `path`, in the format of its extension (.csv, .json,
// .geojson, .gpkg; a path without one gets the extension of `filter`, and *writtenPath says so).
// True with *message "Exported 217 fingerprints of House to house.gpkg."; false with *error saying
// why (no geo-reference for GeoJSON, an unknown extension, a folder that cannot be written).
bool exportSiteDatabase(const ProjectModel& project, int site, const QString& path, const QString& filter,
                        QString* message, QString* error, QString* writtenPath = nullptr);

}  // namespace lodestone::models
