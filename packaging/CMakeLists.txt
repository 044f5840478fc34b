# Desktop integration (desktop file, AppStream metainfo, MIME type, hicolor icons), the
# lodestone-cli(1) man page, and CPack: `cpack -G DEB` in a build tree makes the `lodestone` package.
set(LODESTONE_APP_ID "io.github.lodestone_survey.Lodestone")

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

if(LODESTONE_BUILD_GUI)
  set(man_page "${CMAKE_CURRENT_BINARY_DIR}/lodestone-cli.1")
  add_custom_command(OUTPUT "${man_page}"
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:lodestone-cli> -DOUT=${man_page}
            -DVERSION=${PROJECT_VERSION} -P "${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake"
    DEPENDS lodestone-cli man_page.cmake
    COMMENT "Writing the lodestone-cli(1) man page from its --help"
    VERBATIM)
  add_custom_target(lodestone_man_page ALL DEPENDS "${man_page}")
  install(FILES "${man_page}" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

set(CPACK_PACKAGE_NAME "lodestone")
set(CPACK_PACKAGE_VENDOR "Lodestone developers")
set(CPACK_PACKAGE_CONTACT "Lodestone developers <lodestone@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "Connects a magnetometer (serial, Bluetooth, BLE), calibrates it, records a fingerprint\n database of a building's magnetic field on its floor plan, locates devices against it and\n maps buildings with geomagnetic RatSLAM. Includes lodestone-cli for headless work.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Plugins Qt loads at run time, which shlibdeps cannot see: the platform plugins.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-qpa-plugins, qt6-translations-l10n")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
include(CPack)
