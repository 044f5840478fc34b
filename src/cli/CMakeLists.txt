# lodestone-cli: every job without a window. One file per verb, a small dispatcher in main.cpp.
add_executable(lodestone-cli
  main.cpp
  cli_args.cpp
  cli_inputs.cpp
  cli_tables.cpp
  heatmap_png.cpp
  verb_demo.cpp
  verb_import.cpp
  verb_export.cpp
  verb_build_db.cpp
  verb_evaluate.cpp
  verb_localize.cpp
  verb_heatmap.cpp
)
target_link_libraries(lodestone-cli PRIVATE lodestone_core Qt6::Gui lodestone_flags)
target_compile_definitions(lodestone-cli PRIVATE LODESTONE_VERSION="${PROJECT_VERSION}")
install(TARGETS lodestone-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
