#!/usr/bin/env python3
"""Two builds side by side, kernel by kernel: each case is run by each build in turn, ROUNDS
times, under the Kokkos Tools connector bench/cpu/kernel_timer.cpp, and the table gives, per
build and case, the least over the rounds of each column: the seconds in the kernels whose
labels start with PREFIX, in all kernels, and the run's wall time. The kernel times are the kernels' own on OpenMP, so they
shift less than the wall time on a shared machine.

Usage: /usr/bin/python3 bench/cpu/kernel_ab.py OLD_TENSIO NEW_TENSIO --timer LIBKERNEL_TIMER.so
           [--rounds 3] [--threads 2] [--prefix tensio::binning::neighbour_list,...]
           [--case LABEL "ARGS" ...]
--case (repeatable) replaces the four cases below with the tensio arguments ARGS (one string,
split as a shell would), for example --case "static drop" "run cases/static_drop.toml --set
run.t_end=0.01"."""
import argparse
import json
import os
import shlex
import subprocess
import tempfile

CASES = [
    ("oscillating_droplet (run)", ["run", "cases/oscillating_droplet.toml"]),
    ("dam_break to 0.1 s (run)", ["run", "cases/dam_break.toml", "--set", "run.t_end=0.1"]),
    ("square_droplet 1e5 (bench, 20 steps)",
     ["bench", "cases/square_droplet.toml", "--particles", "1e5", "--steps", "20"]),
    ("cube_droplet 1e5 (bench, 5 steps)",
     ["bench", "cases/cube_droplet.toml", "--particles", "1e5", "--steps", "5"]),
]
LIST_KERNELS = ("tensio::binning::neighbour_list,tensio::binning::count_neighbours,"
                "tensio::binning::list_offsets,tensio::binning::fill_list")


def run(binary, args, threads, timer, prefixes, work):
    out = os.path.join(work, "out")
    times = os.path.join(work, "kernels.txt")
    command = [binary] + args + ["--threads", str(threads)]
    command += ["--out", out + ".json"] if args[0] == "bench" else ["--out", out, "-q",
                                                                      "--overwrite"]
    env = dict(os.environ, OMP_PROC_BIND="false", KOKKOS_PROFILE_LIBRARY=timer,
               KERNEL_TIMER_OUT=times)
    subprocess.run(command, check=True, env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    selected = every = 0.0
    with open(times) as f:
        for line in f:
            if line.startswith("#"):
                continue
            seconds, _, _, label = line.split(maxsplit=3)
            every += float(seconds)
            if label.strip().startswith(prefixes):
                selected += float(seconds)
    wall = None
    if args[0] == "run":
        with open(os.path.join(out, "summary.json")) as f:
            wall = json.load(f)["wall_seconds"]
    return selected, every, wall


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--timer", required=True)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--prefix", default=LIST_KERNELS)
    parser.add_argument("--case", nargs=2, action="append", metavar=("LABEL", "ARGS"))
    a = parser.parse_args()
    prefixes = tuple(a.prefix.split(","))
    cases = [(label, shlex.split(args)) for label, args in a.case] if a.case else CASES
    best = {}
    with tempfile.TemporaryDirectory() as work:
        for _ in range(a.rounds):
            for name, args in cases:
                for build in (a.old, a.new):
                    r = run(build, args, a.threads, a.timer, prefixes, work)
                    key = (name, build)
                    best[key] = [min(x, y) if x is not None else None
                                 for x, y in zip(best.get(key, r), r)]
    print("| case | build | selected kernels (s) | all kernels (s) | wall (s) |")
    print("|---|---|---|---|---|")
    for name, _ in cases:
        for build in (a.old, a.new):
            s, e, w = best[(name, build)]
            wall = f"{w:.2f}" if w is not None else "-"
            print(f"| {name} | {build} | {s:.3f} | {e:.3f} | {wall} |")
        (s0, e0, _), (s1, e1, _) = best[(name, a.old)], best[(name, a.new)]
        selected = f"{s0 / s1:.2f}" if s1 > 0.0 else "-"  # none of the case's kernels selected
        print(f"| {name} | ratio old / new | {selected} | {e0 / e1:.2f} | |")


if __name__ == "__main__":
    main()
