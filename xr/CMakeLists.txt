find_package(OpenXR REQUIRED)

if(NOT WIN32)
  find_package(X11 REQUIRED)
endif()
# The study's questionnaire panel is drawn with QPainter (Qt 6 Gui, offscreen platform: no window).
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
# The platform part (hello_xr's split): Xlib/GLX on Linux, Win32/WGL on Windows; the studio link's
# socket likewise. The Windows files are compiled only there (and syntax-checked here with MinGW by
# xr.windows_sources_compile).
if(WIN32)
  set(MRC_XR_PLATFORM_SOURCES src/platform_wgl.cpp src/platform_wgl.h src/studio_socket_win32.cpp)
  set(MRC_XR_PLATFORM_LIBRARIES opengl32)
else()
  set(MRC_XR_PLATFORM_SOURCES src/platform_glx.cpp src/platform_glx.h src/studio_socket_posix.cpp)
  set(MRC_XR_PLATFORM_LIBRARIES X11::X11)
endif()
add_library(mrc_xr STATIC src/runtime_probe.cpp src/runtime_probe.h ${MRC_XR_PLATFORM_SOURCES} src/platform.h src/openxr_gl.h
  src/studio_socket.h
  src/content.cpp src/content.h src/slider.cpp src/slider.h
  src/session_log.cpp src/session_log.h src/headset_program.cpp src/headset_program.h src/hud.cpp src/hud.h
  src/studio_link.cpp src/studio_link.h src/openxr_util.cpp src/openxr_util.h src/comparison_input.cpp src/comparison_input.h
  src/eye_target.cpp src/eye_target.h src/depth_capture.cpp src/depth_capture.h src/spatial_anchor.cpp src/spatial_anchor.h
  src/questionnaire_panel.cpp src/questionnaire_panel.h src/panel_layer.cpp src/panel_layer.h src/quad_swapchain.cpp src/quad_swapchain.h
  src/study_session.cpp src/study_session.h src/study_answers.cpp src/study_answers.h src/study_panel.cpp src/study_panel.h src/viewpoint_capture.cpp src/viewpoint_capture.h)
target_include_directories(mrc_xr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(mrc_xr PUBLIC OpenXR::openxr_loader nlohmann_json::nlohmann_json mrc_core mrc_render mrc_study Qt6::Gui
  PRIVATE PkgConfig::EPOXY ${MRC_XR_PLATFORM_LIBRARIES} Threads::Threads opencv_imgproc opencv_core mrc_project_options)

add_executable(mrcompare-xr src/main.cpp)
if(NOT WIN32)
  add_dependencies(mrcompare-xr mrcompare_openxr_simulator)  # --simulator finds it beside the program
endif()
target_link_libraries(mrcompare-xr PRIVATE mrc_xr mrc_core CLI11::CLI11 mrc_project_options)
set_target_properties(mrcompare-xr PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
install(TARGETS mrcompare-xr)

# The headset simulator is an OpenXR runtime for Linux (GLX and EGL); Windows users have Quest Link.
if(NOT WIN32)
  add_subdirectory(simulator)
endif()
