# The command line as users drive it: end-to-end runs and bad-input handling.
add_executable(cli_tests
  AnalyzeTest.cpp
  BadInputTest.cpp
  DefaultSceneTest.cpp
  DemRestartTest.cpp
  DemSceneTest.cpp
  DiskFullTest.cpp
  LandslideTest.cpp
  LemCommandTest.cpp
  NumericalFailureTest.cpp
  RestartTest.cpp
  StrengthSearchTest.cpp
  SceneDocsTest.cpp
  SceneFuzzTest.cpp
  SphColumnCollapseTest.cpp
  SphRunoutTest.cpp
)
target_compile_definitions(cli_tests PRIVATE
  LANDSLIDE_EXE="$<TARGET_FILE:landslide>"
  LANDSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LANDSLIDE_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(cli_tests PRIVATE landslide_app Landslide::io GTest::gtest_main VTK::IOXML)
add_dependencies(cli_tests landslide)
vtk_module_autoinit(TARGETS cli_tests MODULES VTK::IOXML)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
