#pragma once
// The SPH slope solver: owns the particles and runs the two-stage loading of the paper.
// The time loop is SphSolver::step(), a short sequence of named steps.
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "landslide/geomech/ConstitutiveModel.hpp"
#include "landslide/Domain.hpp"
#include "landslide/geomech/FailureDetector.hpp"
#include "landslide/sph/NeighbourList.hpp"
#include "landslide/NumericalFailure.hpp"
#include "landslide/sph/ParticleSet.hpp"
#include "landslide/geomech/SlopeGeometry.hpp"
#include "landslide/sph/SmoothingKernel.hpp"
#include "landslide/sph/SolverState.hpp"
#include "landslide/sph/SphEquations.hpp"
#include "landslide/sph/StateGuard.hpp"
#include "landslide/sph/WallBoundary.hpp"

namespace landslide {

// How the load is applied.
enum class LoadingMode {
  TwoStage,  // damped gravity with a large cohesion to equilibrium, then physical cohesion undamped
  Gravity,   // the damped gravity stage only (geostatic state)
  Dynamic,   // one undamped stage from rest with the physical cohesion
};
// Runout: a failed slope continued with its residual strength until the mass comes to rest
// (runout.method sph); entered by continueAsRunout() after the failure decision.
enum class Stage { Gravity, Failure, Dynamic, Runout };
std::string toString(Stage s);

struct LoadingSettings {
  LoadingMode mode = LoadingMode::TwoStage;
  double gravity = 9.81;              // m/s^2, along -y
  double gravity_cohesion = 1.0e6;    // Pa, stage-1 cohesion
  double damping_ratio = 0.02;        // zeta of eq. 18
  double equilibrium_speed = 1.0e-4;  // m/s: stage 1 ends once the mean speed stays below this ...
  double equilibrium_window = 0.1;    // ... for this long (s)
  double gravity_min_time = 0.2;      // s
  double gravity_max_time = 3.0;      // s, stage 1 ends here even if not at equilibrium
  // Dynamic loading: the soil starts stress-free (false) or in the at-rest state a gate or a retaining
  // wall held it in (true): sigma_yy = -rho g (surface - y), sigma_xx = sigma_zz = k0 sigma_yy.
  bool geostatic_initial_stress = false;
  double k0 = 0.5;
};

struct TimeSettings {
  double end = 10.0;               // s
  double cfl = 0.2;                // dt = cfl h / (c_p + v_max)
  double output_interval = 0.25;   // s between snapshots
  double history_interval = 0.01;  // s between history samples
  // Dynamic loading: the run ends at rest, once the mass-weighted mean speed stays below rest_speed
  // for rest_window (0: run to `end`).
  double rest_speed = 0.0;   // m/s
  double rest_window = 0.1;  // s
};

struct SolverSettings {
  Domain domain;
  SlopeGeometry geometry;
  Discretisation discretisation;
  double smoothing_ratio = 1.3;  // h / spacing
  std::string kernel = "wendland_c2";
  SphSettings sph;
  std::string constitutive_model = "drucker_prager";
  MaterialParameters material;
  LoadingSettings loading;
  TimeSettings time;
  FailureSettings failure;
  bool stop_on_decision = true;  // stop the run once the failure detector has decided
  double neighbour_skin = 0.25;  // Verlet skin, fraction of h
};

// One row of history.csv.
struct HistoryRecord {
  double time = 0.0;
  Stage stage = Stage::Gravity;
  double mean_displacement = 0.0;        // m, mass-weighted, from the initial positions
  double stage_displacement = 0.0;       // m, mass-weighted, from the start of the failure stage
  double normalised_displacement = 0.0;  // stage_displacement / slope height
  double mean_speed = 0.0;               // m/s, mass-weighted
  double max_speed = 0.0;
  double mean_acceleration = 0.0;        // dV/dt of the failure detector (m/s^2)
  double kinetic_energy = 0.0;           // J (per metre of width in plane strain)
  double max_plastic_strain = 0.0;
  double dt = 0.0;
};

struct ProgressInfo {
  Stage stage;
  double time, end_time, steps_per_second, eta_seconds;
  std::size_t step;
};

class SolverObserver {
 public:
  virtual ~SolverObserver() = default;
  virtual void snapshot(const class SphSolver&) {}
  virtual void history(const HistoryRecord&) {}
  virtual void stageStarted(const class SphSolver&, Stage) {}
  // A stage reached its end condition (called before the next stage starts).
  virtual void stageCompleted(const class SphSolver&, Stage) {}
  virtual void progress(const ProgressInfo&) {}
};

class SphSolver {
 public:
  explicit SphSolver(const SolverSettings& settings);

  // Runs to the end time, the failure decision, (Gravity mode) equilibrium or (Dynamic mode, with a
  // rest speed) rest. After restore() it
  // continues from the restored state.
  void run(SolverObserver& observer);

  // After a failure decision: the run continues undamped with the cohesion dropped to `residual_cohesion`
  // until the mass-weighted mean speed has stayed below `rest_speed` for `rest_window` (rest), or until
  // `max_time` after the decision; call run() again to do it. Displacements count from here.
  void continueAsRunout(double residual_cohesion, double max_time, double rest_speed, double rest_window);

  // The full state, for checkpoints, and its inverse. restore() needs a solver built from a scene with
  // the same geometry and spacing (the same particles); it throws std::invalid_argument otherwise.
  SolverState state() const;
  void restore(const SolverState& s);
  // One time step (eqs. 1-6, 14-17).
  void step();

  const ParticleSet& particles() const { return particles_; }
  ParticleSet& particles() { return particles_; }
  const SolverSettings& settings() const { return settings_; }
  const Domain& domain() const { return domain_; }
  double time() const { return time_; }
  std::size_t stepCount() const { return steps_; }
  Stage stage() const { return stage_; }
  double timeStep() const;
  double smoothingLength() const { return kernel_->smoothingLength(); }
  double dampingCoefficient() const;  // eta of eq. 18 in the current stage (0 if undamped)
  const FailureDetector& failureDetector() const { return detector_; }
  std::optional<double> equilibriumTime() const { return equilibrium_time_; }  // stage 1's
  // When a dynamic run or a run-out came to rest (time.rest_speed, runout.rest_speed).
  std::optional<double> restTime() const { return rest_time_; }
  double wallSeconds() const { return wall_seconds_; }  // of all run() calls
  HistoryRecord measure() const;
  // The state at the last history sample that passed the guard: what a failed run saves.
  const SolverState& lastGoodState() const { return last_good_; }
  const StateGuard& guard() const { return *guard_; }
  // Replaces the guard's limits (the defaults come from the scene's geometry and material).
  void setGuardLimits(const GuardLimits& limits) { guard_ = std::make_unique<StateGuard>(limits); }

 private:
  void beginStage(Stage s, SolverObserver& observer);
  double stageCohesion(Stage s) const;
  void applyBodyForces();
  void kick(double dt);
  // Drift, stress update and the guard's rules per particle; returns the first particle that fails them
  // (soilCount() when none does).
  std::size_t driftAndUpdateStress(double dt);
  void keepGoodState();
  bool stageFinished(const HistoryRecord& r);
  void completeStage(SolverObserver& observer);

  SolverSettings settings_;
  double runout_cohesion_ = 0.0;
  Domain domain_;
  ParticleSet particles_;
  std::unique_ptr<SmoothingKernel> kernel_;
  std::unique_ptr<ConstitutiveModel> model_;
  std::unique_ptr<SphEquations> equations_;
  std::unique_ptr<WallBoundary> walls_;
  std::unique_ptr<NeighbourList> neighbours_;
  std::unique_ptr<StateGuard> guard_;
  BalancedPartition sweep_cuts_;  // the drift and stress sweep's split between the threads
  SolverState last_good_;
  FailureDetector detector_;
  std::vector<Vec3> stage_reference_;
  Stage stage_ = Stage::Gravity;
  double time_ = 0.0;
  double stage_start_ = 0.0;
  double quiet_since_ = -1.0;
  std::optional<double> equilibrium_time_, rest_time_;
  std::size_t steps_ = 0;
  double wall_seconds_ = 0.0;
  double next_history_ = 0.0;
  double next_output_ = 0.0;
  bool started_ = false;
  bool stage_complete_ = false;
  bool finished_ = false;
  bool pending_runout_ = false;
};

}  // namespace landslide
