# Qt Linguist wiring. `cmake --build <dir> --target update_translations` refreshes the .ts files from
# the sources (lupdate); the build compiles them (lrelease) into the studio's resources under :/i18n.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)

set(MRC_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_en.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_zh_CN.ts
  CACHE INTERNAL "Qt Linguist translation sources")

# lupdate reads the target's own sources and the engine's texts the studio shows: the reports'
# sentences, written as language.phrase("Context", "English") (mrc/report/report_language.h), and
# the registration parameters' descriptions, written as translatable("Context", "English")
# (mrc/util/translatable.h). Both names are aliases of QT_TRANSLATE_NOOP for lupdate.
set(MRC_TRANSLATED_ENGINE_SOURCES ${PROJECT_SOURCE_DIR}/core/src/report/registration_report.cpp
    ${PROJECT_SOURCE_DIR}/core/src/registration/pipeline_parameters.cpp CACHE INTERNAL "")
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
                      LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=phrase,QT_TRANSLATE_NOOP+=translatable)
endfunction()
