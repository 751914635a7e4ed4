find_package(benchmark REQUIRED)
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE creepdem benchmark::benchmark creepdem_warnings)
