#pragma once
// Settings shared by the validation tests: the paper's soil (Table 1) in a flat-topped column.
#include "landslide/sph/SphSolver.hpp"

namespace landslide::testing {

inline SolverSettings flatColumn(int dimension, double depth, double width, double spacing) {
  SolverSettings s;
  s.domain.dimension = dimension;
  s.geometry.surface = {{0.0, depth}, {width, depth}};
  s.geometry.base = 0.0;
  s.geometry.width = 3.0;
  s.discretisation.spacing = spacing;
  s.constitutive_model = "linear_elastic";
  s.material = MaterialParameters{};  // E = 200 MPa, nu = 0.25, rho = 2038
  s.loading.mode = LoadingMode::Gravity;
  s.time.end = 5.0;
  s.time.output_interval = 1e9;
  s.failure.slope_height = depth;
  return s;
}

// Observer that keeps nothing: the tests read the solver's state directly.
struct NullObserver : SolverObserver {};

}  // namespace landslide::testing
