#!/usr/bin/env python3
"""Checkpoint and restart of `blastfdem run`, by the real program.

For a gas, a solid and a coupled model: a run to T that writes restart files, and a run to T/2
that writes one and is then continued to T from it, must leave the same history.nc, every number
of every series bit for bit (same build, same thread count), and the same mesh snapshots. Also:
  - a restart into another folder, which takes the first records and snapshots from the first;
  - a run killed (SIGKILL) while it writes a restart file after every record, then continued from
    the file it left: the same history as the run that was never stopped;
  - a model changed in any key but solver.end_time is refused (exit 2) naming the key, and so is a
    restart file of another kind of model.

usage: restart_runs.py BLASTFDEM SOURCE_DIR [--case gas|solid|coupled|checks]
"""
import argparse
import filecmp
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import netCDF4
import numpy as np

# (model, T, and the --set that make the run short). T/2 lies on the record grid of each.
CASES = {
    "gas": [("models/example2-projectile.yaml", 0.03, []), ("models/vessel-blowdown.yaml", 0.2, [])],
    "solid": [("models/solid/example3-block.yaml", 4e-4, [])],
    "coupled": [("models/example3-coupled.yaml", 2e-4, ["output.snapshot_interval=2e-5"])],
    # The bullet leaves the muzzle at 7.3 ms: continued before (6 ms) and after (7.5 ms) its exit.
    "piston": [("models/example2-fem.yaml", 0.012, ["output.snapshot_interval=1e-3"]),
               ("models/example2-fem.yaml", 0.015, ["output.snapshot_interval=1.5e-3"])],
}


def run(program, args, check=True, threads=None):
    env = None if threads is None else {**os.environ, "OMP_NUM_THREADS": str(threads)}
    result = subprocess.run([program, "run", *args], capture_output=True, text=True, env=env)
    if check and result.returncode != 0:
        sys.exit(f"FAIL: blastfdem run {' '.join(args)} exited {result.returncode}:\n{result.stderr[-2000:]}")
    return result


def sets(values):
    out = []
    for value in values:
        out += ["--set", value]
    return out


def same_history(a, b, what):
    """Every variable of a in b, the same shape and the same bits."""
    with netCDF4.Dataset(a) as x, netCDF4.Dataset(b) as y:
        if set(x.variables) != set(y.variables):
            sys.exit(f"FAIL: {what}: variables differ: {sorted(set(x.variables) ^ set(y.variables))}")
        for name, var in x.variables.items():
            u, v = np.asarray(var[:]), np.asarray(y.variables[name][:])
            if u.shape != v.shape:
                sys.exit(f"FAIL: {what}: {name} has shape {u.shape} and {v.shape}")
            if u.dtype.kind == "f":
                if not np.array_equal(u.view(np.uint64) if u.dtype == np.float64 else u,
                                      v.view(np.uint64) if v.dtype == np.float64 else v):
                    i = np.argwhere(u != v)[0] if np.any(u != v) else "(sign of zero)"
                    sys.exit(f"FAIL: {what}: {name} differs first at {i}")
            elif not np.array_equal(u, v):
                sys.exit(f"FAIL: {what}: {name} differs")
        return len(x.dimensions["time"])


def same_snapshots(a, b, what):
    mesh_a, mesh_b = os.path.join(a, "mesh"), os.path.join(b, "mesh")
    if not os.path.isdir(mesh_a):
        return 0
    names = sorted(os.listdir(mesh_a))
    if names != sorted(os.listdir(mesh_b)):
        sys.exit(f"FAIL: {what}: snapshot files differ: {sorted(set(names) ^ set(os.listdir(mesh_b)))}")
    for name in names:
        if not filecmp.cmp(os.path.join(mesh_a, name), os.path.join(mesh_b, name), shallow=False):
            sys.exit(f"FAIL: {what}: snapshot {name} differs")
    if not filecmp.cmp(os.path.join(a, "mesh.pvd"), os.path.join(b, "mesh.pvd"), shallow=False):
        sys.exit(f"FAIL: {what}: mesh.pvd differs")
    return len(names)


def check_case(program, source, kind, work):
    for model, end, extra in CASES[kind]:
        path = os.path.join(source, model)
        name = os.path.splitext(os.path.basename(model))[0]
        full, half, other = (os.path.join(work, f"{name}-{s}") for s in ("full", "half", "other"))
        common = ["-q", *sets(extra)]
        # A run that writes restart files (here only at its end) is the one a restart continues.
        run(program, [path, "-o", full, *common, *sets([f"solver.end_time={end}"]), "--checkpoint-every", "3600"])
        run(program, [path, "-o", half, *common, *sets([f"solver.end_time={end / 2}"]), "--checkpoint-every", "3600"])
        # Continued in another folder first (the first run's folder stays as it was), then in place.
        run(program, [path, "-o", other, *common, *sets([f"solver.end_time={end}"]),
                      "--restart", os.path.join(half, "restart.nc")])
        run(program, [path, "-o", half, *common, *sets([f"solver.end_time={end}"]),
                      "--restart", os.path.join(half, "restart.nc")])
        for continued in (half, other):
            records = same_history(os.path.join(full, "history.nc"), os.path.join(continued, "history.nc"),
                                   f"{model} continued in {os.path.basename(continued)}")
            snapshots = same_snapshots(full, continued, f"{model} continued in {os.path.basename(continued)}")
        print(f"ok: {model}: to {end:g} s and to {end / 2:g} s + restart: {records} records"
              f"{f' and {snapshots} snapshot files' if snapshots else ''} bit for bit, in place and in another folder")


def check_killed(program, source, work):
    """A run killed while it checkpoints after every record continues to the same history."""
    path = os.path.join(source, "models/solid/example3-block.yaml")
    end = ["--set", "solver.end_time=4e-4"]
    full, killed = os.path.join(work, "kill-full"), os.path.join(work, "kill-run")
    run(program, [path, "-o", full, "-q", *end, "--checkpoint-every", "3600"])
    process = subprocess.Popen([program, "run", path, "-o", killed, "-q", *end, "--checkpoint-every", "0"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    restart = os.path.join(killed, "restart.nc")
    deadline = time.time() + 60
    while time.time() < deadline and not os.path.exists(restart):
        time.sleep(0.05)
    time.sleep(0.7)  # into the run, a few restart files later
    process.send_signal(signal.SIGKILL)
    process.wait()
    if not os.path.exists(restart):
        sys.exit("FAIL: the killed run left no restart file")
    with netCDF4.Dataset(restart) as r:
        at = float(r.variables["run.time"][0])
    run(program, [path, "-o", killed, "-q", *end, "--restart", restart])
    records = same_history(os.path.join(full, "history.nc"), os.path.join(killed, "history.nc"),
                           "the run killed and continued")
    same_snapshots(full, killed, "the run killed and continued")
    print(f"ok: a solid run killed with SIGKILL after its restart file at t = {at:g} s, continued from it: "
          f"{records} records bit for bit")


def check_refusals(program, source, work, openmp):
    gas = os.path.join(source, "models/vessel-blowdown.yaml")
    solid = os.path.join(source, "models/solid/example3-block.yaml")
    first = os.path.join(work, "refuse")
    run(program, [gas, "-o", first, "-q", "--set", "solver.end_time=0.1", "--checkpoint-every", "3600"])
    restart = os.path.join(first, "restart.nc")
    changed = run(program, [gas, "-o", os.path.join(work, "refuse2"), "-q", "--set", "eos.gamma=1.3",
                            "--restart", restart], check=False)
    if changed.returncode != 2 or "'eos.gamma'" not in changed.stderr or "solver.end_time" not in changed.stderr:
        sys.exit(f"FAIL: a changed eos.gamma on restart: exit {changed.returncode}: {changed.stderr}")
    other = run(program, [solid, "-o", os.path.join(work, "refuse3"), "-q", "--restart", restart], check=False)
    if other.returncode != 2 or "gas run" not in other.stderr:
        sys.exit(f"FAIL: a gas restart file for a solid model: exit {other.returncode}: {other.stderr}")
    garbage = os.path.join(work, "garbage.nc")
    with open(garbage, "w") as f:
        f.write("not netCDF\n")
    bad = run(program, [gas, "-o", os.path.join(work, "refuse4"), "-q", "--restart", garbage], check=False)
    if bad.returncode != 2 or "garbage.nc" not in bad.stderr:
        sys.exit(f"FAIL: a file that is not a restart file: exit {bad.returncode}: {bad.stderr}")
    past = run(program, [gas, "-o", os.path.join(work, "refuse5"), "-q", "--set", "solver.end_time=0.05",
                         "--restart", restart], check=False)
    if past.returncode != 2 or "past solver.end_time" not in past.stderr:
        sys.exit(f"FAIL: a restart past the new end time: exit {past.returncode}: {past.stderr}")
    # Checkpointed on 2 threads and continued on 1: refused, naming the way to the checkpoint's count
    # (the model may not change, so not solid.threads). Without OpenMP every run has one thread.
    if openmp:
        check_thread_count(program, solid, work)
    # A refused restart into another folder leaves that folder's files alone.
    kept = os.path.join(work, "kept")
    run(program, [gas, "-o", kept, "-q"])
    run(program, [gas, "-o", kept, "-q", "--set", "eos.gamma=1.3", "--restart", restart], check=False)
    if not os.path.exists(os.path.join(kept, "history.nc")):
        sys.exit("FAIL: a refused restart removed the history of the folder it was to write into")
    print("ok: a changed key (named), a restart file of another kind, a file that is none, a checkpoint past "
          "the end time" + (" and one of another thread count" if openmp else "") + " are refused (exit 2); "
          "a refused restart leaves its output folder as it was")


def check_thread_count(program, solid, work):
    threaded = os.path.join(work, "threaded")
    run(program, [solid, "-o", threaded, "-q", "--set", "solver.end_time=2e-5", "--checkpoint-every", "3600"],
        threads=2)
    fewer = run(program, [solid, "-o", os.path.join(work, "threaded2"), "-q", "--set", "solver.end_time=4e-5",
                          "--restart", os.path.join(threaded, "restart.nc")], check=False, threads=1)
    if fewer.returncode != 2 or "checkpointed with 2 threads" not in fewer.stderr or \
            "OMP_NUM_THREADS=2" not in fewer.stderr:
        sys.exit(f"FAIL: a 2-thread checkpoint continued on 1 thread: exit {fewer.returncode}: {fewer.stderr}")


def check_off_grid(program, source, work):
    """A solid run ended between two records, continued: the records on the grid are all there."""
    path = os.path.join(source, "models/solid/example3-block.yaml")
    grid = ["--set", "output.interval=1e-5", "--set", "output.snapshot_interval=2e-5"]
    folder = os.path.join(work, "off-grid")
    run(program, [path, "-o", folder, "-q", *grid, "--set", "solver.end_time=1.15e-4", "--checkpoint-every", "3600"])
    run(program, [path, "-o", folder, "-q", *grid, "--set", "solver.end_time=1.6e-4",
                  "--restart", os.path.join(folder, "restart.nc")])
    with netCDF4.Dataset(os.path.join(folder, "history.nc")) as h:
        times = [round(t * 1e6, 6) for t in h.variables["time"][:]]
    expected = [float(k * 10) for k in range(12)] + [115.0] + [float(k * 10) for k in range(12, 17)]
    if times != expected:
        sys.exit(f"FAIL: records of a run ended off the grid and continued, in microseconds: {times}")
    print("ok: a solid run ended off the record grid and continued keeps every record on the grid")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("program")
    parser.add_argument("source")
    parser.add_argument("--case", choices=[*CASES, "killed", "checks"], required=True)
    parser.add_argument("--openmp", action="store_true", help="the program was built with OpenMP")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="blastfdem-restart-")
    try:
        if args.case == "checks":
            check_refusals(args.program, args.source, work, args.openmp)
        elif args.case == "killed":
            check_killed(args.program, args.source, work)
        else:
            check_case(args.program, args.source, args.case, work)
            if args.case == "solid":
                check_off_grid(args.program, args.source, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
