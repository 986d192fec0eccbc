#pragma once
// Everything a DEM run needs to continue exactly where it stopped: the grains, the contact
// histories, the clock, which walls are on, and where the scene's run was (its phase). Written to and
// read from DEM checkpoints (core/io); the solver fills and restores it, the core knows no HDF5.
#include <cstdint>
#include <string>
#include <vector>

#include "landslide/Types.hpp"
#include "landslide/dem/ContactModel.hpp"

namespace landslide::dem {

struct DemContactRecord {
  std::uint64_t key = 0;  // particle indices (pairs) or particle, wall and element (walls)
  ContactHistory history;
};

// Where the driver of a scene was; the solver does not read it.
struct DemRunProgress {
  std::string phase;            // "settle", "runout", "incline" or "done"
  double next_history = 0.0, next_output = 0.0;
  bool settle_rest_reached = false;
  double settle_end_time = 0.0;  // when the settling phase ended
  double release_time = 0.0, initial_height = 0.0;
  bool runout_rest_reached = false;
  Vec3 incline_start = Vec3::Zero();
};

struct DemState {
  double time = 0.0, time_step = 0.0, rest_since = -1.0;
  double peak_kinetic_energy = 0.0;  // of the run so far (the peak-fraction rest criterion)
  std::uint64_t step = 0;
  bool forces_valid = false;
  // Particles (structure of arrays, as DemParticles; shapes as semi-axes and blockiness).
  std::vector<std::int64_t> id;
  std::vector<Vec3> semi_axes;
  std::vector<double> blockiness, mass;
  std::vector<Vec3> inertia, position, initial_position, velocity, force, torque, angular_momentum,
      angular_velocity;
  std::vector<Eigen::Vector4d> orientation;  // quaternion (w, x, y, z)
  // Contacts, sorted by key.
  std::vector<DemContactRecord> pair_contacts, wall_contacts;
  // Walls by name, in the order they were added (planes, then meshes), and whether each is on.
  std::vector<std::string> wall_names;
  std::vector<std::uint8_t> wall_active;
  DemRunProgress progress;
};

class DemParticles;
// The particle fields of a state, and back. Mass, inertia and orientation are stored, not
// recomputed, so that a restored particle is the one that was stored, bit for bit. particlesOf()
// throws std::invalid_argument when the fields differ in length or a shape or mass is not valid.
void storeParticles(const DemParticles& particles, DemState& state);
DemParticles particlesOf(const DemState& state);

}  // namespace landslide::dem
