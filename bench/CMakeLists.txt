# Benchmarks: built with the project, run by hand, never registered as tests.
add_executable(bench_sph_throughput SphThroughput.cpp)
target_link_libraries(bench_sph_throughput PRIVATE Landslide::core)

add_executable(bench_scene_fuzz SceneFuzz.cpp)
target_compile_definitions(bench_scene_fuzz PRIVATE LANDSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_scene_fuzz PRIVATE landslide_app)

add_executable(bench_dem_throughput DemThroughput.cpp)
target_link_libraries(bench_dem_throughput PRIVATE Landslide::core)

find_package(CGAL REQUIRED)
add_executable(bench_cgal_comparison CgalComparison.cpp)
target_link_libraries(bench_cgal_comparison PRIVATE Landslide::core CGAL::CGAL)

# The bed that bench/liggghts_side_by_side.sh runs in both codes with the same values.
add_executable(bench_dem_bed DemBed.cpp)
target_link_libraries(bench_dem_bed PRIVATE Landslide::core)

# Geostatic-stress and elastic-wave errors against spacing, on the validation tests' own columns.
add_executable(bench_sph_convergence SphConvergence.cpp)
target_include_directories(bench_sph_convergence PRIVATE ${PROJECT_SOURCE_DIR}/tests/validation)
target_link_libraries(bench_sph_convergence PRIVATE Landslide::core)
