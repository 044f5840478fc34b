// Table layout and JSON summaries for evaluate, localize and demo.
#include "cli_tables.h"

#include <cstdio>

namespace lodestone::cli {

std::string set_title(ComponentSet s) {
  switch (s) {
    case ComponentSet::F: return "F";
    case ComponentSet::HZ: return "H,Z";
    case ComponentSet::XYZ: return "X,Y,Z";
  }
  return "F";
}

void print_table(std::ostream& out, const std::string& caption, const std::vector<TableColumn>& columns) {
  out << caption << "\n";
  char buf[64];
  auto row = [&](const char* label, auto get) {
    std::snprintf(buf, sizeof buf, "  %-12s", label);
    out << buf;
    for (const auto& c : columns) {
      const std::string cell = get(c.summary);
      std::snprintf(buf, sizeof buf, "%9s", cell.c_str());
      out << buf;
    }
    out << "\n";
  };
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return std::string(b);
  };
  std::snprintf(buf, sizeof buf, "  %-12s", "");
  out << buf;
  for (const auto& c : columns) {
    std::snprintf(buf, sizeof buf, "%9s", c.title.c_str());
    out << buf;
  }
  out << "\n";
  row("mean [m]", [&](const ErrorSummary& s) { return num(s.mean_m); });
  row("median [m]", [&](const ErrorSummary& s) { return num(s.median_m); });
  row("p90 [m]", [&](const ErrorSummary& s) { return num(s.p90_m); });
  row("min [m]", [&](const ErrorSummary& s) { return num(s.min_m); });
  row("max [m]", [&](const ErrorSummary& s) { return num(s.max_m); });
  row("< 1 m [%]", [&](const ErrorSummary& s) { return num(s.within_1m_pct); });
  row("room [%]", [&](const ErrorSummary& s) { return s.room_pct ? num(*s.room_pct) : std::string("-"); });
  row("n", [&](const ErrorSummary& s) { return std::to_string(s.n); });
}

void write_summary(JsonWriter& w, const ErrorSummary& s) {
  w.key("n").value(s.n);
  w.key("mean_m").value(s.mean_m);
  w.key("median_m").value(s.median_m);
  w.key("p90_m").value(s.p90_m);
  w.key("min_m").value(s.min_m);
  w.key("max_m").value(s.max_m);
  w.key("within_1m_pct").value(s.within_1m_pct);
  w.key("room_pct");
  if (s.room_pct)
    w.value(*s.room_pct);
  else
    w.null();
}

void write_cdf(JsonWriter& w, const std::vector<double>& sorted, size_t max_points) {
  w.begin_array();
  const size_t n = sorted.size();
  const size_t k = std::min(n, max_points);
  for (size_t j = 0; j < k; ++j) {
    const size_t i = k == n ? j : (j * (n - 1)) / (k - 1 == 0 ? 1 : k - 1);
    w.begin_array().value(sorted[i]).value(static_cast<double>(i + 1) / static_cast<double>(n)).end_array();
  }
  w.end_array();
}

void write_results(JsonWriter& w, bool single_set, const std::vector<EvaluationResult>& results) {
  if (single_set) {
    w.key("components").value(component_set_key(results.front().params.model.components));
    write_summary(w, results.front().summary);
    w.key("cdf");
    write_cdf(w, results.front().sorted_errors());
    return;
  }
  w.key("results").begin_object();
  for (const auto& r : results) {
    w.key(component_set_key(r.params.model.components)).begin_object();
    write_summary(w, r.summary);
    w.key("cdf");
    write_cdf(w, r.sorted_errors());
    w.end_object();
  }
  w.end_object();
}

std::vector<TableColumn> table_columns(const std::vector<EvaluationResult>& results) {
  std::vector<TableColumn> cols;
  for (const auto& r : results) cols.push_back({set_title(r.params.model.components), r.summary});
  return cols;
}

}  // namespace lodestone::cli
