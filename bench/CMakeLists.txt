# Benchmark programs (measure and print; never run as tests).
add_executable(sixdof_bench_f16 bench_f16.cpp)
target_link_libraries(sixdof_bench_f16 PRIVATE sixdof_core sixdof_reference)
target_compile_definitions(sixdof_bench_f16 PRIVATE
  SIXDOF_DEFAULT_DATA_DIR="${SIXDOF_DEFAULT_DATA_DIR}"
  SIXDOF_CASES_DIR="${SIXDOF_CASES_DIR}")

add_executable(sixdof_bench_lanes bench_lanes.cpp)
target_link_libraries(sixdof_bench_lanes PRIVATE sixdof_core sixdof_reference)
target_compile_definitions(sixdof_bench_lanes PRIVATE
  SIXDOF_DEFAULT_DATA_DIR="${SIXDOF_DEFAULT_DATA_DIR}"
  SIXDOF_CASES_DIR="${SIXDOF_CASES_DIR}")
