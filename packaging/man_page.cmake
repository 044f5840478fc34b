# Writes the lodestone-cli(1) man page from the program's own --help texts, so the page can never
# disagree with the binary. Run as: cmake -DCLI=<lodestone-cli> -DOUT=<file.1> -DVERSION=<x.y.z>
#   -P man_page.cmake. Every verb listed under "verbs:" in `lodestone-cli --help` gets a section
# with its `lodestone-cli VERB --help` text.
foreach(var CLI OUT VERSION)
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
  execute_process(COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen "${CLI}" ${ARGN}
                  OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man_page.cmake: '${CLI} ${ARGN}' failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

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
  message(FATAL_ERROR "man_page.cmake: no verbs found in '${CLI} --help'")
endif()

string(TIMESTAMP today "%Y-%m-%d" UTC)
roff_escape("${main}" main_roff)
set(page ".TH LODESTONE-CLI 1 \"${today}\" \"Lodestone ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\nlodestone-cli \\- geomagnetic indoor surveying, localization and SLAM without a window\n")
string(APPEND page ".SH SYNOPSIS\n.B lodestone-cli\n.I VERB\n[\\fIarguments\\fR] [\\fIoptions\\fR]\n")
string(APPEND page ".SH DESCRIPTION\n.nf\n${main_roff}.fi\n.SH VERBS\n")
foreach(verb IN LISTS verbs)
  run_help(verb_help ${verb} --help)
  roff_escape("${verb_help}" verb_roff)
  string(APPEND page ".SS ${verb}\n.nf\n${verb_roff}.fi\n")
endforeach()
string(APPEND page ".SH SEE ALSO\n.BR lodestone (1)\n")
file(WRITE "${OUT}" "${page}")
