#include "StrengthSearch.hpp"

#include <iostream>

#include "PlotScript.hpp"

namespace landslide::app {

BisectionResult bisect(double low, double high, double tolerance, bool fails_below,
                       const std::function<TrialRun(double)>& trial) {
  BisectionResult r;
  // The trial's verdict: failed, stable, or nothing (it broke down).
  auto record = [&](double x) -> std::optional<bool> {
    TrialRun t = trial(x);
    r.runs.push_back(t);
    if (t.broke_down) {
      r.broke_down_at = x;
      return std::nullopt;
    }
    if (t.failed) r.failed_bound = x;
    else r.stable_bound = x;
    return t.failed;
  };
  // The end expected to fail, then the end expected to stand; without a bracket there is nothing to bisect.
  const double fail_end = fails_below ? low : high, stable_end = fails_below ? high : low;
  const auto at_fail_end = record(fail_end);
  if (!at_fail_end || !*at_fail_end) return r;
  const auto at_stable_end = record(stable_end);
  if (!at_stable_end || *at_stable_end) return r;
  double f = fail_end, s = stable_end;
  while (std::abs(s - f) > tolerance) {
    const double mid = 0.5 * (f + s);
    const auto failed = record(mid);
    if (!failed) return r;  // a breakdown decides nothing: the bracket so far is kept, not narrowed
    (*failed ? f : s) = mid;
  }
  r.failed_bound = f;
  r.stable_bound = s;
  return r;
}

nlohmann::json toJson(const TrialRun& r) {
  return {{"parameter", r.parameter},
          {"failed", r.failed},
          {"ok", r.ok},
          {"retried", r.retried},
          {"broke_down", r.broke_down},
          {"cfl", r.cfl},
          {"error", r.error},
          {"decision_time_s", r.decision_time_s},
          {"normalised_displacement", r.normalised_displacement},
          {"decided_by", r.decided_by},
          {"dir", r.dir},
          {"wall_time_s", r.wall_time_s}};
}

namespace {
constexpr const char* kPlotScript = R"PY(#!/usr/bin/python3
"""Figure 2 of Lemiale, Mead & Cleary: normalised slope displacement against time for every trial run,
stable runs grey, failed runs black. Written by landslide; run again with: python3 plot_displacement.py DIR"""
import csv, json, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
summary = json.load(open(os.path.join(root, "summary.json")))
label = summary.get("parameter_label", "parameter")
fig, ax = plt.subplots(figsize=(7, 4.5))
for run in sorted(summary["runs"], key=lambda r: r["parameter"]):
    if run.get("broke_down"):
        continue  # decided nothing: neither stable nor failed
    rows = list(csv.DictReader(open(os.path.join(run["dir"], "history.csv"))))
    t = [float(r["time_s"]) for r in rows if r["stage"] == "failure"]
    d = [100.0 * float(r["normalised_displacement"]) for r in rows if r["stage"] == "failure"]
    colour = "black" if run["failed"] else "0.6"
    ax.plot(t, d, color=colour, lw=1.2)
    if t:
        ax.annotate(run.get("label", "%g" % run["parameter"]), (t[-1], d[-1]), fontsize=7, color=colour,
                    xytext=(2, 0), textcoords="offset points", va="center")
threshold = summary.get("displacement_threshold")
if threshold:
    ax.axhline(100.0 * threshold, color="tab:red", lw=0.8, ls="--", label="failure threshold")
    ax.legend(loc="upper left", fontsize=8)
ax.set_xlabel("time (s)")
ax.set_ylabel("mean displacement since drop / slope height (%)")
ax.set_title("%s: stable (grey), failed (black)" % label, fontsize=10)
ax.set_yscale("symlog", linthresh=0.01)
ax.set_ylim(bottom=0.0)
fig.tight_layout()
fig.savefig(os.path.join(root, "displacement.png"), dpi=130)
)PY";
}  // namespace

bool plotDisplacement(const std::filesystem::path& dir, const std::string&) {
  return runPlotScript(dir, "plot_displacement.py", kPlotScript, dir / "displacement.png");
}

}  // namespace landslide::app
