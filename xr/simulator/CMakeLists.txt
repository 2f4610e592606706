# The headset simulator: an OpenXR 1.0 runtime of our own (docs/headset-simulator.md), loaded by
# the system's OpenXR loader through a runtime manifest (XR_RUNTIME_JSON). Applications link only
# the loader, never this library.
find_package(X11 REQUIRED)

add_library(mrcompare_openxr_simulator SHARED
  src/actions.cpp
  src/anchors.cpp
  src/capture.cpp
  src/compositor.cpp
  src/desktop_window.cpp
  src/dispatch.cpp
  src/environment_depth.cpp
  src/gl_binding.cpp
  src/input_script.cpp
  src/instance.cpp
  src/objects.cpp
  src/passthrough.cpp
  src/profile.cpp
  src/session.cpp
  src/settings.cpp
  src/spaces.cpp
  src/swapchain.cpp
  src/world.cpp)
target_include_directories(mrcompare_openxr_simulator PRIVATE src ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(mrcompare_openxr_simulator PRIVATE mrc_core mrc_render PkgConfig::EPOXY X11::X11 Eigen3::Eigen
  nlohmann_json::nlohmann_json mrc_project_options)
# Only xrNegotiateLoaderRuntimeInterface is exported: everything else the loader gets through it.
set_target_properties(mrcompare_openxr_simulator PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")

# One manifest per profile beside the library (library_path relative to the manifest); the
# default one is quest-link. The "mrcompare_simulator" object carries the profile; the loader
# ignores fields it does not know.
set(MRC_XR_SIMULATOR_MANIFESTS)
foreach(profile quest-link wivrn vr-only)
  if(profile STREQUAL "quest-link")
    set(manifest_name mrcompare_openxr_simulator.json)
  else()
    set(manifest_name mrcompare_openxr_simulator-${profile}.json)
  endif()
  set(MRC_XR_SIMULATOR_PROFILE ${profile})
  configure_file(manifest.json.in ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${manifest_name} @ONLY)
  list(APPEND MRC_XR_SIMULATOR_MANIFESTS ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${manifest_name})
endforeach()
set(MRC_XR_SIMULATOR_MANIFEST ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/mrcompare_openxr_simulator.json CACHE INTERNAL "the default simulator manifest")
install(TARGETS mrcompare_openxr_simulator LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${MRC_XR_SIMULATOR_MANIFESTS} DESTINATION ${CMAKE_INSTALL_LIBDIR})
