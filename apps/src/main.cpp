// The `landslide` command line.
#include <CLI/CLI.hpp>
#include <iostream>

#include "Commands.hpp"

int main(int argc, char** argv) {
  using namespace landslide::app;
  CLI::App app{"Landslide: SPH slope stability and DEM run-out of landslides"};
  app.set_version_flag("--version", versionString());
  app.require_subcommand(1);

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a scene and write VTU/PVD, history.csv and summary.json");
  run_cmd->add_option("scene", run.scene, "Scene file (YAML); omit with --restart");
  run_cmd->add_option("--restart", run.restart, "Continue from a checkpoint (DIR/checkpoint.h5) of an earlier run");
  run_cmd->add_option("--out", run.out, "Output directory (refused if it exists, unless --force)")->required();
  run_cmd->add_option("--set", run.sets, "Override a scene key: KEY=VALUE, e.g. material.cohesion=3000")
      ->take_all()
      ->allow_extra_args(false);
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores)");
  run_cmd->add_flag("--force", run.force, "Overwrite the results of an earlier run in --out");
  run_cmd->add_flag("--quiet", run.quiet, "No progress output");

  std::string check_scene;
  std::vector<std::string> check_sets;
  auto* check_cmd = app.add_subcommand("check", "Validate a scene and print it fully resolved (YAML)");
  check_cmd->add_option("scene", check_scene, "Scene file (YAML)")->required();
  check_cmd->add_option("--set", check_sets, "Override a scene key: KEY=VALUE")->take_all()->allow_extra_args(false);

  LemOptions lem;
  auto* lem_cmd = app.add_subcommand("lem", "Limit-equilibrium cross-check: Bishop's simplified method, circle search");
  lem_cmd->add_option("scene", lem.scene, "Scene file (YAML)")->required();
  lem_cmd->add_option("--set", lem.sets, "Override a scene key: KEY=VALUE")->take_all()->allow_extra_args(false);
  lem_cmd->add_flag("--critical-cohesion", lem.critical_cohesion, "Also find the cohesion at which F = 1");
  lem_cmd->add_flag("--json", lem.json, "Print one JSON object");

  SearchOptions cc, fos;
  auto addSearch = [&](const char* name, const char* help, SearchOptions& so, const char* what) {
    auto* c = app.add_subcommand(name, help);
    c->add_option("scene", so.scene, "Scene file (YAML)")->required();
    c->add_option("--out", so.out, "Output directory")->required();
    c->add_option("--low", so.low, std::string("Lower end of the search (") + what + ")");
    c->add_option("--high", so.high, std::string("Upper end of the search (") + what + ")");
    c->add_option("--tolerance", so.tolerance, "Stop once the bracket is narrower than this");
    c->add_option("--restart", so.restart, "Reuse a gravity-stage checkpoint (DIR/gravity/checkpoint_gravity.h5)");
    c->add_option("--set", so.sets, "Override a scene key: KEY=VALUE")->take_all()->allow_extra_args(false);
    c->add_option("--threads", so.threads, "OpenMP threads");
    c->add_flag("--force", so.force, "Overwrite an earlier search in --out");
    return c;
  };
  auto* cc_cmd = addSearch("critical-cohesion", "Bisection on material.cohesion for the failure threshold", cc,
                           "Pa; default 1000 to 10000, tolerance 250");
  auto* fos_cmd = addSearch("factor-of-safety", "Strength-reduction factor of safety (c and tan(phi) reduced together)",
                            fos, "factor; default 0.5 to 3, tolerance 0.02");

  CalibrateOptions cal;
  auto* cal_cmd = app.add_subcommand("calibrate", "Grain friction (and rolling friction) for a target angle of repose, "
                                                  "on a repose scene");
  cal_cmd->add_option("scene", cal.scene, "Repose scene (solver: dem, dem.setup: repose)")->required();
  cal_cmd->add_option("--target-repose", cal.target_repose, "Angle of repose to reach (deg)")->required();
  cal_cmd->add_option("--target-solid-fraction", cal.target_solid_fraction, "Solid fraction to report against");
  cal_cmd->add_option("--out", cal.out, "Output directory")->required();
  cal_cmd->add_option("--search", cal.search,
                      "Key searched: contact.friction (default; then contact.rolling_friction where friction alone "
                      "falls short) or contact.rolling_friction (at the scene's friction)");
  cal_cmd->add_option("--low", cal.low, "Lowest value of the searched key tried (default 0.05)");
  cal_cmd->add_option("--high", cal.high, "Highest value of the searched key tried (default 1.0)");
  cal_cmd->add_option("--max-trials", cal.max_trials, "Trials after the two ends (default 8)");
  cal_cmd->add_option("--seeds", cal.seeds, "Heaps per trial (particles.seed, +1, ...), the trial's angle their mean (default 1)");
  cal_cmd->add_option("--set", cal.sets, "Override a scene key: KEY=VALUE")->take_all()->allow_extra_args(false);
  cal_cmd->add_flag("--force", cal.force, "Overwrite an earlier calibration in --out");

  AnalyzeOptions an;
  auto* an_cmd = app.add_subcommand("analyze", "Run the Landslide filters on a finished run (SPH: slip surface, "
                                               "plastic strain grid, deposit, run-out; DEM: the deposit front)");
  an_cmd->add_option("run", an.run, "Directory of a landslide run")->required();
  an_cmd->add_option("--out", an.out, "Output directory (default RUN/analysis)");
  an_cmd->add_option("--front-thickness", an.front_thickness,
                     "DEM runs: the thinnest deposit counted in the run-out's front (m, >= 0; default the run's "
                     "runout.front_thickness, the rule's d/4 where thicker)");
  an_cmd->add_flag("--force", an.force, "Overwrite an earlier analysis");

  CompareOptions cmp;
  auto* cmp_cmd = app.add_subcommand("compare", "Compare a landslide deposit with a stored reference (exit 0 when "
                                                "every difference is within the reference's tolerances, 1 when not)");
  cmp_cmd->add_option("run", cmp.run, "Directory of a landslide run")->required();
  cmp_cmd->add_option("reference", cmp.reference, "Reference directory (reference.json + deposit_profile.csv)")
      ->required();
  cmp_cmd->add_flag("--make-reference", cmp.make_reference, "Write REFERENCE from RUN instead of comparing");
  cmp_cmd->add_flag("--force", cmp.force, "With --make-reference: overwrite an existing reference");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run_cmd) return runCommand(run);
    if (*check_cmd) return checkCommand(check_scene, check_sets);
    if (*lem_cmd) return lemCommand(lem);
    if (*an_cmd) return analyzeCommand(an);
    if (*cal_cmd) return calibrateCommand(cal);
    if (*cmp_cmd) return compareCommand(cmp);
    if (*cc_cmd) return criticalCohesionCommand(cc);
    if (*fos_cmd) return factorOfSafetyCommand(fos);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitRunFailed;
  }
  return kExitBadInput;
}
