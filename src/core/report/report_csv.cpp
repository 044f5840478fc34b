// The report as CSV (tables and CDFs).
#include "report/report_csv.h"

#include <ostream>

#include "io/csv_writer.h"

namespace lodestone {

namespace {

struct RowKey {
  const SiteReport* site;
  const char* table;
  std::string route;
  ComponentSet set;
  bool room_known;
};

template <typename F>
void for_each_column(const EvaluationReport& rep, F f) {
  for (const SiteReport& s : rep.sites) {
    for (ComponentSet set : kAllComponentSets) {
      const auto i = static_cast<size_t>(component_set_index(set));
      f(RowKey{&s, "IX", "", set, false}, s.table_ix.columns[i], s.table_ix.errors[i], nullptr);
    }
    if (s.table_x)
      for (ComponentSet set : kAllComponentSets) {
        const auto i = static_cast<size_t>(component_set_index(set));
        f(RowKey{&s, "X", "", set, true}, s.table_x->columns[i], s.table_x->errors[i], nullptr);
      }
    for (const RouteReport& r : s.routes)
      for (bool room : {false, true})
        for (ComponentSet set : kAllComponentSets) {
          const RouteColumn& c = (room ? r.table.room_known : r.table.global)[static_cast<size_t>(component_set_index(set))];
          f(RowKey{&s, "XI", r.table.walk_name, set, room}, c.result, c.error, &r.profile);
        }
  }
}

}  // namespace

void write_report_csv(std::ostream& out, const EvaluationReport& rep) {
  write_csv_row(out, {"site", "table", "route", "components", "room_known", "protocol", "sigma_ut", "method", "every_s",
                      "fingerprints", "n", "mean_m", "median_m", "p90_m", "min_m", "max_m", "within_1m_pct",
                      "room_pct", "correlation_xyz", "note"});
  const ReportSettings& st = rep.settings;
  for_each_column(rep, [&](const RowKey& k, const std::optional<EvaluationResult>& r, const std::string& error,
                           const RouteProfile* prof) {
    std::vector<std::string> row{csv_field(k.site->name), k.table, csv_field(k.route),
                                 std::string(component_set_key(k.set)), k.room_known ? "true" : "false",
                                 k.route.empty() ? std::string(protocol_key(st.protocol)) : std::string("route"),
                                 csv_number(st.sigma_ut), std::string(estimate_method_key(st.method)),
                                 k.route.empty() ? std::string() : csv_number(st.route_every_s),
                                 std::to_string(k.site->fingerprints)};
    if (r) {
      const ErrorSummary& s = r->summary;
      row.push_back(std::to_string(s.n));
      for (double v : {s.mean_m, s.median_m, s.p90_m, s.min_m, s.max_m, s.within_1m_pct}) row.push_back(csv_number(v));
      row.push_back(s.room_pct && !k.room_known ? csv_number(*s.room_pct) : std::string());
    } else {
      for (int j = 0; j < 8; ++j) row.emplace_back();
    }
    row.push_back(prof && prof->mean_xyz_correlation ? csv_number(*prof->mean_xyz_correlation) : std::string());
    row.push_back(csv_field(r ? std::string() : error));
    write_csv_row(out, row);
  });
}

void write_report_cdf_csv(std::ostream& out, const EvaluationReport& rep) {
  write_csv_row(out, {"site", "table", "route", "components", "room_known", "error_m", "cumulative_fraction"});
  for_each_column(rep, [&](const RowKey& k, const std::optional<EvaluationResult>& r, const std::string&,
                           const RouteProfile*) {
    if (!r) return;
    const std::vector<double> sorted = r->sorted_errors();
    for (size_t i = 0; i < sorted.size(); ++i)
      write_csv_row(out, {csv_field(k.site->name), k.table, csv_field(k.route), std::string(component_set_key(k.set)),
                          k.room_known ? "true" : "false", csv_number(sorted[i]),
                          csv_number(static_cast<double>(i + 1) / static_cast<double>(sorted.size()))});
  });
}

}  // namespace lodestone
