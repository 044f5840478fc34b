# Sources of core/report: the evaluation report's content as data, and its CSV export.
target_sources(lodestone_core PRIVATE
  report/evaluation_report.cpp
  report/report_csv.cpp
)
