# The Landslide filters on synthetic inputs with known answers.
add_executable(filter_tests FiltersTest.cpp)
target_link_libraries(filter_tests PRIVATE Landslide::Filters VTK::CommonCore VTK::CommonDataModel GTest::gtest_main)
gtest_discover_tests(filter_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS filters)
