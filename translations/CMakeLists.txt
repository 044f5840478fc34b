# The GUI's translations: Qt Linguist .ts files (committed, edited by translators) compiled by
# lrelease into .qm files that are embedded in lodestone_gui under :/i18n, so an installed program
# finds them without the build tree. Qt 6.4 form of qt_add_translations (no TARGETS/PLURALS keywords).
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)

set(LODESTONE_LANGUAGES nl fr de)
set(LODESTONE_TS_FILES)
foreach(lang IN LISTS LODESTONE_LANGUAGES)
  list(APPEND LODESTONE_TS_FILES "${CMAKE_CURRENT_SOURCE_DIR}/lodestone_${lang}.ts")
endforeach()
set(LODESTONE_TS_FILES "${LODESTONE_TS_FILES}" PARENT_SCOPE)

# Every layer whose strings reach the surveyor: the widgets, the models, the report renderer, the
# transports' error messages, and the core's fixed messages (marked LODESTONE_TR_NOOP, which lupdate
# reads as QT_TRANSLATE_NOOP through the alias below; core itself stays free of Qt).
set(translated_dirs app models report sensors core)
set(LODESTONE_TR_SOURCES)
foreach(dir IN LISTS translated_dirs)
  file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/src/${dir}/*.cpp" "${PROJECT_SOURCE_DIR}/src/${dir}/*.h")
  list(APPEND LODESTONE_TR_SOURCES ${dir_sources})
endforeach()
list(SORT LODESTONE_TR_SOURCES)

# -locations none keeps the .ts files stable when code moves; -no-obsolete drops strings the code no
# longer has, so `cmake --build B --target update_translations` leaves only work for translators.
set(LODESTONE_LUPDATE_OPTIONS -no-obsolete -locations none
    -tr-function-alias QT_TRANSLATE_NOOP+=LODESTONE_TR_NOOP)
set(LODESTONE_LUPDATE_OPTIONS "${LODESTONE_LUPDATE_OPTIONS}" PARENT_SCOPE)

qt_add_translations(lodestone_gui
  TS_FILES ${LODESTONE_TS_FILES}
  SOURCES ${LODESTONE_TR_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src/core
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS ${LODESTONE_LUPDATE_OPTIONS}
  LRELEASE_OPTIONS -nounfinished -removeidentical)

# The same source list for tests/translations, which re-runs lupdate on a copy of each .ts file.
list(JOIN LODESTONE_TR_SOURCES "\n" sources_lines)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/lupdate_sources.lst" "${sources_lines}\n")
set(LODESTONE_LUPDATE_SOURCES_LST "${CMAKE_CURRENT_BINARY_DIR}/lupdate_sources.lst" PARENT_SCOPE)
set(LODESTONE_LUPDATE_CHECK_OPTIONS ${LODESTONE_LUPDATE_OPTIONS} -I ${PROJECT_SOURCE_DIR}/src/core PARENT_SCOPE)
