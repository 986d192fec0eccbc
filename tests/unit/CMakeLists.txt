add_executable(unit_tests
  DruckerPragerTest.cpp
  KernelTest.cpp
  LimitEquilibriumTest.cpp
)
target_link_libraries(unit_tests PRIVATE Landslide::core GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
