#pragma once
// What a laboratory DEM set-up reads off its grains: the angle of repose and solid fraction of a heap,
// and the solid fraction of a settled bed. Plain arithmetic on the grains (no VTK, no scene), so the
// command line and a ParaView filter could read the same figures.
#include <optional>

#include "landslide/dem/DemParticles.hpp"

namespace landslide::coupling {

struct HeapMeasures {
  double front = 0.0;       // deposit front (gap rule, 2 d)
  double apex_height = 0.0; // highest surface column
  int fit_columns = 0;
  std::optional<double> angle_deg, fit_rms, toe, solid_fraction;  // empty: too few columns to fit
};

// A heap against a back wall at x = 0 on a floor at y = 0, `d` the mean grain diameter, `slice` the
// periodic thickness. The free surface: the highest grain top in columns d wide from the back wall to
// the deposit front. The angle: a least-squares line through the columns whose surface lies between
// 20% and 80% of the apex height, away from the apex at the back wall and from the thin toe of grains
// that rolled out. The solid fraction: the grain volume of centres more than d below that line and
// above y = d, inside the fitted x range, over that region's area times the slice.
HeapMeasures measureHeap(const dem::DemParticles& p, double d, double slice);

// Solid fraction of a settled bed of width `width` (x from 0) in a slice: the grain volume of centres
// between 20% and 80% of the bed height, away from the floor and the free surface, over that layer.
double bedSolidFraction(const dem::DemParticles& p, double width, double slice);

// The planar run-out laws of granular column collapse, (L_inf - L0)/L0 against the aspect ratio
// a = H0/L0, as quoted for Lube et al. (2005): 1.2 a (a < 2.3), 1.9 a^(2/3) beyond; and Lajeunesse et
// al. (2005): 1.2 a (a < 1.8), 1.9 a^(2/3) (a > 2.8), transitional between (empty there).
double lubeRunout(double a);
std::optional<double> lajeunesseRunout(double a);
// The aluminium-rod laws of Nguyen, Bui et al. for a > 0.65 (empty below), as quoted in issue 15:
// d/d0 = 4.30 a^0.72 (run-out ratio) and h0/h_inf = 1.42 a^(2/3) (initial over final height).
std::optional<double> nguyenRunoutRatio(double a);
std::optional<double> nguyenHeightRatio(double a);

}  // namespace landslide::coupling
