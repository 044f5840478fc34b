# Packaging checks: the desktop file and AppStream metainfo validate, the man page documents every
# verb, the Debian package installs into a scratch root where its lodestone-cli runs, and lintian
# finds no error or warning in it.
# A missing validator skips its test (exit code 77) with the reason; .ci/run installs them all.
set(pkg_dir "${PROJECT_SOURCE_DIR}/packaging")
set(app_id "io.github.lodestone_survey.Lodestone")

add_test(NAME packaging_desktop_file
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/validate.sh" desktop-file-validate "${pkg_dir}/${app_id}.desktop")
add_test(NAME packaging_metainfo
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/validate.sh" appstreamcli validate --no-net --explain
                 "${PROJECT_BINARY_DIR}/packaging/${app_id}.metainfo.xml")
add_test(NAME packaging_man_page
         COMMAND ${CMAKE_COMMAND} -DMAN=${PROJECT_BINARY_DIR}/packaging/lodestone-cli.1
                 -DCLI=$<TARGET_FILE:lodestone-cli> -P "${CMAKE_CURRENT_SOURCE_DIR}/check_man_page.cmake")
set_tests_properties(packaging_desktop_file packaging_metainfo packaging_man_page PROPERTIES
                     LABELS Packaging SKIP_RETURN_CODE 77 TIMEOUT 60)

# The package test builds the .deb with the build tree's CPack configuration. Sanitizer builds are
# not packaged (their binaries need the sanitizer runtime and are not what users install).
if(NOT LODESTONE_SANITIZE)
  add_test(NAME packaging_deb_installs
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh" "${PROJECT_BINARY_DIR}" "${app_id}")
  add_test(NAME packaging_deb_lintian
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_lintian.sh" "${PROJECT_BINARY_DIR}")
  set_tests_properties(packaging_deb_installs packaging_deb_lintian PROPERTIES LABELS Packaging
                       SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endif()
