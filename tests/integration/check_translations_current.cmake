# Fails when the code has user-visible strings that the .ts file does not have yet: lupdate is run
# on the sources into a copy of the German file, and any message it adds arrives unfinished.
# (translations.complete checks the committed files; this one checks they are up to date.)
if(NOT EXISTS "${LUPDATE}")
  message("MRC-SKIPPED: lupdate was not found at configure time (Debian package qt6-l10n-tools)")
  return()
endif()
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -DIN_FILE=${PROJECT_IN} -DOUT_FILE=${WORK}/project.json -P ${GENERATOR}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cannot make the lupdate project from ${PROJECT_IN}")
endif()
configure_file(${TS} ${WORK}/current.ts COPYONLY)
# With the studio's aliases, so that the engine's marked texts (phrase, translatable, sentence) are read too.
execute_process(COMMAND ${LUPDATE} -project ${WORK}/project.json -no-obsolete -locations none -tr-function-alias ${ALIASES} -ts ${WORK}/current.ts
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "lupdate failed")
endif()
file(READ ${WORK}/current.ts text)
string(REGEX MATCHALL "<source>[^<]*</source>[ \n\r\t]*<translation type=\"unfinished\"" new_messages "${text}")
if(new_messages)
  message(FATAL_ERROR "strings in the code that translations/ lacks (run ninja update_translations, then tools/fill_translations.py): ${new_messages}")
endif()
message(STATUS "translations are up to date with the code")
