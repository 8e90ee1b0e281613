# scenario suite's output contract: with --json stdout is exactly one JSON object (every
# scenario in it) while the progress lines (i/N name verdict seconds) go to stderr; without
# --json stdout stays empty and the same lines appear on stderr.
#   cmake -DSCENARIO=<helmsman-scenario> -DDIR=<scenarios> -P suite_progress.cmake
foreach(mode json plain)
  set(flags)
  if(mode STREQUAL json)
    set(flags --json)
  endif()
  execute_process(COMMAND ${SCENARIO} suite --scenarios ${DIR} --controller pid ${flags}
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  # The verdicts are not this test's business (under a sanitizer a leg may come late).
  if(NOT rc EQUAL 0 AND NOT rc EQUAL 1)
    message(FATAL_ERROR "suite ${flags}: exit ${rc}\n${err}")
  endif()
  foreach(line "1/2 +short_a +(yes|NO) +[0-9.]+ " "2/2 +short_b +(yes|NO) +[0-9.]+ ")
    if(NOT err MATCHES "${line}")
      message(FATAL_ERROR "suite ${flags}: no progress line '${line}' on stderr:\n${err}")
    endif()
  endforeach()
  if(mode STREQUAL json)
    string(JSON n ERROR_VARIABLE bad LENGTH "${out}" scenarios)
    if(bad OR NOT n EQUAL 2)
      message(FATAL_ERROR "suite --json: stdout is not the one JSON object (${bad}):\n${out}")
    endif()
  elseif(NOT out STREQUAL "")
    message(FATAL_ERROR "suite: stdout not empty without --json:\n${out}")
  endif()
endforeach()
