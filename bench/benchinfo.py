"""What every bench result carries: the machine, the compiler and flags of the build, and the commit.

    import benchinfo
    benchinfo.write_result("name", payload)      # bench/results/name.json with "machine" added

The build facts come from build/CMakeCache.txt (the build the benches run), the CPU from /proc/cpuinfo.
"""
import json
import os
import pathlib
import platform
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results"


def _cache(build):
    values = {}
    try:
        for line in (build / "CMakeCache.txt").read_text().splitlines():
            m = re.match(r"^([A-Za-z_]+):[A-Z]+=(.*)$", line)
            if m:
                values[m.group(1)] = m.group(2)
    except OSError:
        pass
    return values


def _run(cmd, cwd=ROOT):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def machine_info(build=None):
    build = pathlib.Path(build) if build else ROOT / "build"
    cache = _cache(build)
    cpu = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    compiler = cache.get("CMAKE_CXX_COMPILER", "")
    version = _run([compiler, "--version"]).splitlines()[0] if compiler else ""
    build_type = cache.get("CMAKE_BUILD_TYPE", "")
    flags = " ".join(x for x in [cache.get("CMAKE_CXX_FLAGS", ""),
                                 cache.get("CMAKE_CXX_FLAGS_" + build_type.upper(), "")] if x)
    if cache.get("LANDSLIDE_NATIVE_ARCH", "OFF").upper() in ("ON", "TRUE", "1", "YES"):
        flags += " -march=native"  # the option adds it as a compile option, not to CMAKE_CXX_FLAGS
    # The commit of the tree the build was configured from (a worktree's for a compare build), not ours.
    source = pathlib.Path(cache.get("CMAKE_HOME_DIRECTORY", "") or ROOT)
    if not source.is_dir():
        source = ROOT
    mem_kib = 0
    try:
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                mem_kib = int(line.split()[1])
    except OSError:
        pass
    return {
        "cores": os.cpu_count(),
        "cpu_model": cpu,
        "memory_gib": round(mem_kib / 1024 ** 2, 1),
        "os": platform.platform(),
        "compiler": version or compiler,
        "build_type": build_type,
        "flags": flags,
        "commit": _run(["git", "rev-parse", "HEAD"], source),
        "tree_modified": bool(_run(["git", "status", "--porcelain", "--untracked-files=no"], source)),
        "omp_num_threads": os.environ.get("OMP_NUM_THREADS"),
    }


def write_result(name, payload, out=None):
    """Writes OUT/name.json (default bench/results) with the machine info, atomically; returns its path."""
    out = pathlib.Path(out) if out else RESULTS
    out.mkdir(parents=True, exist_ok=True)
    doc = dict(payload)
    doc["machine"] = machine_info()
    path = out / (name + ".json")
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(doc, indent=2) + "\n")
    os.replace(tmp, path)
    return path


def pinned(cmd, cpus):
    """`cmd` run on the CPUs `cpus` (taskset's list: "0", "0,1", or an int), or as it is where None."""
    return list(cmd) if cpus is None else ["taskset", "-c", str(cpus)] + list(cmd)


def run_command(exe, scene, out, sets):
    """The command line of `landslide run SCENE --out OUT --force --quiet --set KEY=VALUE ...`."""
    cmd = [str(exe), "run", str(scene), "--out", str(out), "--force", "--quiet"]
    for kv in sets:
        cmd += ["--set", kv]
    return cmd


def cached_run(exe, scene, out, sets, threads=None, echo=False):
    """`landslide run SCENE --set KEY=VALUE ...` into OUT, unless OUT/summary.json is already there (a
    bench run again reuses its runs); returns that summary. threads sets OMP_NUM_THREADS (None: inherited);
    echo prints the command first."""
    out = pathlib.Path(out)
    summary = out / "summary.json"
    if not summary.exists():
        cmd = run_command(exe, scene, out, sets)
        env = dict(os.environ) if threads is None else dict(os.environ, OMP_NUM_THREADS=str(threads))
        if echo:
            print("+", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    return json.loads(summary.read_text())


def options(name, runs_default, executables, extra=None):
    """The options every bench script takes: [OUT] (default bench/results), --build DIR (default build),
    --runs DIR (its runs, reused when there; only where runs_default is given), and `extra`
    ({"--flag": (type or None for a switch, default)}). Checks that the executables are built. Returns a
    dict (keys without the dashes)."""
    import argparse
    p = argparse.ArgumentParser(prog=f"bench/{name}")
    p.add_argument("out", nargs="?", type=pathlib.Path, default=RESULTS)
    if runs_default is not None:
        p.add_argument("--runs", type=pathlib.Path, default=pathlib.Path(runs_default))
    p.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    for flag, (kind, default) in (extra or {}).items():
        if kind is None:
            p.add_argument(flag, action="store_true")
        else:
            p.add_argument(flag, type=kind, default=default)
    o = vars(p.parse_args())
    for exe in executables:
        if not (o["build"] / "bin" / exe).exists():
            raise SystemExit(f"error: {o['build']}/bin/{exe} is missing (bash scripts/build.sh); nothing was written")
    if runs_default is not None:
        o["runs"].mkdir(parents=True, exist_ok=True)
    return o
