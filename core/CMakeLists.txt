# mrc_core: the engine, free of Qt. A shared library so that run-time plugins and the executables
# share one registry.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/mrc/version.h @ONLY)

add_library(mrc_core SHARED
  src/util/text_file.cpp
  src/util/error.cpp
  src/util/message.cpp
  src/util/message_json.cpp
  src/util/mapped_file.cpp
  src/util/large_block_pool.cpp
  src/util/hash.cpp
  src/util/atomic_file.cpp
  src/util/allocator_tuning.cpp
  src/model/point_cloud.cpp
  src/model/gaussian_cloud.cpp
  src/model/triangle_mesh.cpp
  src/model/transform.cpp
  src/model/scene.cpp
  src/model/apply_transform.cpp
  src/model/world_frame.cpp
  src/model/sh_basis.cpp
  src/io/ply.cpp
  src/io/ply_formats.cpp
  src/io/sanitize.cpp
  src/io/compression.cpp
  src/io/spz.cpp
  src/io/splat_web.cpp
  src/io/compressed_ply.cpp
  src/io/pcd.cpp
  src/io/sog.cpp
  src/io/text_points.cpp
  src/io/mesh_assimp.cpp
  src/io/obj_reader.cpp
  src/io/image.cpp
  src/io/load.cpp
  src/io/world_import.cpp
  src/io/mesh_writers.cpp
  src/io/builtin_formats.cpp
  src/plugin/parameters.cpp
  src/plugin/registry.cpp
  src/plugin/loader.cpp
  src/plugin/builtins.cpp
  src/metrics/image_metrics.cpp
  src/metrics/image_planes.cpp
  src/metrics/ssim.cpp
  src/metrics/flip.cpp
  src/metrics/learned.cpp
  src/ann/kdtree.cpp
  src/ann/radius_grid.cpp
  src/filters/filters.cpp
  src/registration/preprocess.cpp
  src/registration/matching.cpp
  src/registration/umeyama.cpp
  src/registration/max_clique.cpp
  src/registration/tls_clique.cpp
  src/registration/coarse.cpp
  src/registration/fine.cpp
  src/registration/auto_scale.cpp
  src/registration/pipeline.cpp
  src/registration/pipeline_parameters.cpp
  src/registration/residuals.cpp
  src/registration/pose_constraint.cpp
  src/registration/turn_search.cpp
  src/registration/builtin_estimators.cpp
  src/document/registration_document.cpp
  src/document/export_files.cpp
  src/eval/trajectory.cpp
  src/eval/controlled.cpp
  src/eval/controlled_bench.cpp
  src/eval/controlled_sweep.cpp
  src/eval/plots.cpp
  src/eval/visual_consistency.cpp
  src/eval/image_folder.cpp
  src/eval/markers.cpp
  src/eval/marker_error.cpp
  src/eval/headset_viewpoints.cpp
  src/sim/depth_scanner.cpp
  src/sim/procedural_scene.cpp
  src/sim/scan_pairs.cpp
  src/sim/synthetic_reconstruction.cpp
  src/inspect/asset_info.cpp
  src/sample/sample_scene.cpp
)
add_library(MRC::core ALIAS mrc_core)
target_include_directories(mrc_core PRIVATE ${MRC_LZF_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
target_include_directories(mrc_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(mrc_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE mrc_project_options TBB::tbb MRC::PCL PkgConfig::XXHASH PkgConfig::ZSTD ZLIB::ZLIB ${MRC_LZF_LIBRARY} assimp::assimp PkgConfig::WEBP PkgConfig::LIBZIP embree opencv_dnn opencv_aruco opencv_calib3d opencv_freetype opencv_imgcodecs opencv_imgproc opencv_core Threads::Threads ${CMAKE_DL_LIBS})
set_target_properties(mrc_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# The renderer, a library of its own (OpenGL 4.5 through libepoxy, headless contexts through EGL;
# no Qt), shared by the CLI, the studio and the headset. Its shaders are embedded from resources/.
set(MRC_SHADER_DIR ${PROJECT_SOURCE_DIR}/resources/shaders)
# Each file becomes MRC_<NAME>_<EXT> (mask.vert -> MRC_MASK_VERT) for shaders.h.in.
foreach(stage common.glsl splat.vert splat.frag geometry.vert geometry.frag mask.vert mask.frag composite.vert composite.frag
               sort_keys.comp bitonic.comp)
  string(TOUPPER ${stage} variable)
  string(REPLACE "." "_" variable "MRC_${variable}")
  file(READ ${MRC_SHADER_DIR}/${stage} ${variable})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MRC_SHADER_DIR}/${stage})
endforeach()
configure_file(src/render/shaders.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/mrc/render/shaders.h @ONLY)
add_library(mrc_render SHARED
  src/render/camera.cpp
  src/render/image.cpp
  src/render/splat_math.cpp
  src/render/splat_prepare.cpp
  src/render/sort.cpp
  src/render/cpu_rasterizer.cpp
  src/render/gl_context.cpp
  src/render/gl_program.cpp
  src/render/gl_geometry.cpp
  src/render/gl_target.cpp
  src/render/mask_layer.cpp
  src/render/renderer.cpp
  src/eval/viewpoints.cpp)  # viewpoints become the renderer's views
target_include_directories(mrc_render PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(mrc_render
  PUBLIC mrc_core
  PRIVATE mrc_project_options TBB::tbb PkgConfig::EPOXY opencv_imgcodecs opencv_imgproc opencv_core)
set_target_properties(mrc_render PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# Reports: HTML with offscreen-rendered pictures and charts (the PDF is Qt's printing of it, in
# mrcompare-pdf), so it needs the renderer as well as the engine.
add_library(mrc_report STATIC src/report/registration_report.cpp src/report/study_report.cpp src/report/study_figures.cpp)
target_include_directories(mrc_report PUBLIC include PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(mrc_report PUBLIC mrc_core mrc_render mrc_study PRIVATE mrc_project_options nlohmann_json::nlohmann_json opencv_imgproc opencv_core)

# The user study (plans, questionnaires, the SQLite study database, CSV export): Qt-free, shared by
# the CLI, the studio's console and the headset. The questionnaires are built in from resources/.
set(MRC_QUESTIONNAIRE_DIR ${PROJECT_SOURCE_DIR}/resources/questionnaires)
set(MRC_QUESTIONNAIRE_ENTRIES "")
foreach(name visual_consistency alignment nasa_tlx nasa_tlx_weights ssq umux_lite)
  file(READ ${MRC_QUESTIONNAIRE_DIR}/${name}.json text)
  string(APPEND MRC_QUESTIONNAIRE_ENTRIES "    {\"${name}\", R\"mrcq(${text})mrcq\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MRC_QUESTIONNAIRE_DIR}/${name}.json)
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/mrc/study/questionnaire_resources.h CONTENT
"// Generated from resources/questionnaires/*.json by core/CMakeLists.txt.
#pragma once
namespace mrc::study {
struct QuestionnaireResource { const char* id; const char* json; };
inline constexpr QuestionnaireResource kQuestionnaireResources[] = {
@MRC_QUESTIONNAIRE_ENTRIES@};
}  // namespace mrc::study
" @ONLY)
add_library(mrc_study STATIC
  src/study/design.cpp
  src/study/questionnaire.cpp
  src/study/scoring.cpp
  src/study/plan.cpp
  src/study/database.cpp
  src/study/progress.cpp
  src/study/export.cpp
  src/study/analysis.cpp
  src/study/simulated_study.cpp
  src/stats/clmm.cpp
  src/stats/inference.cpp
  src/stats/ordinal_table.cpp
  src/stats/simulate.cpp)
set_target_properties(mrc_study PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(mrc_study PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(mrc_study PUBLIC mrc_core nlohmann_json::nlohmann_json PRIVATE mrc_project_options PkgConfig::SQLITE3)

# The command line: a library (tests call it in-process) and the `mrcompare` executable.
add_library(mrc_cli STATIC
  src/cli/cli.cpp
  src/cli/commands/info.cpp
  src/cli/commands/demo.cpp
  src/cli/commands/plugins.cpp
  src/cli/commands/convert.cpp
  src/cli/commands/register.cpp
  src/cli/commands/scan_sim.cpp
  src/cli/commands/bench.cpp
  src/cli/commands/render.cpp
  src/cli/commands/report.cpp
  src/cli/commands/study.cpp
  src/cli/commands/study_fit.cpp
  src/cli/commands/study_report.cpp
  src/cli/print_pdf.cpp
  src/cli/commands/export.cpp
  src/cli/commands/eval.cpp
  src/cli/commands/eval_render.cpp
  src/cli/commands/eval_viewpoints.cpp)
target_link_libraries(mrc_cli PUBLIC mrc_core mrc_render mrc_report mrc_study PRIVATE mrc_project_options CLI11::CLI11 opencv_imgcodecs opencv_core)
target_include_directories(mrc_cli PRIVATE ${OpenCV_INCLUDE_DIRS})

add_executable(mrcompare src/cli/main.cpp)
target_link_libraries(mrcompare PRIVATE mrc_cli mrc_project_options)
set_target_properties(mrcompare PROPERTIES BUILD_RPATH "$ORIGIN/../lib")

install(TARGETS mrc_core mrc_render mrcompare)

# Man pages (one a command) and the bash completion, made by mrcompare from its own commands and
# help, so that they never say other than the program.
set(MRC_MAN_DIR ${CMAKE_BINARY_DIR}/man)
set(MRC_COMPLETION ${CMAKE_BINARY_DIR}/completion/mrcompare)
add_custom_command(OUTPUT ${MRC_MAN_DIR}/mrcompare.1 ${MRC_COMPLETION}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${MRC_MAN_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/completion
  COMMAND mrcompare --write-man-pages ${MRC_MAN_DIR}
  COMMAND mrcompare --write-bash-completion ${MRC_COMPLETION}
  DEPENDS mrcompare
  COMMENT "Man pages and bash completion from mrcompare's commands")
add_custom_target(mrc_man_pages ALL DEPENDS ${MRC_MAN_DIR}/mrcompare.1 ${MRC_COMPLETION})
install(DIRECTORY ${MRC_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
install(FILES ${MRC_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/bash-completion/completions)
