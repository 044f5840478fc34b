// Text and JSON layouts of evaluation results: the paper's Table IX/X/XI layout (rows mean, median,
// p90, min, max, < 1 m, room; one column per component set) and the JSON error summary whose keys
// (n, mean_m, median_m, p90_m, min_m, max_m, within_1m_pct, room_pct) other tools rely on.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "fingerprint/evaluation.h"
#include "io/json_writer.h"

namespace lodestone::cli {

struct TableColumn {
  std::string title;
  ErrorSummary summary;
};

void print_table(std::ostream& out, const std::string& caption, const std::vector<TableColumn>& columns);
// Writes the summary keys into an object that is already open.
void write_summary(JsonWriter& w, const ErrorSummary& s);
// The empirical CDF: sorted errors, thinned to at most max_points evenly spaced quantiles.
void write_cdf(JsonWriter& w, const std::vector<double>& sorted_errors, size_t max_points = 200);
std::string set_title(ComponentSet s);  // "F", "H,Z", "X,Y,Z"

// The results of evaluate and localize in their JSON layout: with one component set (--components
// given) its summary keys and "cdf" at the top level of the open object, else one object per set
// under "results" ("f", "hz", "xyz"), each with its summary and "cdf".
void write_results(JsonWriter& w, bool single_set, const std::vector<EvaluationResult>& results);
// One table column per component set.
std::vector<TableColumn> table_columns(const std::vector<EvaluationResult>& results);

}  // namespace lodestone::cli
