#pragma once
// The failure line of a collapsing column: the back boundary of the soil that has yielded, fitted as a
// straight line. A column released against a back wall fails along a plane from its toe; its angle from
// the horizontal is 45 + phi/2 for a Coulomb material (Rankine's active wedge), the orientation of a
// shear band in a non-associated one lies between 45 + psi/2 (Roscoe) and that (Vardoulakis 1980).
// Plain arithmetic on particle positions and plastic strains (no VTK), for the run's summary, the tests
// and a filter alike.
#include <vector>

#include "landslide/Types.hpp"

namespace landslide::coupling {

struct FailureLine {
  bool found = false;
  double angle_deg = 0.0;   // from the horizontal, rising away from the toe
  double toe_x = 0.0;       // where the line meets y = base
  double rms = 0.0;         // m, scatter of the boundary points about the line
  int rows = 0;             // rows of particles the fit used
};

// `position`/`plastic_strain` of the soil particles, `spacing` the lattice spacing, `base` and `height`
// the column's base and initial height. In each row one spacing high between 15% and 85% of the height
// (away from the toe's corner and the crest), the yielded particle (plastic strain >= `threshold`)
// furthest back (smallest x) marks the boundary; a least-squares line x(y) through those points gives
// the angle. Fewer than four rows with a yielded particle: not found.
FailureLine measureFailureLine(const std::vector<Vec3>& position, const std::vector<double>& plastic_strain,
                               double spacing, double base, double height, double threshold);

}  // namespace landslide::coupling
