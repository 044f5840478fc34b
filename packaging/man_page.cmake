# Writes the lodestone-cli(1) or the lodestone(1) man page from the program's own --help texts, so
# the page can never disagree with the binary, and its gzip -9n copy (the installed one). Run as:
#   cmake -DPROGRAM=<binary> -DNAME=<lodestone-cli|lodestone> -DOUT=<file.1> -DVERSION=<x.y.z>
#         [-DGZIP=<gzip>] -P man_page.cmake
# lodestone-cli: every verb listed under "verbs:" in `lodestone-cli --help` gets a section with its
# `lodestone-cli VERB --help` text. lodestone: the GUI's `--help` (Qt's option list) is its OPTIONS.
# With GZIP, OUT.gz is written too, without name or time stamp (reproducible, lintian).
foreach(var PROGRAM NAME OUT VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "man_page.cmake: ${var} is not set")
  endif()
endforeach()

# roff needs backslashes doubled, and a line starting with '.' or '\'' protected.
function(roff_escape text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(run_help out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen "${PROGRAM}" ${ARGN}
                  OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man_page.cmake: '${PROGRAM} ${ARGN}' failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# SOURCE_DATE_EPOCH, when set, fixes the date (string(TIMESTAMP) honours it).
string(TIMESTAMP today "%Y-%m-%d" UTC)
string(TOUPPER "${NAME}" title)
set(page ".TH ${title} 1 \"${today}\" \"Lodestone ${VERSION}\" \"User Commands\"\n")

if(NAME STREQUAL "lodestone-cli")
  run_help(main --help)
  string(REGEX MATCH "verbs:\n(.*)\n\n" verb_block "${main}")
  set(verb_block "${CMAKE_MATCH_1}")
  string(REGEX MATCHALL "(^|\n)  ([a-z][a-z0-9-]*)" verb_lines "${verb_block}")
  set(verbs "")
  foreach(line IN LISTS verb_lines)
    string(STRIP "${line}" verb)
    list(APPEND verbs "${verb}")
  endforeach()
  if(verbs STREQUAL "")
    message(FATAL_ERROR "man_page.cmake: no verbs found in '${PROGRAM} --help'")
  endif()

  roff_escape("${main}" main_roff)
  string(APPEND page ".SH NAME\nlodestone-cli \\- geomagnetic indoor surveying, localization and SLAM without a window\n")
  string(APPEND page ".SH SYNOPSIS\n.B lodestone-cli\n.I VERB\n[\\fIarguments\\fR] [\\fIoptions\\fR]\n")
  string(APPEND page ".SH DESCRIPTION\n.nf\n${main_roff}.fi\n.SH VERBS\n")
  foreach(verb IN LISTS verbs)
    run_help(verb_help ${verb} --help)
    roff_escape("${verb_help}" verb_roff)
    string(APPEND page ".SS ${verb}\n.nf\n${verb_roff}.fi\n")
  endforeach()
  string(APPEND page ".SH SEE ALSO\n.BR lodestone (1)\n")
elseif(NAME STREQUAL "lodestone")
  run_help(main --help)
  # Qt's usage line names the program by the path it was started with: name it as installed.
  string(REGEX REPLACE "^Usage: [^\n ]+" "Usage: lodestone" main "${main}")
  if(NOT main MATCHES "^Usage: lodestone" OR NOT main MATCHES "\nOptions:\n")
    message(FATAL_ERROR "man_page.cmake: '${PROGRAM} --help' has no usage line or options:\n${main}")
  endif()
  roff_escape("${main}" main_roff)
  string(APPEND page ".SH NAME\nlodestone \\- geomagnetic indoor surveying, localization and SLAM\n")
  string(APPEND page ".SH SYNOPSIS\n.B lodestone\n[\\fIoptions\\fR] [\\fIproject\\fR]\n")
  string(APPEND page ".SH DESCRIPTION\n"
    "The Lodestone desktop application: connect a magnetometer (serial, Bluetooth or Bluetooth Low\n"
    "Energy), calibrate it, record a fingerprint database of a building's magnetic field on its floor\n"
    "plan, locate devices against it and map buildings with geomagnetic RatSLAM.\n"
    ".PP\n"
    "It opens the \\fIproject\\fR file (\\fB.lodestone\\fR, SQLite) or, without one, the built-in\n"
    "demo site.\n"
    "Every job can also be done without a window by \\fBlodestone-cli\\fR(1).\n")
  string(APPEND page ".SH OPTIONS\n.nf\n${main_roff}.fi\n")
  string(APPEND page ".SH FILES\n.TP\n.I /usr/share/lodestone/demo.lodestone\nthe demo site as a project file (what \\fBlodestone-cli demo\\fR writes)\n")
  string(APPEND page ".SH SEE ALSO\n.BR lodestone-cli (1)\n")
else()
  message(FATAL_ERROR "man_page.cmake: unknown NAME '${NAME}' (lodestone-cli or lodestone)")
endif()
file(WRITE "${OUT}" "${page}")

if(GZIP)
  execute_process(COMMAND "${GZIP}" -9n -c "${OUT}" OUTPUT_FILE "${OUT}.gz" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man_page.cmake: ${GZIP} -9n ${OUT} failed (${rc})")
  endif()
endif()
