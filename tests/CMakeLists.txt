find_package(GTest REQUIRED)
include(GoogleTest)

# Shared data lives beside the checkout (../shared/data); tests that need it skip with a message
# when it is absent.
get_filename_component(MRC_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

add_executable(mrc_unit_tests
  unit/test_transform.cpp
  unit/test_world_import.cpp
  unit/test_message.cpp
  unit/test_gaussian_cloud.cpp
  unit/test_point_cloud.cpp
  unit/test_scene.cpp
  unit/test_ply.cpp
  unit/test_parameters.cpp
  unit/test_plugins.cpp
  unit/test_cli.cpp
  unit/test_inspect.cpp
  unit/test_sample_scene.cpp
  unit/test_util.cpp
  unit/test_metrics.cpp
  unit/test_splat_formats.cpp
  unit/test_point_formats.cpp
  unit/test_meshes.cpp
  unit/test_sog.cpp
  unit/test_registration.cpp
  unit/test_pipeline.cpp
  unit/test_auto_scale.cpp
  unit/test_pose_constraint.cpp
  unit/test_features.cpp
  unit/test_trajectory.cpp
  unit/test_depth_scanner.cpp
  unit/test_controlled_bench.cpp
  unit/test_render.cpp
  unit/test_study.cpp
  unit/test_study_crash.cpp
  unit/test_clmm.cpp
  unit/test_study_analysis.cpp
  unit/test_visual_consistency.cpp
  unit/test_markers.cpp
  unit/test_headset_viewpoints.cpp
  unit/test_controlled_sweep.cpp
  unit/test_evaluation_room.cpp)
target_link_libraries(mrc_unit_tests PRIVATE mrc_cli mrc_core mrc_render GTest::gtest_main mrc_project_options PkgConfig::WEBP PkgConfig::LIBZIP nlohmann_json::nlohmann_json MRC::PCL
  opencv_aruco opencv_imgcodecs opencv_imgproc opencv_core)
target_include_directories(mrc_unit_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(mrc_unit_tests PRIVATE
  MRC_SHARED_DATA_DIR="${MRC_SHARED_DATA_DIR}"
  MRC_PLUGIN_DIR="${MRC_PLUGIN_OUTPUT_DIRECTORY}"
  MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  MRC_MRCOMPARE="$<TARGET_FILE:mrcompare>")
add_dependencies(mrc_unit_tests mrc_format_pts mrcompare)
gtest_discover_tests(mrc_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_subdirectory(integration)
# The whole product installed into a fresh prefix runs from there (tests/install/run_from_prefix.sh).
if(MRC_BUILD_STUDIO AND MRC_BUILD_XR)
  add_test(NAME install.runs_from_its_prefix
    COMMAND ${CMAKE_COMMAND} -E env CMAKE=${CMAKE_COMMAND}
            sh ${CMAKE_CURRENT_SOURCE_DIR}/install/run_from_prefix.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/prefix)
  set_tests_properties(install.runs_from_its_prefix PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME install.desktop_files_validate
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/validate_desktop_files.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/mime)
  set_tests_properties(install.desktop_files_validate PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "MRC-SKIPPED")
endif()
if(MRC_BUILD_XR AND NOT WIN32)  # the headset tests run against our simulator, a Linux runtime
  add_subdirectory(xr)
endif()
if(MRC_BUILD_STUDIO)
  add_subdirectory(gui)
endif()
if(MRC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
