find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)
set(CMAKE_AUTOMOC ON)
add_executable(mrc_gui_tests test_main_window.cpp)
target_link_libraries(mrc_gui_tests PRIVATE mrc_studio_app Qt6::Test mrc_project_options)
get_filename_component(MRC_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
target_compile_definitions(mrc_gui_tests PRIVATE MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp" MRC_SHARED_DATA_DIR="${MRC_SHARED_DATA_DIR}")
# GUI tests need a display: ./mrc test provides one with xvfb-run where none exists.
add_test(NAME gui.main_window COMMAND mrc_gui_tests)
set_tests_properties(gui.main_window PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

add_executable(mrc_gui_registration_tests test_registration_panel.cpp)
target_link_libraries(mrc_gui_registration_tests PRIVATE mrc_studio_app Qt6::Test mrc_project_options)
target_compile_definitions(mrc_gui_registration_tests PRIVATE MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                           MRC_SHARED_DATA_DIR="${MRC_SHARED_DATA_DIR}" MRC_CLI_PATH="$<TARGET_FILE:mrcompare>"
                           MRC_STUDIO_PATH="$<TARGET_FILE:mrcompare-studio>")
add_test(NAME gui.registration_panel COMMAND mrc_gui_registration_tests)
set_tests_properties(gui.registration_panel PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

add_test(NAME gui.studio_starts COMMAND mrcompare-studio --quit-after 200 --no-recovery)
set_tests_properties(gui.studio_starts PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# One frame of the viewport from the command line, as bug reports and automation use it; the exit
# code is checked too (run_cli.cmake), and the test skips with a message without ../shared.
add_test(NAME gui.studio_screenshot
  COMMAND ${CMAKE_COMMAND} "-DNEEDS=${MRC_SHARED_DATA_DIR}/gaussians/guitar.compressed.ply" "-DENV=QT_QPA_PLATFORM=xcb"
          "-DMATCH=1 file\\(s\\) loaded; 640x400 screenshot written"
          -P ${PROJECT_SOURCE_DIR}/tests/integration/run_cli.cmake --
          $<TARGET_FILE:mrcompare-studio> --screenshot ${CMAKE_CURRENT_BINARY_DIR}/tmp/studio-guitar.png
          --size 640x400 --view front ${MRC_SHARED_DATA_DIR}/gaussians/guitar.compressed.ply)
set_tests_properties(gui.studio_screenshot PROPERTIES LABELS gui SKIP_REGULAR_EXPRESSION "MRC-SKIPPED")

# --transform places the first file given; without one it is refused, not dropped unseen.
add_test(NAME gui.studio_transform_needs_a_file
  COMMAND ${CMAKE_COMMAND} "-DENV=QT_QPA_PLATFORM=offscreen" -DEXPECT_EXIT=2 "-DMATCH=--transform .* no file was given"
          -P ${PROJECT_SOURCE_DIR}/tests/integration/run_cli.cmake -- $<TARGET_FILE:mrcompare-studio> --transform result.json)
set_tests_properties(gui.studio_transform_needs_a_file PROPERTIES LABELS gui)

# Open in headset: the studio starts and stops mrcompare-xr in the headset simulator.
if(MRC_BUILD_XR)
  add_executable(mrc_gui_headset_tests test_headset_launch.cpp)
  target_link_libraries(mrc_gui_headset_tests PRIVATE mrc_studio_app Qt6::Test mrc_project_options)
  target_compile_definitions(mrc_gui_headset_tests PRIVATE MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                             MRC_XR_SIMULATOR_MANIFEST="${MRC_XR_SIMULATOR_MANIFEST}")
  add_dependencies(mrc_gui_headset_tests mrcompare-xr mrcompare_openxr_simulator)
  add_test(NAME gui.open_in_headset COMMAND mrc_gui_headset_tests)
  set_tests_properties(gui.open_in_headset PROPERTIES LABELS "gui;xr" ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

# The study window: plan editor, experimenter console, and (with the headset) a session it runs.
add_executable(mrc_gui_study_tests test_study_console.cpp)
target_link_libraries(mrc_gui_study_tests PRIVATE mrc_studio_app Qt6::Test mrc_project_options opencv_imgcodecs opencv_imgproc opencv_core)
target_include_directories(mrc_gui_study_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(mrc_gui_study_tests mrcompare)  # Evaluate... runs it
target_compile_definitions(mrc_gui_study_tests PRIVATE MRC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
if(MRC_BUILD_XR)
  add_dependencies(mrc_gui_study_tests mrcompare-xr mrcompare_openxr_simulator)
endif()
add_test(NAME gui.study_console COMMAND mrc_gui_study_tests)
set_tests_properties(gui.study_console PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb")
