# Benchmarks (bench/run.sh builds them in build/bench and prints the ratios).
add_executable(orient_bench_gen gen.cpp)
add_executable(orient_bench_floor floor.cpp)
add_executable(orient_bench_json_designs json_designs.cpp)
target_link_libraries(orient_bench_json_designs PRIVATE nlohmann_json::nlohmann_json)
add_executable(orient_bench_blocks blocks.cpp)
target_link_libraries(orient_bench_blocks PRIVATE orient_io)
