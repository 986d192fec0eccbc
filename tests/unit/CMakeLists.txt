add_executable(unit_tests
  ContactCalibrationTest.cpp
  CouplingTest.cpp
  DemContactGeometryTest.cpp
  DemRollingResistanceLawTest.cpp
  DemTangentialLawTest.cpp
  DruckerPragerTest.cpp
  FailureDetectorTest.cpp
  JaumannRateTest.cpp
  KernelTest.cpp
  LimitEquilibriumTest.cpp
  SuperQuadricTest.cpp
)
target_link_libraries(unit_tests PRIVATE Landslide::core GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
