find_package(benchmark REQUIRED)

add_executable(bench_lem bench_lem.cc)
target_link_libraries(bench_lem PRIVATE slopelab_lem benchmark::benchmark OpenMP::OpenMP_CXX)
target_compile_definitions(bench_lem PRIVATE SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_sph bench_sph.cc)
target_link_libraries(bench_sph PRIVATE slopelab_sph benchmark::benchmark OpenMP::OpenMP_CXX)
target_compile_definitions(bench_sph PRIVATE SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_seepage bench_seepage.cc)
target_link_libraries(bench_seepage PRIVATE slopelab_fem benchmark::benchmark)
target_compile_definitions(bench_seepage PRIVATE SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_fem_srm bench_fem_srm.cc)
target_link_libraries(bench_fem_srm PRIVATE slopelab_coupling_fe benchmark::benchmark)
target_compile_definitions(bench_fem_srm PRIVATE SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-process start-up of the two executables (docs/performance.md).
add_executable(bench_startup bench_startup.cc)
target_link_libraries(bench_startup PRIVATE benchmark::benchmark)
target_compile_definitions(bench_startup PRIVATE SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLOPELAB_EXECUTABLE="$<TARGET_FILE:slopelab>" SLOPELAB_FULL_EXECUTABLE="$<TARGET_FILE:slopelab-full>")
add_dependencies(bench_startup slopelab)
