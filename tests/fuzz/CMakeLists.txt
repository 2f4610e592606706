# Fuzzing. Always: a replay executable that runs every corpus file (seeds + crashers) through the
# targets under ctest. With MRC_BUILD_FUZZERS (clang): one libFuzzer binary per target; run them
# with `./mrc fuzz [TARGET] [SECONDS]`.
add_library(mrc_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(mrc_fuzz_targets PUBLIC mrc_core PRIVATE mrc_project_options)

set(MRC_FUZZ_TARGET_NAMES ply_point_cloud ply_gaussians compressed_ply spz splat ksplat pcd text_points quest_scan sog obj)
set(MRC_FUZZ_FUNCTIONS plyPointCloud plyGaussians compressedPly spz splat ksplat pcd textPoints questScan sog obj)

if(MRC_BUILD_TESTS)
  add_executable(mrc_fuzz_replay replay_corpus.cpp)
  target_link_libraries(mrc_fuzz_replay PRIVATE mrc_fuzz_targets mrc_project_options)
  get_filename_component(shared ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
  # Seeds from the shared real files, where they exist, plus the committed corpus.
  set(seeds_ply_point_cloud ${shared}/registration/smallgicp-source.ply)
  set(seeds_ply_gaussians ${shared}/gaussians/splatapult-test.ply)
  set(seeds_compressed_ply ${shared}/gaussians/guitar.compressed.ply)
  set(seeds_spz ${shared}/gaussians/fixtures-minimal-v2.spz ${shared}/gaussians/fixtures-minimal-v3.spz
                ${shared}/gaussians/fixtures-minimal-v4.spz ${shared}/gaussians/fixtures-minimal-raw.spz)
  set(seeds_splat ${shared}/gaussians/fixtures-minimal.splat)
  set(seeds_ksplat ${shared}/gaussians/fixtures-minimal.ksplat)
  set(seeds_pcd ${shared}/registration/pcl-bun0.pcd ${shared}/registration/pcl-office1_keypoints.pcd)
  set(seeds_text_points "")
  set(seeds_quest_scan "")
  set(seeds_sog "")
  set(seeds_obj ${shared}/meshes/tinyobjloader-cornell_box.obj)
  foreach(target IN LISTS MRC_FUZZ_TARGET_NAMES)
    add_test(NAME fuzz.replay.${target}
      COMMAND mrc_fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${seeds_${target}})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz)
  endforeach()
endif()

if(MRC_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRC_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  foreach(target function IN ZIP_LISTS MRC_FUZZ_TARGET_NAMES MRC_FUZZ_FUNCTIONS)
    add_executable(fuzz_${target} libfuzzer_entry.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE MRC_FUZZ_TARGET=${function})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE mrc_fuzz_targets)
  endforeach()
endif()
