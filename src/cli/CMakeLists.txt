# lodestone-cli: every job without a window. One file per verb, a small dispatcher in main.cpp.
add_executable(lodestone-cli
  main.cpp
  cli_args.cpp
  cli_inputs.cpp
  cli_odometry.cpp
  cli_map_inputs.cpp
  cli_tables.cpp
  heatmap_png.cpp
)
# One file per verb; each registers itself (see verbs.h), so adding a verb is one line here.
include(verbs.cmake)
target_link_libraries(lodestone-cli PRIVATE lodestone_core Qt6::Gui lodestone_flags)
target_link_libraries(lodestone-cli PRIVATE lodestone_report)  # the PDF report (src/report)
target_compile_definitions(lodestone-cli PRIVATE LODESTONE_VERSION="${PROJECT_VERSION}")
install(TARGETS lodestone-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
