#!/usr/bin/python3
"""Our SPH and SPHinXsys on SPHinXsys's own granular column collapse, side by side (issue 15's race).

    bench/sph_column_collapse_sphinxsys.py [OUT] [--sphinxsys EXE] [--cores 1,2] [--repeat R] [--build DIR]
                                           [--compare-build DIR] [--bracket] [--concurrent] [--runs DIR]

The case is SPHinXsys's tests/2d_examples/test_2d_column_collapse: a 0.2 x 0.1 m column in a 0.5 x 0.15 m
tank, dx 0.002 m (5,000 soil particles), h 1.3 dx, Wendland C2, rho 2040 kg/m^3, E 5.84 MPa, nu 0.3,
phi 21.9 deg, c 0, psi 0, CFL 0.4, from a stress-free start to t = 0.8 s; ours is `column_collapse.yaml`
with those values set (below). With --sphinxsys (the executable bench/build_sphinxsys.sh prints) both
codes run one after the other, each alone and pinned to the same cores (`taskset`; our OpenMP threads
and SPHinXsys's TBB workers both follow the affinity mask), R times per core count, and the ratio of
soil particle-steps per second per core is taken within each pair. Without it only ours runs, beside the
figures the issue quotes for SPHinXsys. Both run-outs are also taken by one rule, the outermost particle
plus half a spacing, from each code's particle state at 0.8 s (ours additionally by its own deposit-front
rule, `summary.json`'s runout), and the two deposits' surfaces are compared bin by bin (0.1 L0) across
the tank: profile_difference, largest and RMS. Our walls are no-slip, as SPHinXsys's act (see SETS).
--compare-build runs a second build of ours in each pair too (another
compiler or flags, e.g. LANDSLIDE_NATIVE_ARCH), so its ratio is measured in the same period of the host.
--concurrent (with --cores 1) runs SPHinXsys on one CPU while ours runs again and again on the other, then
the two swapped: both codes see the host at the same moments, and the ratio takes the median of ours'
runs beside each SPHinXsys run (about 20 minutes a repeat).
--bracket runs ours again after SPHinXsys in each pair (ours_after), and the pair's ratio_per_core is the
mean of the two ratios (ratio_per_core_before, ratio_per_core_after kept): the host's speed drifts by a
third within the minutes of one pair, and a run on each side of SPHinXsys's shows and halves that drift.
Writes OUT/sph_column_collapse_sphinxsys.json (default bench/results); each code's particle state at
0.8 s is kept in --runs (default /tmp/landslide-sphinxsys-race), overwritten by the next run.
About 8 minutes a 2-core pair on this machine (11 with --compare-build or --bracket). Never part of CI.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import benchinfo  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "data" / "scenes" / "column_collapse.yaml"
SPACING, L0, END = 0.002, 0.2, 0.8
# SPHinXsys's tank walls (PlasticIntegration1stHalfWithWallRiemann) push on the soil with the soil
# particle's own stress, shear included: they resist sliding through the soil's shear stress next to them,
# as our no-slip walls do, not by Coulomb friction (the scene's friction floor) nor not at all (a roller).
SETS = [f"sph.spacing={SPACING}", "material.density=2040", "material.youngs_modulus=5.84e6",
        "material.poisson_ratio=0.3", "material.friction_angle=21.9", "material.dilatancy_angle=0",
        "loading.initial_stress=none", "time.cfl=0.4", f"time.end={END}", "time.rest_speed=0",
        "geometry.wall_height=0.15", "geometry.base_wall=no_slip", "geometry.end_walls=no_slip",
        "output.interval=0.1"]
TANK, BIN = 0.5, 0.1 * L0
QUOTED = {"particle_steps_per_second_per_core": 0.37e6, "wall_time_s": 260, "normalised_runout": 1.1,
          "source": "issue 15 (SPHinXsys on a 2-core machine like ours, 2 threads)"}


def cpu_list(cores):
    return ",".join(str(i) for i in range(cores))


def points_of(path):
    from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkXMLGenericDataObjectReader()
    r.SetFileName(str(path))
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPoints().GetData())


def outermost_runout(points):
    """(L - L0) / L0 with L the outermost particle's x plus half a spacing (the soil starts at x = 0)."""
    return (float(points[:, 0].max()) + 0.5 * SPACING - L0) / L0


def surface_profile(points):
    """The deposit's top (highest particle plus half a spacing, 0 where empty) in bins of 0.1 L0 across the
    tank: both codes' deposits compared point by point, whatever rule puts their fronts."""
    import numpy as np
    edges = np.arange(0.0, TANK + 1e-12, BIN)
    top = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        y = points[(points[:, 0] >= lo) & (points[:, 0] < hi), 1]
        top.append(float(y.max()) + 0.5 * SPACING if y.size else 0.0)
    return top


def profile_difference(a, b):
    """Largest and RMS difference of two profiles, over the bins either code's deposit covers (m)."""
    d = [x - y for x, y in zip(a, b) if x > 0.0 or y > 0.0]
    return {"max_m": max(abs(x) for x in d), "rms_m": (sum(x * x for x in d) / len(d)) ** 0.5, "bins": len(d)}


def run_ours(build, cores, work, runs, label, cpus=None, stop=None):
    """One run of ours on `cores` threads pinned to `cpus` (default the first `cores` CPUs). With `stop`
    (a function), the run is killed and None returned once stop() holds before it ends."""
    out = work / f"{label}_{cores}"
    cmd = benchinfo.pinned(benchinfo.run_command(build / "bin" / "landslide", SCENE, out, SETS) + ["--threads", str(cores)],
                           cpus or cpu_list(cores))
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, env=dict(os.environ, OMP_NUM_THREADS=str(cores)))
    while proc.poll() is None:
        if stop is not None and stop():
            proc.kill()
            proc.wait()
            shutil.rmtree(out, ignore_errors=True)
            return None
        time.sleep(0.2)
    if proc.returncode != 0:
        raise SystemExit(f"error: {' '.join(cmd)} exited with {proc.returncode}")
    process_s = time.perf_counter() - t0
    s = json.loads((out / "summary.json").read_text())
    snapshots = sorted((out / "sph").glob("sph_*.vtu"))
    points = points_of(snapshots[-1])
    shutil.copy(snapshots[-1], runs / f"{label}_{cores}_cores_final.vtu")
    row = {"code": "landslide", "build": str(build), "cores": cores, "cpus": cpus or cpu_list(cores),
           "soil_particles": s["particles"]["soil"], "steps": s["steps"],
           "wall_time_s": s["wall_time_s"], "process_wall_s": process_s, "simulated_time_s": s["simulated_time_s"],
           "particle_steps_per_second": s["particle_steps_per_second"],
           "normalised_runout": s["runout"]["normalised"], "outermost_normalised_runout": outermost_runout(points),
           "surface_profile_m": surface_profile(points)}
    shutil.rmtree(out, ignore_errors=True)
    return row


def start_sphinxsys(exe, cores, work, cpus=None):
    """SPHinXsys's case as built, started in a fresh working directory (its output/ and the input/ its
    regression check reads), its output into a file there."""
    run_dir = work / f"sphinxsys_{cores}"
    shutil.rmtree(run_dir, ignore_errors=True)
    run_dir.mkdir(parents=True)
    if (exe.parent / "input").is_dir():
        shutil.copytree(exe.parent / "input", run_dir / "input")
    log = open(run_dir / "stdout.txt", "w")
    proc = subprocess.Popen(benchinfo.pinned([str(exe)], cpus or cpu_list(cores)), cwd=run_dir, stdout=log,
                            stderr=subprocess.STDOUT, text=True)
    return {"proc": proc, "dir": run_dir, "log": log, "t0": time.perf_counter(), "cores": cores, "cpus": cpus or cpu_list(cores)}


def finish_sphinxsys(run, runs):
    """Waits for a started SPHinXsys run and reads it: its own 'Total wall time for computation' (which
    leaves out its output writes), its steps and its particle state at 0.8 s."""
    proc, run_dir, cores = run["proc"], run["dir"], run["cores"]
    proc.wait()
    process_s = time.perf_counter() - run["t0"]
    run["log"].close()
    stdout = (run_dir / "stdout.txt").read_text(errors="replace")
    m = re.search(r"Total wall time for computation: ([0-9.]+) seconds", stdout)
    if not m:
        raise SystemExit(f"error: SPHinXsys printed no wall time (exit {proc.returncode}):\n{stdout[-4000:]}")
    # It prints the step every 500 steps (N=..., Time = ..., dt = ...); the steps after the last line are
    # the time left over the last step size.
    lines = re.findall(r"N=(\d+)\s+Time = ([0-9.]+)\s+dt = ([0-9.eE+-]+)", stdout)
    n_last, t_last, dt_last = int(lines[-1][0]), float(lines[-1][1]), float(lines[-1][2])
    steps = n_last + round((END - t_last) / dt_last)
    soil = sorted((run_dir / "output").glob("GranularBody_*.vtp"), key=lambda f: int(re.sub(r"\D", "", f.stem) or 0))
    points = points_of(soil[-1])
    shutil.copy(soil[-1], runs / f"sphinxsys_{cores}_cores_final.vtp")
    wall = float(m.group(1))
    row = {"code": "sphinxsys", "cores": cores, "cpus": run["cpus"], "soil_particles": int(points.shape[0]), "steps": steps,
           "wall_time_s": wall, "process_wall_s": process_s, "particle_steps_per_second": points.shape[0] * steps / wall,
           "outermost_normalised_runout": outermost_runout(points), "surface_profile_m": surface_profile(points),
           "exit_status": proc.returncode}
    shutil.rmtree(run_dir, ignore_errors=True)
    return row


def run_sphinxsys(exe, cores, work, runs):
    return finish_sphinxsys(start_sphinxsys(exe, cores, work), runs)


def concurrent_pair(o, exe, work, runs, run, sx_cpu, ours_cpu):
    """SPHinXsys on one CPU while ours runs again and again on the other, one thread each: both codes see
    the same host at the same time. Ours' runs that SPHinXsys's end cut short are dropped; the ratio takes
    the median of ours' complete runs."""
    sx = start_sphinxsys(exe, 1, work, sx_cpu)
    ours_runs = []
    while sx["proc"].poll() is None:
        r = run_ours(o["build"], 1, work, runs, "ours", ours_cpu, stop=lambda: sx["proc"].poll() is not None)
        if r is not None:
            ours_runs.append(r)
    sx_row = finish_sphinxsys(sx, runs)
    if not ours_runs:
        raise SystemExit("error: no run of ours ended while SPHinXsys ran; nothing was written")
    ranked = sorted(ours_runs, key=lambda r: r["particle_steps_per_second"])
    median = ranked[len(ranked) // 2]
    ratios = [r["particle_steps_per_second"] / sx_row["particle_steps_per_second"] for r in ours_runs]
    pair = {"run": run, "cores": 1, "mode": "concurrent", "sphinxsys_cpu": sx_cpu, "ours_cpu": ours_cpu,
            "ours": median, "ours_runs": ours_runs, "sphinxsys": sx_row,
            "ratio_per_core": median["particle_steps_per_second"] / sx_row["particle_steps_per_second"],
            "ratio_per_core_of_each_run": ratios,
            "ratio_time_to_solution": sx_row["wall_time_s"] / median["wall_time_s"],
            "profile_difference": profile_difference(median["surface_profile_m"], sx_row["surface_profile_m"])}
    walls = ", ".join("{:.1f}".format(r["wall_time_s"]) for r in ours_runs)
    each = ", ".join("{:.2f}".format(x) for x in ratios)
    print(f"concurrent, SPHinXsys on CPU {sx_cpu} ({sx_row['wall_time_s']:.1f} s, "
          f"{sx_row['particle_steps_per_second'] / 1e6:.2f} M per core), ours on CPU {ours_cpu}: "
          f"{len(ours_runs)} runs, {walls} s, median {median['particle_steps_per_second'] / 1e6:.2f} M per core; "
          f"ours / SPHinXsys per particle-step {pair['ratio_per_core']:.2f} (each run {each})", flush=True)
    return pair


def main():
    o = benchinfo.options("sph_column_collapse_sphinxsys.py", "/tmp/landslide-sphinxsys-race", ["landslide"],
                          {"--sphinxsys": (Path, None), "--cores": (str, "2"), "--repeat": (int, 1),
                           "--compare-build": (Path, None), "--bracket": (None, False), "--concurrent": (None, False)})
    cores_list = [int(c) for c in o["cores"].split(",")]
    if any(c < 1 or c > (os.cpu_count() or 1) for c in cores_list):
        sys.exit(f"error: --cores {o['cores']}: each count must be 1-{os.cpu_count()}; nothing was written")
    exe = o["sphinxsys"]
    if exe is not None and not (exe.is_file() and os.access(exe, os.X_OK)):
        sys.exit(f"error: --sphinxsys {exe} is not an executable (bench/build_sphinxsys.sh builds it); nothing was written")
    alt = o["compare_build"]
    if alt is not None and not (alt / "bin" / "landslide").exists():
        sys.exit(f"error: --compare-build {alt}: {alt}/bin/landslide is missing; nothing was written")
    if o["concurrent"] and (exe is None or cores_list != [1] or (os.cpu_count() or 1) < 2 or alt is not None or o["bracket"]):
        sys.exit("error: --concurrent runs one thread of each code at once on CPUs 0 and 1: it takes --sphinxsys, "
                 "--cores 1 and no --compare-build or --bracket, on a machine of 2 CPUs or more; nothing was written")
    runs = o["runs"]
    work = Path(tempfile.mkdtemp(prefix="sph_column_collapse_sphinxsys_"))
    pairs = []
    for run in range(o["repeat"]):
        if o["concurrent"]:  # each code on each CPU in turn: a difference between the two CPUs cancels
            pairs.append(concurrent_pair(o, exe, work, runs, run, "1", "0"))
            pairs.append(concurrent_pair(o, exe, work, runs, run, "0", "1"))
            continue
        for cores in cores_list:
            ours = run_ours(o["build"], cores, work, runs, "ours")
            pair = {"run": run, "cores": cores, "ours": ours}
            line = (f"{cores} core(s): ours {ours['wall_time_s']:.1f} s, {ours['steps']} steps, "
                    f"{ours['particle_steps_per_second'] / cores / 1e6:.2f} M soil particle-steps/s per core, "
                    f"run-out {ours['normalised_runout']:.3f} (outermost {ours['outermost_normalised_runout']:.3f})")
            if alt is not None:
                pair["ours_compare_build"] = run_ours(alt, cores, work, runs, "ours_compare_build")
                c = pair["ours_compare_build"]
                line += (f"\n  compare build {c['wall_time_s']:.1f} s, {c['particle_steps_per_second'] / cores / 1e6:.2f} M per core, "
                         f"run-out {c['normalised_runout']:.3f}")
            if exe is not None:
                sx = run_sphinxsys(exe, cores, work, runs)
                pair["sphinxsys"] = sx
                pair["ratio_per_core"] = ours["particle_steps_per_second"] / sx["particle_steps_per_second"]
                pair["ratio_time_to_solution"] = sx["wall_time_s"] / ours["wall_time_s"]
                if alt is not None:
                    pair["compare_build_ratio_per_core"] = (pair["ours_compare_build"]["particle_steps_per_second"] /
                                                            sx["particle_steps_per_second"])
                    line += f"; compare build / SPHinXsys {pair['compare_build_ratio_per_core']:.2f}"
                if o["bracket"]:
                    # Ours again after SPHinXsys: the host's speed drifts by a third within minutes, and the
                    # mean of the two runs that bracket SPHinXsys's is what the ratio takes.
                    after = run_ours(o["build"], cores, work, runs, "ours_after")
                    pair["ours_after"] = after
                    pair["ratio_per_core_before"] = pair["ratio_per_core"]
                    pair["ratio_per_core_after"] = after["particle_steps_per_second"] / sx["particle_steps_per_second"]
                    pair["ratio_per_core"] = 0.5 * (pair["ratio_per_core_before"] + pair["ratio_per_core_after"])
                    pair["ratio_time_to_solution"] = sx["wall_time_s"] / (0.5 * (ours["wall_time_s"] + after["wall_time_s"]))
                pair["profile_difference"] = profile_difference(ours["surface_profile_m"], sx["surface_profile_m"])
                line += (f"\n  SPHinXsys {sx['wall_time_s']:.1f} s, {sx['steps']} steps, "
                         f"{sx['particle_steps_per_second'] / cores / 1e6:.2f} M per core, outermost run-out "
                         f"{sx['outermost_normalised_runout']:.3f}; ours / SPHinXsys per particle-step "
                         f"{pair['ratio_per_core']:.2f}, in time to 0.8 s {pair['ratio_time_to_solution']:.2f}; "
                         f"deposit surfaces {pair['profile_difference']['rms_m'] * 1e3:.1f} mm RMS apart "
                         f"(largest {pair['profile_difference']['max_m'] * 1e3:.1f} mm)")
                if o["bracket"]:
                    after = pair["ours_after"]
                    line += (f"\n  ours again {after['wall_time_s']:.1f} s, "
                             f"{after['particle_steps_per_second'] / cores / 1e6:.2f} M per core; ratio before "
                             f"{pair['ratio_per_core_before']:.2f}, after {pair['ratio_per_core_after']:.2f}, mean "
                             f"{pair['ratio_per_core']:.2f}")
            print(line, flush=True)
            pairs.append(pair)
    shutil.rmtree(work, ignore_errors=True)
    last = pairs[-1]["ours"]
    doc = {"bench": "sph_column_collapse_sphinxsys", "scene_sets": SETS, "pairs": pairs,
           # The last run of ours at the largest core count, under the keys this result has always had.
           "soil_particles": last["soil_particles"], "steps": last["steps"], "threads": last["cores"],
           "wall_time_s": last["wall_time_s"], "simulated_time_s": last["simulated_time_s"],
           "particle_steps_per_second": last["particle_steps_per_second"],
           "particle_steps_per_second_per_core": last["particle_steps_per_second"] / last["cores"],
           "normalised_runout": last["normalised_runout"], "sphinxsys_quoted": QUOTED}
    if exe is not None:
        doc["sphinxsys_executable"] = str(exe)
        for cores in cores_list:
            r = [p["ratio_per_core"] for p in pairs if p["cores"] == cores]
            doc.setdefault("ratio_per_core_range", {})[str(cores)] = {"min": min(r), "max": max(r)}
            if alt is not None:
                r = [p["compare_build_ratio_per_core"] for p in pairs if p["cores"] == cores]
                doc.setdefault("compare_build_ratio_per_core_range", {})[str(cores)] = {"min": min(r), "max": max(r)}
    if alt is not None:
        doc["compare_build"] = {"dir": str(alt), "machine": benchinfo.machine_info(alt)}
    path = benchinfo.write_result("sph_column_collapse_sphinxsys", doc, o["out"])
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
