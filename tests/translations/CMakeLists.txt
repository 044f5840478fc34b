# The shipped translations are complete and in step with the sources (see check_translations.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET lodestone_gui)
  add_test(NAME translations_complete
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.py
            $<TARGET_FILE:Qt6::lupdate> ${LODESTONE_LUPDATE_SOURCES_LST}
            ${LODESTONE_TS_FILES} -- ${LODESTONE_LUPDATE_CHECK_OPTIONS})
  set_tests_properties(translations_complete PROPERTIES LABELS "translations")
endif()

# The GUI follows the system locale with no setting saved: started under a German and a French
# environment, its --help (Lodestone's text and Qt's own) comes out in that language. A private
# XDG_CONFIG_HOME keeps any saved Settings > Language choice out of the way.
if(TARGET lodestone)
  foreach(case "de_DE.UTF-8;Zu öffnende Projektdatei" "fr_FR.UTF-8;Fichier de projet à ouvrir")
    list(GET case 0 lang)
    list(GET case 1 expect)
    string(SUBSTRING "${lang}" 0 2 short)
    add_test(NAME translations_system_locale_${short}
      COMMAND ${CMAKE_COMMAND} -E env LANG=${lang} LC_ALL= LC_MESSAGES= LANGUAGE=
              QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-${short}
              $<TARGET_FILE:lodestone> --help)
    set_tests_properties(translations_system_locale_${short} PROPERTIES
      PASS_REGULAR_EXPRESSION "${expect}" LABELS "translations" TIMEOUT 60)
  endforeach()
endif()
