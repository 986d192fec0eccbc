# Benchmarks: built with the project, run by hand, never registered as tests.
add_executable(bench_sph_throughput SphThroughput.cpp)
target_link_libraries(bench_sph_throughput PRIVATE Landslide::core)
