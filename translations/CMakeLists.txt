# Qt Linguist wiring. `cmake --build <dir> --target update_translations` refreshes the .ts files from
# the sources (lupdate); the build compiles them (lrelease) into the studio's resources under :/i18n.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)

set(MRC_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_en.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/mrcompare_zh_CN.ts
  CACHE INTERNAL "Qt Linguist translation sources")

function(mrc_add_translations target)
  qt_add_translations(${target} TS_FILES ${MRC_TS_FILES} RESOURCE_PREFIX /i18n
                      LUPDATE_OPTIONS -no-obsolete -locations none)
endfunction()
