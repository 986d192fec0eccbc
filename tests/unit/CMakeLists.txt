add_executable(unit_tests
  ArtificialStressFactorTest.cpp
  BalancedPartitionTest.cpp
  BroadPhaseTest.cpp
  ContactCalibrationTest.cpp
  CgalAgreementTest.cpp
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
# CGAL (a declared dependency, scripts/install-deps.sh) as the independent reference of our geometry.
find_package(CGAL REQUIRED)
target_link_libraries(unit_tests PRIVATE Landslide::core GTest::gtest_main CGAL::CGAL)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
