# The headset simulator, tested through the system OpenXR loader with a client of our own.
find_package(X11 REQUIRED)
find_package(OpenXR REQUIRED)
add_executable(mrc_xr_simulator_tests test_simulator.cpp test_simulator_misuse.cpp xr_client.cpp xr_client.h)
target_link_libraries(mrc_xr_simulator_tests PRIVATE Eigen3::Eigen OpenXR::openxr_loader PkgConfig::EPOXY X11::X11 GTest::gtest_main
  nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core mrc_project_options)
target_include_directories(mrc_xr_simulator_tests PRIVATE ${OpenCV_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/xr/include)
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

# mrcompare-xr --simulator as a user starts it: the window (on the X server ctest runs in), the
# passthrough preview, ended by the script's request_exit; once per profile.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/preview_script.json
  "{\"keyframes\": [{\"frame\": 0, \"head\": {\"position\": [0, 1.6, 0]}}, {\"frame\": 20, \"head\": {\"position\": [0.5, 1.6, -0.5], \"yaw_deg\": 30}}],\n"
  " \"events\": [{\"frame\": 24, \"type\": \"request_exit\"}], \"capture\": [20]}\n")
foreach(profile quest-link wivrn vr-only)
  if(profile STREQUAL "quest-link")
    set(expected "Passthrough by XR_FB_passthrough, 25 frames")
  elseif(profile STREQUAL "wivrn")
    set(expected "Passthrough by ALPHA_BLEND, 25 frames")
  else()
    set(expected "Passthrough by none, 25 frames")
  endif()
  add_test(NAME xr.mrcompare_xr_simulator_${profile}
    COMMAND ${CMAKE_COMMAND} -E env MRC_XR_SIM_SCRIPT=${CMAKE_CURRENT_BINARY_DIR}/preview_script.json MRC_XR_SIM_WINDOW=both
            MRC_XR_SIM_EYE_SIZE=320x352 MRC_XR_SIM_REFRESH_HZ=unpaced
            MRC_XR_SIM_CAPTURE_DIR=${CMAKE_CURRENT_BINARY_DIR}/tmp/preview-${profile}
            $<TARGET_FILE:mrcompare-xr> --simulator --profile ${profile})
  set_tests_properties(xr.mrcompare_xr_simulator_${profile} PROPERTIES LABELS xr PASS_REGULAR_EXPRESSION "${expected}"
    FAIL_REGULAR_EXPRESSION "ended early|error")
endforeach()
add_test(NAME xr.mrcompare_xr_simulator_bad_world COMMAND $<TARGET_FILE:mrcompare-xr> --simulator --world /nonexistent/room.ply)
set_tests_properties(xr.mrcompare_xr_simulator_bad_world PROPERTIES LABELS xr WILL_FAIL TRUE)

if(MRC_BUILD_BENCHMARKS)
  add_executable(mrc_bench_xr_simulator bench_simulator.cpp xr_client.cpp xr_client.h)
  target_include_directories(mrc_bench_xr_simulator PRIVATE ${PROJECT_SOURCE_DIR}/xr/include)
  target_link_libraries(mrc_bench_xr_simulator PRIVATE OpenXR::openxr_loader PkgConfig::EPOXY X11::X11 nlohmann_json::nlohmann_json
    mrc_project_options)
  target_compile_definitions(mrc_bench_xr_simulator PRIVATE
    MRC_XR_SIMULATOR_MANIFEST="${MRC_XR_SIMULATOR_MANIFEST}" MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(mrc_bench_xr_simulator mrcompare_openxr_simulator)
endif()

# The headset mode (mrc_xr) against the simulator, in process.
add_executable(mrc_xr_headset_tests test_headset.cpp xr_client.cpp xr_client.h)
target_link_libraries(mrc_xr_headset_tests PRIVATE mrc_xr mrc_core mrc_render Eigen3::Eigen OpenXR::openxr_loader PkgConfig::EPOXY opencv_imgproc
  X11::X11 GTest::gtest_main nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core mrc_project_options)
target_include_directories(mrc_xr_headset_tests PRIVATE ${OpenCV_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/xr/include ${PROJECT_SOURCE_DIR}/xr/src)
target_compile_definitions(mrc_xr_headset_tests PRIVATE
  MRC_XR_SIMULATOR_MANIFEST="${MRC_XR_SIMULATOR_MANIFEST}" MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(mrc_xr_headset_tests mrcompare_openxr_simulator)
gtest_discover_tests(mrc_xr_headset_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS xr)

# The study in the headset: the questionnaire panel, and a whole scripted study on the simulator.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
add_executable(mrc_xr_study_tests test_study_headset.cpp xr_client.cpp xr_client.h)
target_link_libraries(mrc_xr_study_tests PRIVATE mrc_xr mrc_study mrc_core mrc_render Eigen3::Eigen OpenXR::openxr_loader PkgConfig::EPOXY
  X11::X11 GTest::gtest nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core Qt6::Gui mrc_project_options PkgConfig::SQLITE3)
target_include_directories(mrc_xr_study_tests PRIVATE ${OpenCV_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/xr/include ${PROJECT_SOURCE_DIR}/xr/src)
target_compile_definitions(mrc_xr_study_tests PRIVATE
  MRC_XR_SIMULATOR_MANIFEST="${MRC_XR_SIMULATOR_MANIFEST}" MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  MRC_XR_PROGRAM="$<TARGET_FILE:mrcompare-xr>")
add_dependencies(mrc_xr_study_tests mrcompare_openxr_simulator mrcompare-xr)
gtest_discover_tests(mrc_xr_study_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS xr)

# The headset mode's Windows sources (WGL platform, named-pipe studio link) compiled for Windows
# with MinGW-w64, syntax only: the one check of them this Linux machine can make.
find_path(MRC_QT6_HEADERS QtCore/QString PATHS ${QT6_INSTALL_PREFIX}/${QT6_INSTALL_HEADERS} PATH_SUFFIXES qt6 x86_64-linux-gnu/qt6)
get_target_property(MRC_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET OpenCV_INCLUDE_DIRS 0 MRC_OPENCV_INCLUDE)
add_test(NAME xr.windows_sources_compile
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/windows_sources_compile.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/core/generated
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/windows-headers ${MRC_QT6_HEADERS} ${MRC_EIGEN_INCLUDE} ${MRC_OPENCV_INCLUDE})
set_tests_properties(xr.windows_sources_compile PROPERTIES LABELS xr SKIP_REGULAR_EXPRESSION "MRC-SKIPPED" TIMEOUT 600)
