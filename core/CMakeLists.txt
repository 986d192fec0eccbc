# The physics: plain C++ with Eigen and OpenMP, no VTK.
add_library(landslide_core
  src/ConstitutiveModel.cpp
  src/CubicSplineKernel.cpp
  src/DruckerPragerModel.cpp
  src/FailureDetector.cpp
  src/LimitEquilibrium.cpp
  src/LinearElasticModel.cpp
  src/NeighbourList.cpp
  src/ParticleSet.cpp
  src/SlopeGeometry.cpp
  src/SmoothingKernel.cpp
  src/SphEquations.cpp
  src/SphSolver.cpp
  src/WallBoundary.cpp
  src/WendlandC2Kernel.cpp
)
add_library(Landslide::core ALIAS landslide_core)
target_include_directories(landslide_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(landslide_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(landslide_core PRIVATE -Wall -Wextra)
