find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)

# Everything but main() lives in a library the GUI tests link.
add_library(mrc_studio_app STATIC
  app/main_window.cpp app/main_window.h
  app/language.cpp app/language.h)
target_include_directories(mrc_studio_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrc_studio_app PUBLIC mrc_core Qt6::Widgets PRIVATE mrc_project_options)

add_executable(mrcompare-studio main.cpp)
target_link_libraries(mrcompare-studio PRIVATE mrc_studio_app mrc_project_options)
set_target_properties(mrcompare-studio PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
mrc_add_translations(mrc_studio_app)
install(TARGETS mrcompare-studio)
