# Benchmarks (not tests): cmake -DHAMILTON_BENCH=ON, then see docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
add_executable(bench_micro bench_micro.cpp)
target_link_libraries(bench_micro PRIVATE hamilton::grader benchmark::benchmark)
add_executable(bench_corpus bench_corpus.cpp)
target_link_libraries(bench_corpus PRIVATE hamilton::grader nlohmann_json::nlohmann_json)
add_executable(bench_solve bench_solve.cpp)
target_link_libraries(bench_solve PRIVATE hamilton::grader nlohmann_json::nlohmann_json)
