# The built-in demo site, shipped as a project file: generated at build time by lodestone-cli from
# the deterministic simulator in src/core/sim, so the shipped file can never drift from the code.
set(LODESTONE_DEMO_PROJECT "${CMAKE_BINARY_DIR}/share/lodestone/demo.lodestone")
add_custom_command(
  OUTPUT "${LODESTONE_DEMO_PROJECT}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/share/lodestone/demo-run"
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
          $<TARGET_FILE:lodestone-cli> demo --out "${CMAKE_BINARY_DIR}/share/lodestone/demo-run"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_BINARY_DIR}/share/lodestone/demo-run/demo.lodestone"
          "${LODESTONE_DEMO_PROJECT}"
  DEPENDS lodestone-cli
  COMMENT "Generating the demo site project"
  VERBATIM)
add_custom_target(lodestone_demo_project ALL DEPENDS "${LODESTONE_DEMO_PROJECT}")
install(FILES "${LODESTONE_DEMO_PROJECT}" DESTINATION ${CMAKE_INSTALL_DATADIR}/lodestone)
