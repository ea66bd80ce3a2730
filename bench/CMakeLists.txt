# Benchmarks: heavy runs that print ratios against a baseline, never run by ctest.
add_executable(geode_bench_dice dice.cpp)
target_link_libraries(geode_bench_dice PRIVATE geode_io geode_mesher)
