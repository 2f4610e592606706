find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGLWidgets Network)
# Only the VTK modules the viewport needs: never GUISupportQt, which is Qt 5 on Debian.
find_package(VTK REQUIRED COMPONENTS CommonCore RenderingCore RenderingOpenGL2 InteractionStyle InteractionWidgets
             RenderingAnnotation)
set(CMAKE_AUTOMOC ON)

# Everything but main() lives in a library the GUI tests link.
add_library(mrc_studio_app STATIC
  app/main_window.cpp app/main_window.h
  app/main_window_project.cpp app/main_window_results.cpp app/main_window_assets.cpp app/main_window_layout.cpp
  app/language.cpp app/language.h
  app/engine_text.cpp app/engine_text.h
  app/asset_loader.cpp app/asset_loader.h
  app/headset_launcher.cpp app/headset_launcher.h app/main_window_headset.cpp
  viewport/headset_mirror.cpp viewport/headset_mirror.h
  scene/studio_asset.h
  scene/scene_tree.cpp scene/scene_tree.h
  scene/asset_panel.cpp scene/asset_panel.h
  scene/asset_facts.cpp scene/asset_facts.h
  widgets/parameter_editor.cpp widgets/parameter_editor.h
  widgets/function_command.h
  widgets/wheel_guard.cpp widgets/wheel_guard.h
  widgets/units.cpp widgets/units.h
  viewport/vtk_viewport.cpp viewport/vtk_viewport.h
  viewport/splat_prop.cpp viewport/splat_prop.h
  viewport/asset_props.cpp viewport/asset_props.h
  viewport/region_widgets.cpp viewport/region_widgets.h
  viewport/render_bridge.cpp viewport/render_bridge.h
  viewport/slider_preview_prop.cpp viewport/slider_preview_prop.h
  filters/live_filters.cpp filters/live_filters.h
  filters/rho_histogram.cpp filters/rho_histogram.h
  filters/filter_panel.cpp filters/filter_panel.h
  registration/registration_run.h
  registration/registration_runner.cpp registration/registration_runner.h
  registration/registration_panel.cpp registration/registration_panel.h
  registration/result_charts.cpp registration/result_charts.h
  registration/result_view.cpp registration/result_view.h
  registration/run_export.cpp registration/run_export.h
  alignment/placement_command.cpp alignment/placement_command.h
  alignment/alignment_panel.cpp alignment/alignment_panel.h
  project/project_file.cpp project/project_file.h
  app/main_window_study.cpp
  study/answer_grid.cpp study/answer_grid.h
  study/experimenter_console.cpp study/experimenter_console.h
  study/plan_editor.cpp study/plan_editor.h
  study/study_window.cpp study/study_window.h
  evaluation/evaluation_dialog.cpp evaluation/evaluation_dialog.h)
target_include_directories(mrc_studio_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mrc_studio_app PRIVATE MRC_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_link_libraries(mrc_studio_app
  PUBLIC mrc_core mrc_render mrc_report mrc_study mrc_html_to_pdf Qt6::Widgets Qt6::OpenGLWidgets Qt6::Network VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2
         VTK::InteractionStyle VTK::InteractionWidgets VTK::RenderingAnnotation
  PRIVATE mrc_project_options PkgConfig::EPOXY)
vtk_module_autoinit(TARGETS mrc_studio_app MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

# Printing report pages to PDF needs Qt's GUI module only: a small tool for the CLI, linked into the studio too.
add_library(mrc_html_to_pdf STATIC report/html_to_pdf.cpp report/html_to_pdf.h)
target_include_directories(mrc_html_to_pdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrc_html_to_pdf PUBLIC Qt6::Gui PRIVATE mrc_project_options)
add_executable(mrcompare-pdf report/pdf_main.cpp)
target_link_libraries(mrcompare-pdf PRIVATE mrc_html_to_pdf mrc_project_options)
install(TARGETS mrcompare-pdf)

add_executable(mrcompare-studio main.cpp)
target_link_libraries(mrcompare-studio PRIVATE mrc_studio_app mrc_project_options)
set_target_properties(mrcompare-studio PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
mrc_add_translations(mrc_studio_app)
install(TARGETS mrcompare-studio)

# The icon theme's PNG sizes of the studio's icon, drawn at build time (app/app_icon.h).
add_executable(mrcompare-icons icons_main.cpp app/app_icon.cpp app/app_icon.h)
target_include_directories(mrcompare-icons PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrcompare-icons PRIVATE Qt6::Gui mrc_project_options)
set(MRC_ICON_DIR ${CMAKE_BINARY_DIR}/icons)
add_custom_command(OUTPUT ${MRC_ICON_DIR}/256x256/apps/org.mrcompare.Studio.png
  COMMAND mrcompare-icons ${MRC_ICON_DIR}
  DEPENDS mrcompare-icons
  COMMENT "The studio's icon in the icon theme's sizes")
add_custom_target(mrc_icons ALL DEPENDS ${MRC_ICON_DIR}/256x256/apps/org.mrcompare.Studio.png)
install(DIRECTORY ${MRC_ICON_DIR}/ DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor FILES_MATCHING PATTERN "*.png")
