# Qt Linguist wiring. `cmake --build <dir> --target update_translations` refreshes the .ts files from
# the sources (lupdate); the build compiles them (lrelease) into the studio's resources under :/i18n.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)

set(MRC_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_en.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_zh_CN.ts
  CACHE INTERNAL "Qt Linguist translation sources")

# lupdate reads the target's own sources and the engine's, for the engine's texts the studio
# shows: the reports' sentences, written as language.phrase("Context", "English")
# (mrc/report/report_language.h); the registration parameters' descriptions, written as
# translatable("Context", "English") (mrc/util/translatable.h); and the engine's messages (a
# verdict's reasons, up-axis reasons, readers' warnings), written as sentence("Context", "English")
# (mrc/util/message.h). The three names are aliases of QT_TRANSLATE_NOOP for lupdate.
# Only the files that hold such texts are scanned (lupdate crashes when it reads the whole engine
# with the headers it includes), found here so that a new one is never missed.
file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/src/*.cpp ${PROJECT_SOURCE_DIR}/core/include/*.h)
set(translated)
foreach(file IN LISTS engine_sources)
  file(READ ${file} text)
  string(REGEX MATCH "(phrase|translatable|sentence)\\(\"" marked "${text}")
  if(marked)
    list(APPEND translated ${file})
  endif()
endforeach()
set(MRC_TRANSLATED_ENGINE_SOURCES ${translated} CACHE INTERNAL "")
# The list is made when CMake configures: after marking texts in a file that had none, re-run
# cmake (a fresh build, as CI's, always does; translations.up_to_date then finds what is missing).
set(MRC_LUPDATE_ALIASES QT_TRANSLATE_NOOP+=phrase,QT_TRANSLATE_NOOP+=translatable,QT_TRANSLATE_NOOP+=sentence CACHE INTERNAL "")
function(mrc_add_translations target)
  get_target_property(own ${target} SOURCES)
  get_target_property(own_dir ${target} SOURCE_DIR)
  set(sources)
  foreach(file IN LISTS own)
    if(NOT IS_ABSOLUTE "${file}")
      set(file "${own_dir}/${file}")
    endif()
    list(APPEND sources "${file}")
  endforeach()
  qt_add_translations(${target} TS_FILES ${MRC_TS_FILES} RESOURCE_PREFIX /i18n
                      SOURCES ${sources} ${MRC_TRANSLATED_ENGINE_SOURCES}
                      LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias ${MRC_LUPDATE_ALIASES})
endfunction()
