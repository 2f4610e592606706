find_package(benchmark REQUIRED)
add_executable(mrc_bench_formats bench_formats.cpp heap_accounting.h)
target_link_libraries(mrc_bench_formats PRIVATE mrc_core TBB::tbb benchmark::benchmark mrc_project_options)

# PCL's pipeline as the baseline: its templates stay in this one benchmark translation unit.
# Open3D's pipelines as the second baseline (Debian's libopen3d-dev, built without -march=native,
# as is this project: the Eigen ABI matches).
find_package(Open3D REQUIRED)  # Debian ships 0.16.1; its version file accepts exact matches only
add_executable(mrc_bench_registration bench_registration.cpp heap_accounting.h open3d_baseline.cpp open3d_baseline.h)
target_link_libraries(mrc_bench_registration PRIVATE mrc_core MRC::PCL TBB::tbb Open3D::Open3D mrc_project_options)
# GCC 12 warns (-Warray-bounds) inside Eigen's SSE loads as PCL's registration templates
# instantiate them; the code is PCL's and Eigen's, not ours.
target_compile_options(mrc_bench_registration PRIVATE -Wno-array-bounds)
target_compile_definitions(mrc_bench_registration PRIVATE MRC_SHARED_DATA_DIR="${MRC_SHARED_DATA_DIR}")

add_executable(mrc_bench_render bench_render.cpp)
target_link_libraries(mrc_bench_render PRIVATE mrc_render mrc_core TBB::tbb benchmark::benchmark PkgConfig::EPOXY mrc_project_options)

add_executable(mrc_bench_image_metrics bench_image_metrics.cpp)
target_link_libraries(mrc_bench_image_metrics PRIVATE mrc_core TBB::tbb mrc_project_options opencv_imgcodecs opencv_imgproc opencv_core)
target_include_directories(mrc_bench_image_metrics PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(mrc_bench_image_metrics PRIVATE MRC_SHARED_DATA_DIR="${MRC_SHARED_DATA_DIR}")
