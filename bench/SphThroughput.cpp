// SPH throughput on the reference slope: particle-steps per second, wall time and peak memory, for
// plane strain and a 3D periodic slice. Run by hand (bench/README.md); never part of the test suite.
// With --dimension D --spacing S [--width W] [--steps N]: one slope only, printed as one JSON object
// (bench/throughput_scaling.py runs one process per size, so that the peak RSS is that size's).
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

void measure(const char* label, const SolverSettings& s, int steps, bool json = false) {
  SphSolver solver(s);
  for (int i = 0; i < 20; ++i) solver.step();  // first neighbour build and warm caches
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) solver.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const auto& p = solver.particles();
  if (json) {
    std::printf("{\"code\": \"landslide-sph\", \"dimension\": %d, \"spacing_m\": %g, \"threads\": %d, "
                "\"particles\": %zu, \"boundary_particles\": %zu, \"steps\": %d, \"wall_s\": %.4f, "
                "\"particle_steps_per_second\": %.4g, \"peak_rss_mib\": %.1f}\n",
                s.domain.dimension, s.discretisation.spacing, omp_get_max_threads(), p.soilCount(),
                p.boundaryCount(), steps, wall, p.soilCount() * steps / wall, ru.ru_maxrss / 1024.0);
    return;
  }
  std::printf("%-28s soil %7zu boundary %6zu threads %d steps %5d wall %7.2f s  %.3g soil particle-steps/s  "
              "%.3g all particle-steps/s  peak RSS %.0f MiB\n",
              label, p.soilCount(), p.boundaryCount(), omp_get_max_threads(), steps, wall,
              p.soilCount() * steps / wall, p.size() * steps / wall, ru.ru_maxrss / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]).rfind("--", 0) == 0) {
    int dimension = 2, steps = 100;
    double spacing = 0.5, width = 1.0;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string k = argv[i];
      if (k == "--dimension") dimension = std::atoi(argv[i + 1]);
      else if (k == "--spacing") spacing = std::atof(argv[i + 1]);
      else if (k == "--width") width = std::atof(argv[i + 1]);
      else if (k == "--steps") steps = std::atoi(argv[i + 1]);
      else {
        std::fprintf(stderr, "error: unknown option %s; allowed: --dimension --spacing --width --steps\n", k.c_str());
        return 2;
      }
    }
    measure("", referenceSlope(dimension, spacing, width), steps, true);
    return 0;
  }
  const int steps = argc > 1 ? std::atoi(argv[1]) : 1000;
  measure("2D, dx 0.5 m", referenceSlope(2, 0.5, 1.0), steps);
  measure("2D, dx 0.25 m", referenceSlope(2, 0.25, 1.0), steps);
  measure("3D slice 3 m, dx 0.5 m", referenceSlope(3, 0.5, 3.0), steps / 4);
  measure("3D slice 2 m, dx 0.25 m", referenceSlope(3, 0.25, 2.0), steps / 10);
  return 0;
}
