# lodestone_report: the evaluation report rendered with Qt Gui (no Widgets): charts and maps as
# images, the HTML document and its PDF. Linked by lodestone-cli and the GUI's models.
add_library(lodestone_report STATIC
  line_chart_image.cpp
  site_map_image.cpp
  report_document.cpp
)
target_include_directories(lodestone_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lodestone_report PUBLIC lodestone_core Qt6::Gui PRIVATE lodestone_flags)
