find_package(OpenXR REQUIRED)

add_library(mrc_xr STATIC src/runtime_probe.cpp src/runtime_probe.h)
target_include_directories(mrc_xr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mrc_xr PUBLIC OpenXR::openxr_loader nlohmann_json::nlohmann_json PRIVATE mrc_project_options)

add_executable(mrcompare-xr src/main.cpp)
target_link_libraries(mrcompare-xr PRIVATE mrc_xr mrc_core CLI11::CLI11 mrc_project_options)
set_target_properties(mrcompare-xr PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
install(TARGETS mrcompare-xr)

add_subdirectory(simulator)
