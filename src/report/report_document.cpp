// HTML layout of the report, its figures as document resources, and the paged PDF.
#include "report_document.h"

#include <QCoreApplication>
#include <QFile>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QUrl>

#include "line_chart_image.h"
#include "site_map_image.h"

namespace lodestone::report {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("lodestone::report", text); }
QString qs(const std::string& s) { return QString::fromStdString(s); }
QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<int>(s.size())); }
QString esc(const QString& s) { return s.toHtmlEscaped(); }

const QColor kSetColours[3] = {QColor(0, 150, 60), QColor(30, 90, 200), QColor(210, 40, 40)};  // the paper's green, blue, red

ChartSeries cdf_series(const EvaluationResult& r, const QString& name, const QColor& colour, Qt::PenStyle style) {
  ChartSeries s{name, colour, style, {}, true};
  const std::vector<double> e = r.sorted_errors();
  for (size_t i = 0; i < e.size(); ++i) s.points.emplace_back(e[i], 100.0 * static_cast<double>(i + 1) / static_cast<double>(e.size()));
  return s;
}

LineChart cdf_chart(const QString& caption) {
  LineChart c;
  c.title = caption;
  c.x_label = tr("Error [m]");
  c.y_label = tr("Test positions [%]");
  c.y_min = 0.0;
  c.y_max = 100.0;
  return c;
}

// The rows every table shows, in the paper's order plus median, p90 and n.
struct RowSpec {
  const char* label;
  QString (*cell)(const ErrorSummary&, bool room_known);
};
const RowSpec kRows[] = {
    {"mean [m]", [](const ErrorSummary& s, bool) { return number_m(s.mean_m); }},
    {"median [m]", [](const ErrorSummary& s, bool) { return number_m(s.median_m); }},
    {"p90 [m]", [](const ErrorSummary& s, bool) { return number_m(s.p90_m); }},
    {"min [m]", [](const ErrorSummary& s, bool) { return number_m(s.min_m); }},
    {"max [m]", [](const ErrorSummary& s, bool) { return number_m(s.max_m); }},
    {"< 1 m [%]", [](const ErrorSummary& s, bool) { return number_pct(s.within_1m_pct); }},
    {"room [%]", [](const ErrorSummary& s, bool room_known) {
       return room_known ? QStringLiteral("N/A") : s.room_pct ? number_pct(*s.room_pct) : QStringLiteral("-");
     }},
    {"n", [](const ErrorSummary& s, bool) { return QString::number(s.n); }},
};

struct TableCol {
  QString title;
  const EvaluationResult* result;  // nullptr: no result
  QString error;
  bool room_known;
};

QString html_table(const QString& caption, const std::vector<TableCol>& cols, const QString& group_header = {}) {
  QString h = QStringLiteral("<p class='cap'><b>%1</b></p>").arg(esc(caption));
  h += QStringLiteral("<table border='1' cellspacing='0' cellpadding='3'>");
  if (!group_header.isEmpty()) h += group_header;
  h += QStringLiteral("<tr><th>%1</th>").arg(esc(tr("Properties")));
  for (const auto& c : cols) h += QStringLiteral("<th>%1</th>").arg(esc(c.title));
  h += QStringLiteral("</tr>");
  for (const RowSpec& r : kRows) {
    h += QStringLiteral("<tr><td>%1</td>").arg(esc(tr(r.label)));
    for (const auto& c : cols)
      h += QStringLiteral("<td align='right'>%1</td>").arg(c.result ? esc(r.cell(c.result->summary, c.room_known)) : QStringLiteral("-"));
    h += QStringLiteral("</tr>");
  }
  h += QStringLiteral("</table>");
  for (const auto& c : cols)
    if (!c.result && !c.error.isEmpty())
      h += QStringLiteral("<p class='note'>%1: %2</p>").arg(esc(c.title), esc(c.error));
  return h;
}

QString img(QTextDocument& doc, const QString& name, const QImage& image, int width) {
  if (image.isNull()) return {};
  const QUrl url(QStringLiteral("lodestone://figure/%1").arg(name));
  doc.addResource(QTextDocument::ImageResource, url, image);
  const int height = image.width() > 0 ? width * image.height() / image.width() : width;
  return QStringLiteral("<p><img src='%1' width='%2' height='%3'></p>").arg(url.toString()).arg(width).arg(height);
}

// The column with the lowest mean error: a hand-held route that turns makes X', Y' record the
// heading, so three components are not always the best set; the caption names the one drawn.
const EvaluationResult* best_route_result(const std::array<RouteColumn, 3>& cols) {
  const EvaluationResult* best = nullptr;
  for (const RouteColumn& c : cols)
    if (c.result && (!best || c.result->summary.mean_m < best->summary.mean_m)) best = &*c.result;
  return best;
}

}  // namespace

QString set_label(ComponentSet set, bool tilt) {
  switch (set) {
    case ComponentSet::F: return QStringLiteral("F");
    case ComponentSet::HZ: return tilt ? QStringLiteral("H, Z") : QStringLiteral("H', Z'");
    case ComponentSet::XYZ: return QStringLiteral("X', Y', Z'");
  }
  return {};
}

QString number_m(double v) { return QLocale().toString(v, 'f', 2); }
QString number_pct(double v) { return QLocale().toString(v, 'f', 1); }

QString settings_label(const EvaluationReport& rep, const SiteReport& site) {
  return tr("sigma %1 \u00b5T, protocol %2, estimate %3, database %4 (%5 fingerprints)")
      .arg(QLocale().toString(rep.settings.sigma_ut, 'f', 2))
      .arg(qs(protocol_key(rep.settings.protocol)), qs(estimate_method_key(rep.settings.method)), qs(site.name))
      .arg(site.fingerprints);
}

QImage cdf_figure(const SiteReport& site, const FeasibilityTable& t, const QString& caption) {
  LineChart c = cdf_chart(caption);
  for (ComponentSet set : kAllComponentSets) {
    const auto i = static_cast<size_t>(component_set_index(set));
    if (t.columns[i]) c.series.push_back(cdf_series(*t.columns[i], set_label(set, site.tilt), kSetColours[i], Qt::SolidLine));
  }
  return render_line_chart(c, QSize(1000, 560));
}

QImage route_cdf_figure(const SiteReport& site, const RouteReport& r, const QString& caption) {
  LineChart c = cdf_chart(caption);
  for (bool room : {false, true})
    for (ComponentSet set : kAllComponentSets) {
      const auto i = static_cast<size_t>(component_set_index(set));
      const RouteColumn& col = (room ? r.table.room_known : r.table.global)[i];
      if (!col.result) continue;
      const QString name = room ? tr("%1, room known").arg(set_label(set, site.tilt)) : set_label(set, site.tilt);
      c.series.push_back(cdf_series(*col.result, name, kSetColours[i], room ? Qt::DashLine : Qt::SolidLine));
    }
  return render_line_chart(c, QSize(1000, 560));
}

QImage profile_figure(const RouteReport& r, Component comp, const QString& caption) {
  LineChart c;
  c.title = caption;
  c.x_label = tr("Distance along the route [m]");
  c.y_label = tr("%1 [\u00b5T]").arg(qs(component_name(comp)));
  c.fit_x_min = true;
  std::vector<double> along, route, fp;
  r.profile.series(comp, along, route, fp);
  ChartSeries a{tr("route"), QColor(30, 90, 200), Qt::SolidLine, {}, false};
  ChartSeries b{tr("fingerprint"), QColor(210, 40, 40), Qt::SolidLine, {}, false};
  for (size_t i = 0; i < along.size(); ++i) {
    a.points.emplace_back(along[i], route[i]);
    b.points.emplace_back(along[i], fp[i]);
  }
  c.series = {a, b};
  return render_line_chart(c, QSize(1000, 480));
}

QImage route_map_figure(const SiteData& sd, const RouteReport& r) {
  const EvaluationResult* g = best_route_result(r.table.global);
  if (!g) return {};
  const EvaluationResult* k = nullptr;  // the same set with the room known
  for (const RouteColumn& c : r.table.room_known)
    if (c.result && c.result->params.model.components == g->params.model.components) k = &*c.result;
  bool tilt = !sd.fingerprints.empty();
  for (const Fingerprint& f : sd.fingerprints) tilt = tilt && has_tilt(f.mean);
  const QString set = set_label(g->params.model.components, tilt);
  RouteOverlay og{g->truth, g->estimates};
  SiteMapOptions o;
  o.route = &og;
  o.title = tr("%1, %2: room unknown").arg(qs(r.table.walk_name), set);
  const QImage left = render_site_map(sd, o);
  if (!k) return left;
  RouteOverlay ok{k->truth, k->estimates};
  o.route = &ok;
  o.title = tr("%1: room known").arg(set);
  return side_by_side(left, render_site_map(sd, o));
}

void build_report_document(QTextDocument& doc, const EvaluationReport& rep, const Project& project) {
  doc.clear();
  doc.setDefaultStyleSheet(QStringLiteral("p.cap { margin-top: 10px; } p.note { color: #804000; } "
                                          "th { background-color: #e8e8e8; } td, th { padding: 2px 6px; }"));
  const ReportSettings& st = rep.settings;
  QString h = QStringLiteral("<h1>%1</h1>").arg(esc(tr("Lodestone evaluation report")));
  h += QStringLiteral("<p>%1</p>").arg(esc(tr("Project: %1").arg(rep.project_name.empty() ? tr("(unnamed)") : qs(rep.project_name))));
  h += QStringLiteral("<p>%1</p>")
           .arg(esc(tr("Algorithm 1 with the Gaussian kernel exp(-(z - z_db)^2 / (2 sigma^2)); sigma %1 \u00b5T; "
                       "feasibility protocol %2 (%3); estimate %4; route points every %5.")
                        .arg(QLocale().toString(st.sigma_ut, 'f', 2))
                        .arg(qs(protocol_key(st.protocol)),
                             st.protocol == Protocol::LeaveOneOut
                                 ? tr("each test fingerprint left out of the database")
                                 : tr("each test fingerprint kept in the database, as the paper"),
                             qs(estimate_method_key(st.method)),
                             st.route_every_s > 0 ? tr("%1 s").arg(st.route_every_s) : tr("sample"))));
  int fig = 0;
  for (const SiteReport& s : rep.sites) {
    const SiteData& sd = project.sites.at(s.site_index);
    const QString settings = settings_label(rep, s);
    h += QStringLiteral("<h2>%1</h2>").arg(esc(tr("Site %1").arg(qs(s.name))));
    const QString hz = s.tilt ? tr("tilt-compensated") : tr("in the sensor frame (H', Z')");
    const QString counts = s.rooms == 1 ? tr("%1 fingerprints in 1 room; H and Z are %2.").arg(s.fingerprints).arg(hz)
                           : s.rooms == 0 ? tr("%1 fingerprints, no rooms marked; H and Z are %2.").arg(s.fingerprints).arg(hz)
                                          : tr("%1 fingerprints in %2 rooms; H and Z are %3.")
                                                .arg(s.fingerprints)
                                                .arg(s.rooms)
                                                .arg(hz);
    h += QStringLiteral("<p>%1</p>").arg(esc(counts));
    try {
      SiteMapOptions mo;
      mo.title = tr("%1: F cell map").arg(qs(s.name));
      h += img(doc, QStringLiteral("map-%1").arg(fig), render_site_map(sd, mo), 520);
      h += QStringLiteral("<p class='cap'>%1</p>").arg(esc(tr("Figure %1. Heatmap of F [\u00b5T], database %2 (%3 fingerprints), "
                                                                "slashed cells unsurveyed.").arg(++fig).arg(qs(s.name)).arg(s.fingerprints)));
    } catch (const std::exception& e) {
      h += QStringLiteral("<p class='note'>%1</p>").arg(esc(qs(std::string(e.what()))));
    }
    for (const FeasibilityTable* t : {&s.table_ix, s.table_x ? &*s.table_x : nullptr}) {
      if (!t) {
        h += QStringLiteral("<p class='note'>%1</p>").arg(esc(tr("No Table X for %1: %2.").arg(qs(s.name), qs(s.table_x_note))));
        continue;
      }
      std::vector<TableCol> cols;
      for (ComponentSet set : kAllComponentSets) {
        const auto i = static_cast<size_t>(component_set_index(set));
        cols.push_back({set_label(set, s.tilt), t->columns[i] ? &*t->columns[i] : nullptr, qs(t->errors[i]), t->room_known});
      }
      const QString which = t->room_known ? tr("Table X") : tr("Table IX");
      const QString room = t->room_known ? tr("room known") : tr("room unknown");
      h += html_table(tr("%1. %2, %3: components F | %4 | %5; %6.")
                          .arg(which, qs(s.name), room, set_label(ComponentSet::HZ, s.tilt), set_label(ComponentSet::XYZ, s.tilt), settings),
                      cols);
      h += img(doc, QStringLiteral("cdf-%1").arg(fig), cdf_figure(s, *t, tr("CDF of the error, %1, %2").arg(qs(s.name), room)), 520);
      h += QStringLiteral("<p class='cap'>%1</p>")
               .arg(esc(tr("Figure %1. Cumulative distribution of the error (%2, %3): green F, blue %4, red %5; %6.")
                            .arg(++fig).arg(which, room, set_label(ComponentSet::HZ, s.tilt), set_label(ComponentSet::XYZ, s.tilt), settings)));
    }
    for (const RouteReport& r : s.routes) {
      const QString route = qs(r.table.walk_name);
      const QString rsettings =
          tr("route %1, sigma %2 \u00b5T, estimate %3, points every %4, database %5 (%6 fingerprints)")
              .arg(route)
              .arg(QLocale().toString(st.sigma_ut, 'f', 2))
              .arg(qs(estimate_method_key(st.method)),
                   st.route_every_s > 0 ? tr("%1 s").arg(st.route_every_s) : tr("sample"), qs(s.name))
              .arg(s.fingerprints);
      std::vector<TableCol> cols;
      for (bool room : {false, true})
        for (ComponentSet set : kAllComponentSets) {
          const RouteColumn& c = (room ? r.table.room_known : r.table.global)[static_cast<size_t>(component_set_index(set))];
          cols.push_back({set_label(set, s.tilt), c.result ? &*c.result : nullptr,
                          (room ? tr("room known, %1") : tr("global, %1")).arg(qs(c.error)), room});
        }
      const QString groups = QStringLiteral("<tr><th></th><th colspan='3'>%1</th><th colspan='3'>%2</th></tr>")
                                 .arg(esc(tr("Global")), esc(tr("Room known")));
      h += html_table(tr("Table XI. Route estimation, %1.").arg(rsettings), cols, groups);
      if (r.tracking) {
        const RouteTracking& t = *r.tracking;
        const QString odometry = t.odometry == "pdr" ? tr("steps detected on the walk's accelerometer (PDR)")
                                                     : tr("simulated from the ground truth with drift (truth-noise)");
        const std::vector<TableCol> tcols = {{tr("Tracking"), &t.tracking, {}, false},
                                             {tr("Dead reckoning"), &t.dead_reckoning, {}, false}};
        h += html_table(tr("Tracking of route %1: particle filter on the F map (%2) from the true start, odometry %3; "
                           "%4 lost events; errors every 1 s, beside the odometry alone.")
                            .arg(route, qs(t.map), odometry)
                            .arg(t.lost_events),
                        tcols);
      } else if (!r.tracking_note.empty()) {
        h += QStringLiteral("<p class='note'>%1</p>").arg(esc(tr("Route %1 not tracked: %2").arg(route, qs(r.tracking_note))));
      }
      h += img(doc, QStringLiteral("route-cdf-%1").arg(fig), route_cdf_figure(s, r, tr("CDF of the route error, %1").arg(route)), 520);
      h += QStringLiteral("<p class='cap'>%1</p>")
               .arg(esc(tr("Figure %1. Cumulative distribution of the route error; solid global, dashed room known; %2.")
                            .arg(++fig).arg(rsettings)));
      h += img(doc, QStringLiteral("route-map-%1").arg(fig), route_map_figure(sd, r), 620);
      h += QStringLiteral("<p class='cap'>%1</p>")
               .arg(esc(tr("Figure %1. True route (blue) and estimated route (green) over the F map, for the component "
                           "set with the lowest global mean error (named above the maps); left room unknown, right room known; %2.").arg(++fig).arg(rsettings)));
      const auto corr = [&](Component c) {
        const auto& v = r.profile.correlation[static_cast<size_t>(c)];
        return v ? QLocale().toString(*v, 'f', 2) : QStringLiteral("-");
      };
      const QString rtext =
          tr("correlation route vs fingerprint: X' %1, Y' %2, Z' %3, F %4; mean of X', Y', Z' %5 "
             "(the paper: 0.93); %6 route points within one grid cell of a fingerprint, %7 farther")
              .arg(corr(Component::Xs), corr(Component::Ys), corr(Component::Zs), corr(Component::F),
                   r.profile.mean_xyz_correlation ? QLocale().toString(*r.profile.mean_xyz_correlation, 'f', 2)
                                                  : QStringLiteral("-"))
              .arg(r.profile.points.size())
              .arg(r.profile.skipped_far);
      for (Component c : {Component::Xs, Component::F}) {
        h += img(doc, QStringLiteral("profile-%1-%2").arg(fig).arg(static_cast<int>(c)),
                 profile_figure(r, c, tr("%1 along %2 and at the same fingerprints").arg(qs(component_name(c)), route)), 520);
        h += QStringLiteral("<p class='cap'>%1</p>")
                 .arg(esc(tr("Figure %1. %2 along the route and the fingerprint at the same positions; %3; %4.")
                              .arg(++fig).arg(qs(component_name(c)), rtext, rsettings)));
      }
    }
  }
  doc.setHtml(h);
}

bool write_report_pdf(const EvaluationReport& rep, const Project& project, const QString& path, QString* error) {
  QFile probe(path);
  if (!probe.open(QIODevice::WriteOnly)) {
    if (error) *error = tr("cannot write %1: %2").arg(path, probe.errorString());
    return false;
  }
  probe.close();
  QTextDocument doc;
  build_report_document(doc, rep, project);
  QPdfWriter pdf(path);
  pdf.setPageSize(QPageSize(QPageSize::A4));
  pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
  pdf.setResolution(300);
  pdf.setTitle(tr("Lodestone evaluation report"));
  pdf.setCreator(QStringLiteral("Lodestone"));
  doc.print(&pdf);
  if (QFile(path).size() == 0) {
    if (error) *error = tr("writing %1 failed").arg(path);
    return false;
  }
  return true;
}

}  // namespace lodestone::report
