// CSV export of the evaluation report: one row per table column (Tables IX, X and XI with their
// settings on every row, so a spreadsheet filter never loses which run a number came from), and the
// error CDFs in long form (one row per test point).
#pragma once

#include <iosfwd>

#include "report/evaluation_report.h"

namespace lodestone {

// Columns: site, table (IX, X, XI), route, components, room_known, protocol, sigma_ut, method,
// every_s, fingerprints, n, mean_m, median_m, p90_m, min_m, max_m, within_1m_pct, room_pct,
// correlation_xyz, note. A column without a result has empty numbers and its reason in note.
void write_report_csv(std::ostream& out, const EvaluationReport& report);
// Columns: site, table, route, components, room_known, error_m, cumulative_fraction.
void write_report_cdf_csv(std::ostream& out, const EvaluationReport& report);

}  // namespace lodestone
