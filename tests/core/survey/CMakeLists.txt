# Tests of the survey core (grid, capture statistics, walk recording) and of the project file's
# data safety during a survey, including a SIGKILLed recording process.
lodestone_gtest(test_core_survey test_survey_capture.cpp test_site_overlap.cpp)

# A recording process for the crash test to kill: only a test helper, not a user feature.
add_executable(survey_recorder_helper survey_recorder_helper.cpp)
target_link_libraries(survey_recorder_helper PRIVATE lodestone_core lodestone_flags)
set_target_properties(survey_recorder_helper PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

lodestone_gtest(test_core_survey_safety test_survey_crash_safety.cpp)
target_compile_definitions(test_core_survey_safety PRIVATE
  LODESTONE_RECORDER_HELPER="$<TARGET_FILE:survey_recorder_helper>")
add_dependencies(test_core_survey_safety survey_recorder_helper)
