find_package(benchmark REQUIRED)
add_executable(mrc_bench_formats bench_formats.cpp heap_accounting.h)
target_link_libraries(mrc_bench_formats PRIVATE mrc_core benchmark::benchmark mrc_project_options)

# PCL's pipeline as the baseline: its templates stay in this one benchmark translation unit.
add_executable(mrc_bench_registration bench_registration.cpp heap_accounting.h)
target_link_libraries(mrc_bench_registration PRIVATE mrc_core MRC::PCL TBB::tbb mrc_project_options)
# GCC 12 warns (-Warray-bounds) inside Eigen's SSE loads as PCL's registration templates
# instantiate them; the code is PCL's and Eigen's, not ours.
target_compile_options(mrc_bench_registration PRIVATE -Wno-array-bounds)
