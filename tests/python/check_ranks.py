#!/usr/bin/env python3
"""A run on several ranks against the same run on one (issue 19): the final checkpoints' state
(positions, velocities, accelerations, densities, masses, matched by particle id) must be
bitwise equal, so must diagnostics.csv's totals (kinetic energy, centre of mass, extent), and the summary must say how many ranks ran, what migrated and which were empty.

Usage: check_ranks.py TENSIO MPIEXEC SCENE OUT --ranks N [--set key=value ...]
         [--expect-migration] [--expect-empty] [--restart-at T] [--geometry-only]
         [--env KEY=VALUE ...] [--expect-device-buffers] [--expect-unstable]
--env sets a variable for the run on several ranks only (TENSIO_MPI_DEVICE_BUFFERS=1: the halos
are handed to the MPI from the device's buffers, which on a host backend are host memory).
With --geometry-only (a scene that does not integrate, such as the static disk's analysis) there
is no checkpoint: the snapshot's fields must be equal by id instead, and the summary's metrics
equal but for the last bits of their sums (taken over the particles in memory order on one rank,
in the order of the ids on several).
With --expect-unstable both runs must stop as unstable (exit status 3) with the same failure:
step, time, reason, particle and position.
With --restart-at T the one-rank run also writes a checkpoint at T, from which the N-rank run
restarts: a restart on N ranks from a one-rank checkpoint must end where the one-rank run does."""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

STATE = ("x", "v", "a", "rho", "m")


UNSTABLE = 3  # the exit status of a run that stopped as unstable


def run(command, env, expected=0):
    print("+", " ".join(command), flush=True)
    done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    if done.returncode != expected:
        print(done.stdout)
        sys.exit(f"check_ranks: exit status {done.returncode}, expected {expected}")


def state(directory):
    with h5py.File(os.path.join(directory, "checkpoint.h5"), "r") as f:
        ids = np.array(f["id"])
        order = np.argsort(ids)
        fields = {name: np.array(f[name])[order] for name in STATE}
        fields["id"] = ids[order]
        fields["step"] = int(f.attrs["step"]) if "step" in f.attrs else None
    return fields


def snapshots(directory):
    return sorted(n for n in os.listdir(directory)
                  if n.startswith("particles_") and n.endswith(".h5"))


def same_snapshots(one, many):
    """The same snapshots, indexed alike, whose last holds every field of the one-rank run's,
    equal by particle id (connectivity, the vertex numbers, aside)."""
    a, b = snapshots(one), snapshots(many)
    if a != b:
        print(f"snapshots differ: {a} against {b}")
        return False
    if not a:
        return True
    with h5py.File(os.path.join(one, a[-1]), "r") as f, h5py.File(os.path.join(many, a[-1]),
                                                                    "r") as g:
        fa, fb = np.argsort(np.array(f["id"])), np.argsort(np.array(g["id"]))
        names = sorted(set(f.keys()) - {"connectivity"})
        differ = [n for n in names
                  if n not in g or not np.array_equal(np.array(f[n])[fa], np.array(g[n])[fb])]
    with open(os.path.join(many, "particles.xdmf")) as f:
        index = f.read()
    indexed = sum(name in index for name in b)
    print(f"snapshots: {len(a)}, the last with {len(names)} fields"
          f"{', differing: ' + ', '.join(differ) if differ else ', all equal by id'}")
    return not differ and indexed == len(b)


# diagnostics.csv's columns of the stepper's totals (kernels/diagnostics.hpp): reproducible
# sums, a max and min, so the same text on any number of ranks; the case's own columns are sums
# on the host over the particles in memory order (one rank) or in the ids' order (several)
TOTALS = ("step", "t", "dt", "dt_limit", "kinetic_energy", "max_speed", "com_x", "com_y", "com_z",
          "lower_x", "upper_x", "lower_y", "upper_y", "lower_z", "upper_z")


def same_totals(one, many):
    def columns(directory):
        with open(os.path.join(directory, "diagnostics.csv")) as f:
            rows = list(csv.DictReader(f))
        return [{k: r[k] for k in TOTALS if k in r} for r in rows]

    a, b = columns(one), columns(many)
    differ = sorted({k for ra, rb in zip(a, b) for k in ra if ra[k] != rb.get(k)})
    print(f"diagnostics.csv: {len(a)} rows against {len(b)}"
          f"{', differing: ' + ', '.join(differ) if differ else ', the totals equal as text'}")
    return len(a) == len(b) and len(a) > 1 and not differ


def close(a, b):
    """Equal, numbers within 1e-12 of each other (relative), integers and text exactly."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(close(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= 1e-12 * max(abs(a), abs(b))
    return a == b


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("tensio")
    parser.add_argument("mpiexec")
    parser.add_argument("scene")
    parser.add_argument("out")
    parser.add_argument("--ranks", type=int, required=True)
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--expect-migration", action="store_true")
    parser.add_argument("--expect-empty", action="store_true")
    parser.add_argument("--restart-at", type=float)
    parser.add_argument("--geometry-only", action="store_true")
    parser.add_argument("--env", action="append", default=[])
    parser.add_argument("--expect-device-buffers", action="store_true")
    parser.add_argument("--expect-unstable", action="store_true")
    args = parser.parse_args()

    # Open MPI as root, and without its cross-memory-attach copies, which containers that
    # forbid ptrace refuse (the messages here are small)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_btl_vader_single_copy_mechanism="none")
    # In the sanitizer build, Open MPI's own allocations that outlive MPI_Finalize (many in the
    # components it unloads, whose frames LeakSanitizer cannot name to suppress them) are not
    # this code's leaks: the runs on several ranks check memory errors and undefined behaviour,
    # the one-rank runs (no MPI) check leaks too.
    ranks_env = dict(env)
    if "ASAN_OPTIONS" in env:
        ranks_env["ASAN_OPTIONS"] = env["ASAN_OPTIONS"] + ":detect_leaks=0"
    ranks_env.update(kv.split("=", 1) for kv in args.env)
    shutil.rmtree(args.out, ignore_errors=True)
    sets = [x for s in args.set for x in ("--set", s)]
    one, many, early = (os.path.join(args.out, d) for d in ("one_rank", "ranks", "early"))
    common = ["--quiet", "--threads", "1"]
    status = UNSTABLE if args.expect_unstable else 0
    run([args.tensio, "run", args.scene, "--out", one, *common, *sets], env, status)
    # unbound: CTest runs two tests at a time, whose ranks would otherwise share the cores
    # that each launcher binds its first ranks to
    ranks = [args.mpiexec, "-np", str(args.ranks), "--oversubscribe", "--bind-to", "none",
             args.tensio, "run", args.scene]
    if args.restart_at is None:
        run([*ranks, "--out", many, *common, *sets], ranks_env, status)
    else:
        run([args.tensio, "run", args.scene, "--out", early, *common, *sets, "--set",
             f"run.t_end={args.restart_at}"], env)
        run([*ranks, "--out", early, "--restart", os.path.join(early, "checkpoint.h5"), *common,
             *sets], ranks_env)
        many = early

    failed = False
    if not args.geometry_only and not args.expect_unstable:
        a, b = state(one), state(many)
        if not np.array_equal(a["id"], b["id"]):
            sys.exit("check_ranks: the runs hold different particles")
        for name in STATE:
            same = np.array_equal(a[name], b[name])
            worst = 0.0 if same else float(np.max(np.abs(a[name] - b[name])))
            print(f"{name}: {'bitwise equal' if same else f'differs, by up to {worst:.3e}'}")
            failed |= not same
        if args.restart_at is None:
            failed |= not same_totals(one, many)
    elif not snapshots(one):
        sys.exit("check_ranks: the geometry-only run wrote no snapshot")
    failed |= not same_snapshots(one, many)
    with open(os.path.join(many, "summary.json")) as f:
        summary = json.load(f)
    if args.geometry_only:
        with open(os.path.join(one, "summary.json")) as f:
            expected = json.load(f)["metrics"]
        differ = sorted(k for k in set(expected) | set(summary["metrics"])
                        if not close(expected.get(k), summary["metrics"].get(k)))
        print(f"metrics: {len(expected)}"
              f"{', differing: ' + ', '.join(differ) if differ else ', all equal'}")
        failed |= bool(differ) or not expected
    r = summary["ranks"]
    print(f"ranks {r['count']}, ghosts {r['ghosts']}, migrated {r['migrated']}, "
          f"rebalances {r['rebalances']}, device buffers {r['device_buffers']}, "
          f"empty {r['empty']}, status {summary['status']}, steps {summary['steps']}")
    if args.expect_unstable:
        with open(os.path.join(one, "summary.json")) as f:
            expected = json.load(f).get("failure")
        print(f"failure on one rank: {expected}\nfailure on {args.ranks}: {summary.get('failure')}")
        failed |= expected is None or summary.get("failure") != expected
    ending = "unstable" if args.expect_unstable else "completed"
    checks = [(summary["status"] == ending, f"the run {ending}"),
              (r["count"] == args.ranks, f"ran on {args.ranks} ranks")]
    if args.expect_migration:
        checks.append((r["migrated"] > 0, "particles migrated between ranks"))
    if args.expect_empty:
        checks.append((r["empty"] > 0, "a rank owned no particle"))
    if args.expect_device_buffers:
        checks.append((r["device_buffers"], "the halos from the device's buffers"))
    for ok, what in checks:
        if not ok:
            print(f"check_ranks: expected: {what}")
            failed = True
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
