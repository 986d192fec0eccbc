# Physics validation against analytic references.
add_executable(validation_tests
  DemContactLawTest.cpp
  DemStabilityTest.cpp
  ElasticWaveTest.cpp
  GeostaticTest.cpp
  NumericalStabilityTest.cpp
  SlopeStabilityTest.cpp
  StateGuardTest.cpp
  TensileInstabilityTest.cpp
  SliceCriticalCohesionTest.cpp
  ColumnCollapseTest.cpp
  FrictionWallTest.cpp
)
target_link_libraries(validation_tests PRIVATE Landslide::core GTest::gtest_main)
gtest_discover_tests(validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation)
