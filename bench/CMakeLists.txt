# Google Benchmark targets (run by hand: build/bench/sv_benchmarks). Figures quoted in issues come
# from these and from the CLI's bench commands, never from timed unit tests.
find_package(benchmark REQUIRED)
file(GLOB SV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(sv_benchmarks ${SV_BENCH_SOURCES})
target_link_libraries(sv_benchmarks PRIVATE sv_vision sv_calibration benchmark::benchmark benchmark::benchmark_main sv_warnings opencv_calib3d)

# The long-run memory check (docs/robustness.md, "Long runs"): 20000 frames, resident memory flat.
add_executable(sv_long_run_memory long_run_memory.cpp)
target_link_libraries(sv_long_run_memory PRIVATE sv_vision sv_warnings)
