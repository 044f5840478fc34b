// The evaluation report as a QTextDocument (HTML tables, chart and map images as document
// resources) and its PDF export through QPdfWriter. Shared by lodestone-cli `report` and the GUI's
// Report page; Qt Gui only. Every table and figure carries its settings in its caption: components,
// sigma, protocol (or route), estimate method, database (site, fingerprint count) and route name.
#pragma once

#include <QImage>
#include <QString>
#include <QTextDocument>

#include "report/evaluation_report.h"

namespace lodestone::report {

QString set_label(ComponentSet set, bool tilt);  // "F", "H, Z" / "H', Z'", "X', Y', Z'"
// "sigma 2.00 µT, protocol loo, estimate mean, database House (214 fingerprints)"
QString settings_label(const EvaluationReport& report, const SiteReport& site);
QString number_m(double v);    // metres as printed in the report tables: two decimals
QString number_pct(double v);  // percentages: one decimal

// Figure images (the same ones the document embeds), for pages that show them alone.
QImage cdf_figure(const SiteReport& site, const FeasibilityTable& table, const QString& caption);
QImage route_cdf_figure(const SiteReport& site, const RouteReport& route, const QString& caption);
QImage profile_figure(const RouteReport& route, Component c, const QString& caption);
// Figure 16 for the most informative set that has a result (X'Y'Z', else H/Z, else F); null when none.
QImage route_map_figure(const SiteData& site, const RouteReport& route);

// Fills doc (cleared first) with the whole report. project must be the one the report was built from.
void build_report_document(QTextDocument& doc, const EvaluationReport& report, const Project& project);

// Writes an A4 PDF. Returns false with *error set when the file cannot be written.
bool write_report_pdf(const EvaluationReport& report, const Project& project, const QString& path,
                      QString* error = nullptr);

}  // namespace lodestone::report
