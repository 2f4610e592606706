# Runs one command as a user would and checks all of what it says: its exit code and, optionally,
# that its output matches MATCH and does not match REJECT. CTest's own PASS_REGULAR_EXPRESSION
# ignores the exit code, so a run that failed but printed the right words would pass.
#
#   cmake [-DEXPECT_EXIT=<code, default 0>] [-DMATCH=<regex>] [-DREJECT=<regex>]
#         [-DNEEDS=<files, |-separated>] [-DENV=<NAME=VALUE, |-separated>] -P run_cli.cmake -- COMMAND...
#
# A file named in NEEDS that is absent (../shared/data on a checkout without it) skips the test:
# it prints MRC-SKIPPED with the reason, which the test's SKIP_REGULAR_EXPRESSION turns into a skip.
# The command is everything after "--", word for word (no list splitting on ';').
set(COMMAND)
set(seen_separator FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE 1 ${last})
  if(seen_separator)
    string(REPLACE ";" "\\;" word "${CMAKE_ARGV${i}}")  # a ';' inside a word must not split it
    list(APPEND COMMAND "${word}")
  elseif("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(seen_separator TRUE)
  endif()
endforeach()
list(LENGTH COMMAND words)
if(words EQUAL 0)
  message(FATAL_ERROR "run_cli.cmake: no command after --")
endif()
string(REPLACE "|" ";" NEEDS "${NEEDS}")
string(REPLACE "|" ";" ENV "${ENV}")
foreach(file IN LISTS NEEDS)
  if(NOT EXISTS "${file}")
    message("MRC-SKIPPED: ${file} is absent")
    return()
  endif()
endforeach()
if(NOT DEFINED EXPECT_EXIT)
  set(EXPECT_EXIT 0)
endif()
set(prefix)
if(ENV)
  set(prefix ${CMAKE_COMMAND} -E env ${ENV})
endif()
execute_process(COMMAND ${prefix} ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${status}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_EXIT}")
endif()
if(DEFINED MATCH AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "the output does not match: ${MATCH}")
endif()
if(DEFINED REJECT AND "${out}${err}" MATCHES "${REJECT}")
  message(FATAL_ERROR "the output matches what it must not: ${REJECT}")
endif()
