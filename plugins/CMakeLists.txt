# Run-time plugins: each a shared library with one C entry point (mrc/plugin/entry_point.h),
# built into lib/mrcompare/plugins/ as in the install tree.
function(mrc_add_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE mrc_core mrc_project_options)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${MRC_PLUGIN_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${target} LIBRARY DESTINATION ${MRC_PLUGIN_SUBDIR})
endfunction()

add_subdirectory(pts)
