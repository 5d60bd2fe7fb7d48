#!/usr/bin/env python3
"""Issue 17's targets measured in one run, an old build beside a new one, into OUT/targets.md
and OUT/targets.json:
- particle-steps/s of `tensio bench` on the square drop (2D) and the cube drop (3D) at 1e5
  particles, and of a whole run of the oscillating drop as `make run` takes it (each build's own
  make-run command: the new one with run.stage_timing), ROUNDS interleaved rounds, the builds in
  turn, with the best, the median and the per-round ratios;
- of the new build, from the same bench runs: the largest stage's share of the stage-timed step,
  the momentum loop's cycles per interaction (the clock /proc/cpuinfo reports, times the
  threads, over the loop's pairs within r_c a second), and the kernel launches of a counted step,
  where the skin's list holds and (one more bench, neighbours.skin_over_dx = 0) where the list
  is built.
A shared machine's speed moves between rounds: only the ratios of one round compare builds.

Usage: /usr/bin/python3 bench/cpu/targets.py OLD_TENSIO NEW_TENSIO --out bench/results/cpu
           [--rounds 7] [--threads 2]"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from bench_report import clock_hz  # noqa: E402

BENCH_CASES = [("square drop, 1e5 (bench)", "cases/square_droplet.toml"),
               ("cube drop, 1e5 (bench)", "cases/cube_droplet.toml")]
RUN_CASE = ("oscillating drop (make run's run)", "cases/oscillating_droplet.toml")


def call(command):
    env = dict(os.environ, OMP_PROC_BIND="false")
    subprocess.run(command, check=True, env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)


def bench(binary, case, threads, out, extra=()):
    call([binary, "bench", case, "--particles", "1e5", "--steps", "20", "--threads",
          str(threads), "--out", out, *extra])
    with open(out) as f:
        return json.load(f)["results"][0]


def run(binary, case, threads, out, new):
    # each build's make-run command (the old one had neither --overwrite nor stage timing)
    extra = ["--overwrite", "--set", "run.stage_timing=true"] if new else []
    shutil.rmtree(out, ignore_errors=True)
    call([binary, "run", case, "--out", out, "--threads", str(threads), *extra])
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["particle_steps_per_second"]


def shares(result, clock, threads):
    stages = result["stages"]
    total = sum(s["seconds_per_step"] for s in stages.values())
    largest = max(stages, key=lambda k: stages[k]["seconds_per_step"])
    momentum = stages["momentum"]["particles_per_second"] * result["neighbours_per_particle"]
    return {"largest_stage": largest,
            "largest_share": stages[largest]["seconds_per_step"] / total,
            "momentum_share": stages["momentum"]["seconds_per_step"] / total,
            "momentum_cycles_per_interaction": clock * threads / momentum,
            "launches": result["device_calls_per_step"]["kernel_launches"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--out", required=True)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    clock = clock_hz()
    if clock is None:
        raise SystemExit("targets.py: /proc/cpuinfo gives no clock")
    names = [c[0] for c in BENCH_CASES] + [RUN_CASE[0]]
    rate = {name: {"old": [], "new": []} for name in names}
    new_stages = {c[0]: [] for c in BENCH_CASES}
    with tempfile.TemporaryDirectory() as work:
        for r in range(args.rounds):
            for name, case in BENCH_CASES:
                for build in ("old", "new"):
                    binary = getattr(args, build)
                    result = bench(binary, case, args.threads, os.path.join(work, "b.json"))
                    rate[name][build].append(result["particle_steps_per_second"])
                    if build == "new":
                        new_stages[name].append(shares(result, clock, args.threads))
            for build in ("old", "new"):
                rate[RUN_CASE[0]][build].append(
                    run(getattr(args, build), RUN_CASE[1], args.threads,
                        os.path.join(work, "run"), build == "new"))
            print(f"round {r + 1}: " + ", ".join(
                f"{n}: {rate[n]['new'][-1] / rate[n]['old'][-1]:.2f}" for n in names), flush=True)
        building = {name: bench(args.new, case, args.threads, os.path.join(work, "b.json"),
                                ["--set", "neighbours.skin_over_dx=0"])
                    ["device_calls_per_step"]["kernel_launches"]
                    for name, case in BENCH_CASES}
    report = {"clock_hz": clock, "threads": args.threads, "rounds": args.rounds,
              "old": args.old, "new": args.new, "particle_steps_per_second": rate,
              "new_stages": new_stages, "launches_list_building": building}
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "targets.json"), "w") as f:
        json.dump(report, f, indent=1)
    with open(os.path.join(args.out, "targets.md"), "w") as f:
        f.write(markdown(report))
    print(markdown(report))


def markdown(rep):
    rate = rep["particle_steps_per_second"]
    lines = ["# Issue 17's targets, old build beside new, in one run", "",
             f"`/usr/bin/python3 bench/cpu/targets.py {rep['old']} {rep['new']} --rounds "
             f"{rep['rounds']} --threads {rep['threads']}`: {rep['rounds']} interleaved rounds, "
             f"{rep['threads']} OpenMP threads, clock {rep['clock_hz'] / 1e9:.3f} GHz "
             "(/proc/cpuinfo). A shared machine: compare within a round.", "",
             "## Particle-steps/s (target: 3 times the old build's)", "",
             "| case | old best | new best | best / best | old median | new median | "
             "median / median | ratio per round (min, median, max) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, r in rate.items():
        ratios = [n / o for n, o in zip(r["new"], r["old"])]
        lines.append(f"| {name} | {max(r['old']):.3e} | {max(r['new']):.3e} | "
                     f"{max(r['new']) / max(r['old']):.2f} | {statistics.median(r['old']):.3e} | "
                     f"{statistics.median(r['new']):.3e} | "
                     f"{statistics.median(r['new']) / statistics.median(r['old']):.2f} | "
                     f"{min(ratios):.2f}, {statistics.median(ratios):.2f}, {max(ratios):.2f} |")
    lines += ["", "## The new build's step at 1e5 (targets: no stage above 25 %, the momentum "
              "loop at 7 cycles per interaction or fewer, at most 25 launches)", "",
              "Over the rounds' stage-timed steps (`tensio bench`): min, median and max.", "",
              "| case | largest stage | its share | momentum's share | momentum cycles per "
              "interaction | launches (list holds) | launches (list built) |",
              "|---|---|---|---|---|---|---|"]
    for name, runs in rep["new_stages"].items():
        def spread(key, scale=1.0, fmt="{:.1f}"):
            values = sorted(s[key] * scale for s in runs)
            return ", ".join(fmt.format(v) for v in
                             (values[0], statistics.median(values), values[-1]))
        largest = sorted({s["largest_stage"] for s in runs})
        lines.append(f"| {name} | {' / '.join(largest)} | {spread('largest_share', 100)} % | "
                     f"{spread('momentum_share', 100)} % | "
                     f"{spread('momentum_cycles_per_interaction', fmt='{:.2f}')} | "
                     f"{runs[0]['launches']} | {rep['launches_list_building'][name]} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
