#pragma once
// The landslide subcommands. Each returns the process exit status:
// 0 success, 1 the run failed (numerical failure, I/O), 2 bad input (nothing written).
#include <optional>
#include <string>
#include <vector>

namespace landslide::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

struct RunOptions {
  std::string scene;    // or empty with `restart`
  std::string restart;  // checkpoint to continue from
  std::string out;
  std::vector<std::string> sets;
  int threads = 0;  // 0: OpenMP default
  bool force = false;
  bool quiet = false;
};

struct LemOptions {
  std::string scene;
  std::vector<std::string> sets;
  bool critical_cohesion = false;
  bool json = false;
};

// critical-cohesion and factor-of-safety.
struct SearchOptions {
  std::string scene;
  std::string out;
  std::string restart;  // reuse this gravity-stage checkpoint instead of running stage 1
  std::vector<std::string> sets;
  std::optional<double> low, high, tolerance;
  int threads = 0;
  bool force = false;
};

struct AnalyzeOptions {
  std::string run;
  std::string out;  // default RUN/analysis
  std::optional<double> front_thickness;  // DEM runs: the thinnest deposit counted in the front (m)
  bool force = false;
};

struct CompareOptions {
  std::string run, reference;
  bool make_reference = false;
  bool force = false;
};

struct CalibrateOptions {
  std::string scene, out;
  std::vector<std::string> sets;
  double target_repose = 0.0;  // deg
  std::optional<double> target_solid_fraction;
  std::string search = "contact.friction";  // the key searched (contact.rolling_friction: at fixed friction)
  double low = 0.05, high = 1.0;  // its range
  int max_trials = 8;
  int seeds = 1;  // heaps per trial, their mean angle
  bool force = false;
};

int runCommand(const RunOptions& o);
int calibrateCommand(const CalibrateOptions& o);
int compareCommand(const CompareOptions& o);
int analyzeCommand(const AnalyzeOptions& o);
int criticalCohesionCommand(const SearchOptions& o);
int factorOfSafetyCommand(const SearchOptions& o);
int lemCommand(const LemOptions& o);
int checkCommand(const std::string& scene, const std::vector<std::string>& sets);
// Prints every scene error on stderr.
void printSceneErrors(const std::vector<std::string>& messages);

std::string versionString();

}  // namespace landslide::app
