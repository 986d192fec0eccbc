#pragma once
// Settings shared by the validation tests: the paper's soil (Table 1) in a flat-topped column.
#include <vector>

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

// The elastic column of flatColumn (H deep, `width` wide) suddenly loaded by undamped gravity rings in
// its fundamental uniaxial-strain mode, T = 4 H / c_p. The period is measured from the top layer's mean
// vertical displacement over five periods: the time between its first and last upward crossings of its
// mean, over the crossings' count less one.
struct ElasticRing {
  double period = 0.0, expected = 0.0;
  std::size_t crossings = 0, particles = 0, steps = 0;
};

inline ElasticRing ringElasticColumn(SolverSettings s, double H) {
  s.loading.mode = LoadingMode::Dynamic;
  s.sph.viscosity_alpha = 0.05;  // light artificial viscosity: the period must not depend on it
  SphSolver solver(s);
  ElasticRing ring;
  ring.expected = 4.0 * H / s.material.pWaveSpeed();
  const ParticleSet& p = solver.particles();
  std::vector<std::size_t> top;
  for (std::size_t a = 0; a < p.soilCount(); ++a)
    if (p.initial_position[a].y() > H - s.discretisation.spacing) top.push_back(a);
  std::vector<double> t, u;
  while (solver.time() < 5.0 * ring.expected) {
    solver.step();
    double sum = 0.0;
    for (std::size_t a : top) sum += p.position[a].y() - p.initial_position[a].y();
    t.push_back(solver.time());
    u.push_back(sum / top.size());
  }
  double mean = 0.0;
  for (double x : u) mean += x;
  mean /= u.size();
  std::vector<double> up;  // upward crossings of the mean, linearly interpolated
  for (std::size_t i = 1; i < u.size(); ++i)
    if (u[i - 1] < mean && u[i] >= mean) up.push_back(t[i - 1] + (mean - u[i - 1]) / (u[i] - u[i - 1]) * (t[i] - t[i - 1]));
  ring.crossings = up.size();
  ring.particles = p.soilCount();
  ring.steps = solver.stepCount();
  if (up.size() >= 2) ring.period = (up.back() - up.front()) / (up.size() - 1);
  return ring;
}

}  // namespace landslide::testing
