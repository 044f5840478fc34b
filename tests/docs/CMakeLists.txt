# docs/cli against the built lodestone-cli: every verb of `lodestone-cli --help` has a page, each
# page's options table matches the verb's --help, and every ```console example on the pages runs in
# a scratch folder and prints what the page shows (check_cli_docs.py says how the pages are read).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the docs_cli_pages test is not registered")
  return()
endif()

# A build without the sensors library has no record/sensor-test: their pages are then not run.
set(optional_verbs "")
if(NOT TARGET lodestone_sensors)
  set(optional_verbs "record,sensor-test")
endif()

add_test(NAME docs_cli_pages
         COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_cli_docs.py"
                 --cli $<TARGET_FILE:lodestone-cli> --docs "${PROJECT_SOURCE_DIR}/docs/cli"
                 --datasets "${LODESTONE_DATASETS}" --optional-verbs "${optional_verbs}")
set_tests_properties(docs_cli_pages PROPERTIES LABELS Docs TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
