find_package(benchmark REQUIRED)
add_executable(mrc_bench_ply bench_ply.cpp)
target_link_libraries(mrc_bench_ply PRIVATE mrc_core benchmark::benchmark mrc_project_options)
