# Benchmarks are programs, not tests: speed targets live here, never in timed unit tests.
find_package(benchmark REQUIRED)
add_executable(bench_evaluate bench_evaluate.cpp)
target_link_libraries(bench_evaluate PRIVATE swimbench::optimizer benchmark::benchmark swimbench_flags)
set_target_properties(bench_evaluate PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/benchmarks")
add_executable(bench_can bench_can.cpp)
target_link_libraries(bench_can PRIVATE swimbench::drivers benchmark::benchmark swimbench_flags)
set_target_properties(bench_can PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/benchmarks")
