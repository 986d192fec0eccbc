#pragma once
// What a geotechnical engineer reads off a DEM deposit: the front of the continuous mass, the run-out
// beyond the toe, the travel angle (Heim's Fahrboeschung: fall height of the crown to the tip over the
// horizontal reach), the deposit's thickness profile and volume, and the fraction of the mass that
// stopped on the failed slip plane (upslope of the slip surface's lower exit) rather than the floor.
#include <vector>

#include "landslide/coupling/RunoutGround.hpp"
#include "landslide/dem/DemParticles.hpp"

namespace landslide::coupling {

// The front of the continuous mass, as the experiments see a deposit (the surface profile of Lajeunesse
// et al. 2005, the photographs of Lube et al. 2005), not the single grains scattered ahead of it: from
// the median body forward, in bins of two `size`s (a grain diameter, an SPH spacing) along x, the mass
// ends before the first bin whose solid thickness (the bodies' volume over the bin's area) is under a
// quarter of `size`. A monolayer of spheres packed flat is 0.6 d thick: a bin under 0.25 d is
// less than half covered. By volume, the rule does not depend on the slice's thickness, as a rule on the
// gaps between grains along x did (a thicker slice has more grains a bin, and its sparse tail closed up
// into "continuous" mass: a = 1 ran out 2.15, 2.6 and 3.6 L0 in slices 4, 10 and 20 grains thick).
// Bodies beyond the front are counted as detached. `min_thickness` (m), where larger than the quarter size,
// is the thinnest deposit counted instead: a continuum's spreading sheet is one or two particles thick at
// any spacing, so the quarter spacing follows it further as the spacing shrinks, and a thickness fixed in
// metres leaves it out (runout.front_thickness; the SPH column collapse's front then converges as its
// surface does, bench/README).
struct DepositFront {
  double x = 0.0;
  std::size_t detached = 0;
  double thickness = 0.0;  // the least solid thickness a bin needed to count (m): frontThickness
};
struct FrontBody {
  double back = 0.0, front = 0.0;  // x extent
  double volume = 0.0;             // solid volume (m^3; SPH in plane strain: per `slice` of 1 m)
};
DepositFront depositFront(std::vector<FrontBody> bodies, double size, double slice, double min_thickness = 0.0);
DepositFront depositFront(const dem::DemParticles& p, double size, double slice, double min_thickness = 0.0);
// The solid thickness a bin must reach to count as deposit: a quarter of `size`, or min_thickness if larger.
double frontThickness(double size, double min_thickness);

struct DepositProfile {
  double x0 = 0.0, bin = 1.0;
  std::vector<double> thickness;  // m above the run-out ground, per bin (0 where no grain)
};

struct DepositMeasures {
  double front_x = 0.0;
  double runout_distance = 0.0;   // front beyond the slip surface's lower exit (m)
  double travel_angle_deg = 0.0;  // atan(fall height / reach), crown to tip
  double fraction_on_slip_plane = 0.0;  // mass fraction with centre upslope of the lower exit
  double volume = 0.0;            // bulk volume under the deposit's top surface (m^3, in the slice)
  double max_thickness = 0.0;
  std::size_t detached = 0;
  double front_thickness = 0.0;   // the front's least solid thickness (m), DepositFront::thickness
  DepositProfile profile;
};

// `crown` is the upper end of the slip surface (the top of the failed mass), `slice` the DEM slice
// thickness, `bin` the profile's bin width (two grains); the front's bins are half of it; min_thickness
// as for depositFront.
DepositMeasures measureDeposit(const dem::DemParticles& p, const RunoutGround& ground, const Point2& crown,
                               double slice, double bin, double min_thickness = 0.0);
// The same on any bodies (SPH particles: x -+ dx/2, top y + dx/2), so a continuum run-out is measured
// as the grains' is.
struct DepositBody {
  double x = 0.0, back = 0.0, front = 0.0, top = 0.0, mass = 0.0, volume = 0.0;
};
DepositMeasures measureDeposit(const std::vector<DepositBody>& bodies, const RunoutGround& ground,
                               const Point2& crown, double slice, double bin, double min_thickness = 0.0);

// The speed of a run-out's front: the mass-weighted mean speed of the `leading` bodies furthest in +x
// among the first `count` of `position`/`velocity`/`mass` (at least one). The gap-rule front jumps when a
// body joins or leaves the continuous mass, so its time derivative is no speed; the front material's own
// speed is what the paper quotes (Figure 6a). The DEM run-out takes 5% of its grains, the SPH run-out 5%
// of its mobilised particles.
double frontMaterialSpeed(const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
                          const std::vector<double>& mass, std::size_t count, std::size_t leading);

double topOf(const dem::DemParticles& p, std::size_t i);
// The highest grain top (0 without grains): a bed's or a column's height above y = 0.
double highestTop(const dem::DemParticles& p);
double frontOf(const dem::DemParticles& p, std::size_t i);

}  // namespace landslide::coupling
