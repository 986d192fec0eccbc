// DEM throughput on a dense bed of about 20,000 grains (spheres, then super-quadrics) under gravity in
// a periodic slice: particle-steps per second, contacts per grain, wall time and peak memory.
// Run by hand (bench/README.md); never part of the test suite.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <random>
#include <string>

#include "landslide/dem/DemSolver.hpp"

using namespace landslide;
using namespace landslide::dem;

namespace {

// A simple-cubic bed, nx x ny x nz grains of semi-axes `a` at pitch 0.995 x 2a (slightly overlapping,
// so every grain starts with its six contacts), orientations perturbed by a few degrees.
void measure(const char* label, const SuperQuadric& shape, int nx, int ny, int nz, int steps) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 0.03);
  DemParticles p;
  const Vec3 pitch = 2.0 * 0.995 * shape.semiAxes();
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        Quat q = Quat::Identity();
        if (!shape.isSphere()) q = Quat(1.0, g(rng), g(rng), g(rng)).normalized();
        p.add(shape, 2500.0, Vec3((i + 0.5) * pitch.x(), (j + 0.5) * pitch.y(), (k + 0.5) * pitch.z()), q);
      }
  DemSettings s;
  s.periodic_z = true;
  s.width = nz * pitch.z();
  const double m = 2500.0 * shape.volume();
  s.contact.normal_stiffness = m * std::pow(1.0 / (0.02 * 2.0 * shape.equivalentRadius()), 2);
  s.contact.friction = 0.5;
  s.time_step_fraction = 0.1;
  DemSolver solver(s, std::move(p));
  solver.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
  solver.addPlane({"left", Vec3::Zero(), Vec3::UnitX(), true});
  solver.addPlane({"right", Vec3(nx * pitch.x(), 0, 0), -Vec3::UnitX(), true});
  for (int i = 0; i < 20; ++i) solver.step();
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t contacts = 0;
  for (int i = 0; i < steps; ++i) {
    solver.step();
    contacts += solver.diagnostics().pair_contacts;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double n = static_cast<double>(solver.particles().size());
  std::printf("%-34s %6.0f grains %5.2f contacts/grain %10.3g particle-steps/s %7.2f s wall %6.0f MiB peak RSS\n",
              label, n, 2.0 * contacts / (n * steps), n * steps / wall, wall, u.ru_maxrss / 1024.0);
}

}  // namespace

// Usage: bench_dem_throughput [STEPS] [spheres|ellipsoids|superquadrics]  (default 200 steps, all three)
int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 200;
  const std::string only = argc > 2 ? argv[2] : "";
  struct Bed {
    const char* name;
    const char* label;
    SuperQuadric shape;
  };
  const Bed beds[] = {
      {"spheres", "spheres d = 1 cm", SuperQuadric::sphere(0.005)},
      {"ellipsoids", "ellipsoids 1 : 0.8 : 0.7, n = 2", SuperQuadric(Vec3(0.006, 0.0048, 0.0042), 2.0)},
      {"superquadrics", "super-quadrics 1 : 0.8 : 0.7, n = 4", SuperQuadric(Vec3(0.006, 0.0048, 0.0042), 4.0)}};
  if (!only.empty() && std::none_of(std::begin(beds), std::end(beds), [&](const Bed& b) { return only == b.name; })) {
    std::fprintf(stderr, "bench_dem_throughput: bed '%s' unknown; allowed: spheres, ellipsoids, superquadrics\n", only.c_str());
    return 2;
  }
  std::printf("DEM throughput, %d OpenMP threads, %d steps each\n", omp_get_max_threads(), steps);
  for (const Bed& b : beds)
    if (only.empty() || only == b.name) measure(b.label, b.shape, 50, 20, 20, steps);
  return 0;
}
