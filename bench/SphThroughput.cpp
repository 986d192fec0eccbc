// SPH throughput on the reference slope: particle-steps per second, wall time and peak memory, for
// plane strain and a 3D periodic slice. Run by hand (bench/README.md); never part of the test suite.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "landslide/sph/SphSolver.hpp"

using namespace landslide;

namespace {

SolverSettings referenceSlope(int dimension, double spacing, double width) {
  SolverSettings s;
  s.domain.dimension = dimension;
  s.geometry.surface = {{0, 10}, {15, 10}, {35, 0}, {50, 0}};
  s.geometry.width = width;
  s.discretisation.spacing = spacing;
  s.failure.slope_height = 10.0;
  return s;
}

void measure(const char* label, const SolverSettings& s, int steps) {
  SphSolver solver(s);
  for (int i = 0; i < 20; ++i) solver.step();  // first neighbour build and warm caches
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) solver.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const auto& p = solver.particles();
  std::printf("%-28s soil %7zu boundary %6zu threads %d steps %5d wall %7.2f s  %.3g soil particle-steps/s  "
              "%.3g all particle-steps/s  peak RSS %.0f MiB\n",
              label, p.soilCount(), p.boundaryCount(), omp_get_max_threads(), steps, wall,
              p.soilCount() * steps / wall, p.size() * steps / wall, ru.ru_maxrss / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 1000;
  measure("2D, dx 0.5 m", referenceSlope(2, 0.5, 1.0), steps);
  measure("2D, dx 0.25 m", referenceSlope(2, 0.25, 1.0), steps);
  measure("3D slice 3 m, dx 0.5 m", referenceSlope(3, 0.5, 3.0), steps / 4);
  measure("3D slice 2 m, dx 0.25 m", referenceSlope(3, 0.25, 2.0), steps / 10);
  return 0;
}
