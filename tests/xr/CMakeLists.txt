# The headset simulator, tested through the system OpenXR loader with a client of our own.
find_package(X11 REQUIRED)
find_package(OpenXR REQUIRED)
add_executable(mrc_xr_simulator_tests test_simulator.cpp test_simulator_misuse.cpp xr_client.cpp xr_client.h)
target_link_libraries(mrc_xr_simulator_tests PRIVATE OpenXR::openxr_loader PkgConfig::EPOXY X11::X11 GTest::gtest_main
  nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core mrc_project_options)
target_include_directories(mrc_xr_simulator_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(mrc_xr_simulator_tests PRIVATE
  MRC_XR_SIMULATOR_MANIFEST="${MRC_XR_SIMULATOR_MANIFEST}"
  MRC_SHARED_DATA_DIR="${MRC_SHARED_DATA_DIR}"
  MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(mrc_xr_simulator_tests mrcompare_openxr_simulator)
# Under the X server ctest runs in: GLX and EGL cases. Then the EGL cases again with no display at
# all, as on a headless CI machine.
gtest_discover_tests(mrc_xr_simulator_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS xr)
add_test(NAME xr.simulator_headless_egl
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
          $<TARGET_FILE:mrc_xr_simulator_tests> --gtest_filter=*egl*:Simulator.*:SimulatorMisuse.*)
set_tests_properties(xr.simulator_headless_egl PROPERTIES LABELS xr)
