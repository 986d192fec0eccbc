#pragma once
// Fixed boundary ("dummy") particles: each step their stress and velocity are extrapolated from
// the soil around them (Adami, Hu & Adams 2012), so the wall neither sucks nor repels.
// Fixed walls mirror the velocity (no slip); roller walls mirror only its normal part (free slip), as do
// friction walls, whose tangential traction is Coulomb friction on their normal push instead.
//
// Why friction walls: a no-slip wall resists sliding only through the soil's own shear stress next to
// it, which is at most alpha times its pressure. A cohesionless sheet spreading at a run-out's front is
// stress-free (its strain is extension: the return mapping puts it at the apex), so it slides over a
// no-slip base as over a frictionless one, further the finer the spacing (a thinner sheet). The wall's
// push holds the sheet's weight whatever its stress, so friction on that push decelerates it by mu g.
#include "landslide/BalancedPartition.hpp"
#include "landslide/Domain.hpp"
#include "landslide/geomech/SlopeGeometry.hpp"
#include "landslide/sph/NeighbourList.hpp"
#include "landslide/sph/ParticleSet.hpp"
#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

class WallBoundary {
 public:
  // `friction`: Coulomb's mu of the friction walls.
  WallBoundary(const SmoothingKernel& kernel, const Domain& domain, const WallPlanes& planes, double friction = 0.0)
      : kernel_(kernel), domain_(domain), planes_(planes), friction_(friction) {}
  // Wall stress from the soil stress plus the weight of soil between (Adami et al. 2012, eq. 27).
  void extrapolateStress(ParticleSet& p, const NeighbourList& neighbours, const Vec3& gravity) const;
  // Wall velocity mirrored from the soil velocity (whole for no slip, normal part for rollers).
  void extrapolateVelocity(ParticleSet& p, const NeighbourList& neighbours) const;
  // The dummy particles push back only through the pressure they are given, which a fast, thin,
  // stress-free sheet of soil (a c = 0 front hitting a wall) does not build up: such a particle would
  // pass through the wall, most easily at a corner. A soil particle that crossed a wall plane within the
  // wall's height is put back on the plane and its velocity into the wall removed (a perfectly
  // inelastic wall), so the soil stays in at any speed. One soil particle's position and velocity;
  // the solver calls it in its drift.
  void keepInside(Vec3& x, Vec3& v) const;
  // Coulomb friction of the friction walls on the soil they push (wall_push, from computeForces): a
  // tangential acceleration against the sliding velocity the step would give, of at most mu |push|, and
  // no more than stops that sliding within dt (sticking). Adds to the soil's acceleration; after the
  // body forces, before the kick.
  void applyFriction(ParticleSet& p, double dt) const;

 private:
  // Kernel-weighted sums over the soil neighbours of every wall particle, split between the threads by
  // `cuts` (the wall particles far from the soil have no soil neighbour to sum: the work is uneven).
  template <class Accumulate, class Finish>
  void forEachWall(BalancedPartition& cuts, ParticleSet& p, const NeighbourList& neighbours, Accumulate&& acc,
                   Finish&& finish) const;

  const SmoothingKernel& kernel_;
  Domain domain_;
  WallPlanes planes_;
  double friction_;
  mutable BalancedPartition stress_cuts_, velocity_cuts_;
};

}  // namespace landslide
