#pragma once
// Everything a run needs to continue exactly where it stopped: the particles, the clock, the stage
// and the failure detector's memory. Written to and read from checkpoints (core/io).
#include <cstdint>
#include <string>
#include <vector>

#include "landslide/Types.hpp"

namespace landslide {

struct SolverState {
  // Clock and stage.
  double time = 0.0;
  std::uint64_t step = 0;
  std::string stage;          // "gravity", "failure" or "dynamic"
  bool stage_complete = false;  // the stage ended (e.g. gravity reached equilibrium); the next one starts on resume
  double stage_start = 0.0;
  double quiet_since = -1.0;
  double equilibrium_time = -1.0;  // < 0: not reached
  double next_history = 0.0;
  double next_output = 0.0;
  // Failure detector memory.
  std::vector<double> detector_times, detector_speeds, detector_displacements;
  double detector_start = 0.0;
  bool detector_critical_seen = false;
  // Particles (all of them, soil first).
  std::vector<std::int64_t> id;
  std::vector<std::uint8_t> kind;
  std::vector<Vec3> position, initial_position, stage_reference, velocity, acceleration;
  std::vector<double> mass, density, plastic_strain, plastic_strain_rate, von_mises_plastic_strain;
  std::vector<Mat3> stress;
};

}  // namespace landslide
