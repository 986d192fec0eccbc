#pragma once
// Limit equilibrium cross-check: Bishop's simplified method of slices on circular slip surfaces,
// and a search for the critical circle of a slope. Independent of SPH: users trust an SPH answer
// more when it sits next to the classical one.
#include <optional>

#include "landslide/geomech/SlopeGeometry.hpp"

namespace landslide {

struct SlipCircle {
  double xc = 0.0, yc = 0.0, radius = 0.0;
};

struct SoilStrength {
  double unit_weight = 20.0e3;  // gamma = rho g (N/m^3)
  double cohesion = 0.0;        // Pa
  double friction_angle = 0.0;  // degrees
};

struct BishopOptions {
  int slices = 100;
  double tolerance = 1e-6;  // on F between iterations
  int max_iterations = 200;
};

// Factor of safety of one circle (dry soil). The slip surface follows the circle and, where the circle
// dips below the fixed base, the base itself (the soil shears just above it). Returns nullopt for a
// circle that does not cut out a sliding mass inside the geometry.
std::optional<double> bishopFactorOfSafety(const SlopeGeometry& g, const SlipCircle& c, const SoilStrength& s,
                                           const BishopOptions& o = {});

struct CriticalCircle {
  SlipCircle circle;
  double factor_of_safety = 0.0;
};

// Grid search over centres and radii, then pattern-search refinement of the lowest factor of safety.
CriticalCircle findCriticalCircle(const SlopeGeometry& g, const SoilStrength& s, const BishopOptions& o = {});

// Cohesion at which the critical circle's factor of safety equals 1 (bisection; F grows with c).
double criticalCohesionLem(const SlopeGeometry& g, SoilStrength s, double tolerance = 1.0);

}  // namespace landslide
