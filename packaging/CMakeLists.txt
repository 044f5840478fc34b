# Desktop integration (desktop file, AppStream metainfo, MIME type, hicolor icons), the
# lodestone(1) and lodestone-cli(1) man pages, the Debian copyright and changelog, and CPack:
# `cpack -G DEB` in a build tree makes the `lodestone` package (lintian-clean: tests/packaging).
set(LODESTONE_APP_ID "io.github.lodestone_survey.Lodestone")
# The one place that names the maintainer: the package's Maintainer field, the changelog's trailer
# lines and the copyright's Upstream-Contact all take it from here. The domain is a placeholder that
# the project must own (or replace) before publishing a package.
set(LODESTONE_MAINTAINER "Lodestone maintainers <maintainers@lodestone-survey.org>")
set(LODESTONE_HOMEPAGE "https://github.com/lodestone-survey/lodestone")
# gzip -9n: maximum compression (Debian policy), no file name or time stamp (reproducible; lintian).
find_program(GZIP gzip REQUIRED)
set(doc_dir "${CMAKE_INSTALL_DATADIR}/doc/lodestone")

if(LODESTONE_BUILD_GUI AND LODESTONE_BUILD_APP)
  install(FILES ${LODESTONE_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  configure_file(${LODESTONE_APP_ID}.metainfo.xml.in
                 "${CMAKE_CURRENT_BINARY_DIR}/${LODESTONE_APP_ID}.metainfo.xml" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${LODESTONE_APP_ID}.metainfo.xml"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES application-x-lodestone-project.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
          RENAME ${LODESTONE_APP_ID}.xml)

  # The SVG is the source; the PNG sizes are rendered from it at build time (librsvg2-bin).
  set(icon_root ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
  install(FILES icons/lodestone.svg DESTINATION ${icon_root}/scalable/apps RENAME ${LODESTONE_APP_ID}.svg)
  find_program(RSVG_CONVERT rsvg-convert)
  if(RSVG_CONVERT)
    set(pngs "")
    foreach(size 16 24 32 48 64 128 256)
      set(png "${CMAKE_CURRENT_BINARY_DIR}/icons/${size}/${LODESTONE_APP_ID}.png")
      add_custom_command(OUTPUT "${png}"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/icons/${size}"
        COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} "${CMAKE_CURRENT_SOURCE_DIR}/icons/lodestone.svg" -o "${png}"
        DEPENDS icons/lodestone.svg VERBATIM)
      list(APPEND pngs "${png}")
      install(FILES "${png}" DESTINATION ${icon_root}/${size}x${size}/apps)
    endforeach()
    add_custom_target(lodestone_icons ALL DEPENDS ${pngs})
  else()
    message(WARNING "rsvg-convert not found (Debian: librsvg2-bin): only the scalable icon is installed")
  endif()
endif()

# Man pages from the programs' own --help (man_page.cmake); the .1 stays in the build tree for
# tests/packaging, the installed page is its gzip -9n copy.
function(lodestone_man_page name target)
  set(man_page "${CMAKE_CURRENT_BINARY_DIR}/${name}.1")
  add_custom_command(OUTPUT "${man_page}" "${man_page}.gz"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}> -DNAME=${name} -DOUT=${man_page}
            -DVERSION=${PROJECT_VERSION} -DGZIP=${GZIP} -P "${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake"
    DEPENDS ${target} man_page.cmake
    COMMENT "Writing the ${name}(1) man page from its --help"
    VERBATIM)
  add_custom_target(${name}_man_page ALL DEPENDS "${man_page}" "${man_page}.gz")
  install(FILES "${man_page}.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()
if(LODESTONE_BUILD_GUI)
  lodestone_man_page(lodestone-cli lodestone-cli)
  if(LODESTONE_BUILD_APP)
    lodestone_man_page(lodestone lodestone)
  endif()
endif()

# The Debian copyright file (machine-readable, DEP-5) and changelog. Lodestone is packaged by its own
# project from its own sources, so the package is native (version without a Debian revision) and its
# changelog is /usr/share/doc/lodestone/changelog.gz (lintian: changelog.Debian.gz is for packages
# with a revision). A release adds its entry at the top of changelog.in.
configure_file(copyright.in "${CMAKE_CURRENT_BINARY_DIR}/copyright" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/copyright" DESTINATION ${doc_dir})
file(STRINGS changelog.in changelog_top LIMIT_COUNT 1)
string(REPLACE "." "\\." version_re "${PROJECT_VERSION}")
if(NOT changelog_top MATCHES "^lodestone \\(${version_re}\\) ")
  message(FATAL_ERROR "packaging/changelog.in starts with '${changelog_top}': add an entry for "
                      "lodestone (${PROJECT_VERSION}) at its top")
endif()
configure_file(changelog.in "${CMAKE_CURRENT_BINARY_DIR}/changelog" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS changelog.in copyright.in)
add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz"
  COMMAND ${GZIP} -9nkf "${CMAKE_CURRENT_BINARY_DIR}/changelog"
  DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/changelog"
  COMMENT "Compressing the Debian changelog"
  VERBATIM)
add_custom_target(lodestone_changelog ALL DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz" DESTINATION ${doc_dir})

set(CPACK_PACKAGE_NAME "lodestone")
set(CPACK_PACKAGE_VENDOR "Lodestone developers")
set(CPACK_PACKAGE_CONTACT "${LODESTONE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${LODESTONE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# One control-file line per list item, each within lintian's 80 columns.
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
  "Connects a magnetometer (serial, Bluetooth, BLE), calibrates it, records a"
  "fingerprint database of a building's magnetic field on its floor plan,"
  "locates devices against it and maps buildings with geomagnetic RatSLAM."
  "Includes lodestone-cli for headless work.")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${LODESTONE_HOMEPAGE}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Fonts with the glyphs of site names in Chinese (WenQuanYi Micro Hei) and Arabic (DejaVu Sans);
# the libraries dpkg-shlibdeps finds are appended to this list.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-wqy-microhei, fonts-dejavu-core")
# Plugins Qt loads at run time, which shlibdeps cannot see: the platform plugins.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-qpa-plugins, qt6-translations-l10n")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
include(CPack)
