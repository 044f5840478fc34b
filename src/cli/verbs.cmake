# The verbs of lodestone-cli, one file each.
target_sources(lodestone-cli PRIVATE
  verb_demo.cpp
  verb_import.cpp
  verb_export.cpp
  verb_build_db.cpp
  verb_evaluate.cpp
  verb_localize.cpp
  verb_heatmap.cpp
  verb_map_test.cpp
  verb_survey_plan.cpp
  verb_changes.cpp
)
target_sources(lodestone-cli PRIVATE verb_calibrate.cpp)
target_sources(lodestone-cli PRIVATE verb_ratslam.cpp)
target_sources(lodestone-cli PRIVATE verb_ratslam_tune.cpp)
target_sources(lodestone-cli PRIVATE verb_track.cpp)
target_sources(lodestone-cli PRIVATE verb_report.cpp)
# The live-source verbs need the sensors library (built with LODESTONE_BUILD_APP).
if(TARGET lodestone_sensors)
  target_sources(lodestone-cli PRIVATE cli_source_run.cpp verb_record.cpp verb_sensor_test.cpp)
  target_link_libraries(lodestone-cli PRIVATE lodestone_sensors)
endif()
