#!/usr/bin/env python3
"""Performance-portability benchmark: `tensio bench` on the square drop (2D, 1e4 to 1e6
particles) and the cube drop (3D, 1e4 to 1e5) for each build and thread count given, the
per-stage breakdown of the square drop with method A at 2500 and 1e6 particles, and this
machine's measured memory bandwidth, into OUT/performance.json and OUT/performance.md.

Usage: /usr/bin/python3 tools/bench_report.py --out bench/results/cpu
           --config Serial:build/serial/src/tensio:1 --config OpenMP:build/openmp/src/tensio:1
           --config OpenMP:build/openmp/src/tensio:2 [--steps 10] [--breakdown OpenMP:...:2]
Each --config is LABEL:BINARY:THREADS; the label names the build in the tables and the raw
files, so that an old build measured beside a new one (--config old:/path/to/old/tensio:2
--config new:build/openmp/src/tensio:2) gives one table of both.
A GPU build is one more --config (CUDA:build/cuda/src/tensio:0)."""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

CASES = [("cases/square_droplet.toml", "1e4,1e5,1e6"), ("cases/cube_droplet.toml", "1e4,1e5")]
BREAKDOWN = ("cases/square_droplet.toml", "2500,1e6")
# Stages whose kernel loops over the neighbours of every particle (the rest are per particle); their
# cycles per interaction are per pair within r_c (pair_kernel also takes the skin's entries)
NEIGHBOUR_STAGES = {"colour", "continuity_density", "correction_matrix", "normals", "curvature",
                    "momentum", "near_surface", "surface_delta", "detection", "walls",
                    "pair_kernel"}


def bench(binary, threads, case, counts, steps, out):
    command = [binary, "bench", case, "--particles", counts, "--steps", str(steps), "--out", out]
    if threads:
        command += ["--threads", str(threads)]
    print(" ".join(command), flush=True)
    env = dict(os.environ, OMP_PROC_BIND="false")
    subprocess.run(command, check=True, env=env)
    with open(out) as f:
        return json.load(f)


def device_calls(result):
    """Kernel launches a step, with the reductions among them (builds before the counter: -)."""
    calls = result.get("device_calls_per_step")
    if not calls:
        return "-"
    return f"{calls['kernel_launches']} ({calls['parallel_reduce']})"


def fastest(kept, result):
    """Per particle count, the run with the most particle-steps/s of kept and result."""
    if kept is None:
        return result
    merged = dict(kept, results=[max(a, b, key=lambda r: r["particle_steps_per_second"])
                                 for a, b in zip(kept["results"], result["results"])])
    return merged


def triad_bandwidth(n=20_000_000, repeats=5):
    """STREAM triad a = b + s c in numpy (one thread): bytes moved per second, best of repeats."""
    b, c, a = np.ones(n), np.ones(n), np.empty(n)
    best = 0.0
    for _ in range(repeats):
        start = time.perf_counter()
        np.multiply(c, 3.0, out=a)
        np.add(a, b, out=a)
        seconds = time.perf_counter() - start
        best = max(best, 5 * 8 * n / seconds)  # c read, a written, a read, b read, a written
    return best


def clock_hz():
    """This machine's CPU clock as /proc/cpuinfo reports it (None where it does not)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("cpu MHz"):
                    return float(line.split(":")[1]) * 1e6
    except OSError:
        pass
    return None


def cycles_per_interaction(pairs_per_second, threads, clock):
    """Core cycles per pair interaction of a neighbour loop: the clock times the threads that run
    it over the interactions a second (- for a GPU build, threads 0, or an unknown clock)."""
    if not clock or not threads or not pairs_per_second:
        return "-"
    return f"{clock * threads / pairs_per_second:.1f}"


def parse_config(text):
    label, binary, threads = text.split(":")
    return label, binary, int(threads)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--config", action="append", required=True, type=parse_config)
    parser.add_argument("--breakdown", type=parse_config)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--repeat", type=int, default=1,
                        help="rounds over every config in turn; each count keeps its fastest run")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    report = {"date": time.strftime("%Y-%m-%d %H:%M"), "repeat": args.repeat, "configs": [],
              "breakdown": None}
    best = {}
    for _ in range(args.repeat):
        for label, binary, threads in args.config:
            for case, counts in CASES:
                name = f"{label}_{threads}t_{os.path.basename(case)[:-5]}"
                result = bench(binary, threads, case, counts, args.steps,
                               os.path.join(args.out, f"raw_{name}.json"))
                best[name] = fastest(best.get(name), result)
                if len(report["configs"]) < len(args.config) * len(CASES):
                    report["configs"].append({"label": label, "threads": threads, "case": case,
                                              "name": name})
    for c in report["configs"]:
        c["result"] = best.pop(c["name"])
        raw = os.path.join(args.out, f"raw_{c.pop('name')}")
        with open(raw + ".json", "w") as f:
            json.dump(c["result"], f, indent=1)
        if os.path.exists(raw + ".md"):  # tensio bench's table of the last round, not the kept one
            os.remove(raw + ".md")
    if args.breakdown:
        label, binary, threads = args.breakdown
        result = bench(binary, threads, BREAKDOWN[0], BREAKDOWN[1], args.steps,
                       os.path.join(args.out, "raw_breakdown.json"))
        report["breakdown"] = {"label": label, "threads": threads, "result": result}
    report["triad_bytes_per_second_one_thread"] = triad_bandwidth()
    report["clock_hz"] = clock_hz()
    with open(os.path.join(args.out, "performance.json"), "w") as f:
        json.dump(report, f, indent=1)
    with open(os.path.join(args.out, "performance.md"), "w") as f:
        f.write(markdown(report))
    print(f"bench_report: {args.out}/performance.json and performance.md")
    return 0


def markdown(report):
    first = report["configs"][0]["result"]
    lines = ["# Performance: whole step and every stage", "",
             f"Measured {report['date']} on {first['device']}, Kokkos {first['kokkos_version']}; "
             f"`tensio bench` with the case's own plan (method A), steps timed after one warm-up "
             f"step; {report.get('repeat', 1)} round(s) over the builds in turn, each count keeping "
             f"its fastest run. Shared machine: compare ratios within this table, not with other "
             f"runs.", "",
             "## Whole step", "",
             "| build | backend | threads | case | dim | particles | neighbours | particle-steps/s | "
             "pair interactions/s | step (ms) | launches (reductions) a step |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in report["configs"]:
        for r in c["result"]["results"]:
            lines.append(f"| {c['label']} | {c['result']['backend']} | {c['threads'] or '-'} | "
                         f"{os.path.basename(c['case'])[:-5]} | {r['dimension']} | "
                         f"{r['particles']} | {r['neighbours_per_particle']:.1f} | "
                         f"{r['particle_steps_per_second']:.3g} | "
                         f"{r['neighbour_pairs_per_second']:.3g} | {1e3 * r['step_seconds']:.2f} | "
                         f"{device_calls(r)} |")
    clock = report.get("clock_hz")
    lines += ["", "## Every stage (particles/s; pair interactions/s for neighbour loops)", "",
              "Cycles per interaction: the clock "
              f"({clock / 1e9:.2f} GHz, /proc/cpuinfo) times the threads over the stage's pair "
              "interactions a second (an interaction: one pair within r_c visited by the loop)."
              if clock else "No clock known: no cycles per interaction.", ""]
    for c in report["configs"]:
        for r in c["result"]["results"]:
            lines.append(f"**{c['label']} ({c['result']['backend']}), {c['threads'] or '-'} threads, "
                         f"{os.path.basename(c['case'])[:-5]}, {r['particles']} particles**")
            lines += ["", "| stage | particles/s | pair interactions/s | cycles per interaction |",
                      "|---|---|---|---|"]
            for stage, s in sorted(r["stages"].items()):
                rate = s["particles_per_second"] * r["neighbours_per_particle"]
                pairs, cycles = "-", "-"
                if stage in NEIGHBOUR_STAGES:
                    pairs = f"{rate:.3g}"
                    cycles = cycles_per_interaction(rate, c["threads"], clock)
                lines.append(f"| {stage} | {s['particles_per_second']:.3g} | {pairs} | {cycles} |")
            lines.append("")
    if report["breakdown"]:
        b = report["breakdown"]
        lines += ["## Where the time goes: square drop, method A "
                  f"({b['result']['backend']}, {b['threads']} threads)", ""]
        results = b["result"]["results"]
        lines += ["| stage | " + " | ".join(f"{r['particles']} particles: ms/step (share)"
                                            for r in results) + " |",
                  "|---" * (1 + len(results)) + "|"]
        stages = sorted(results[0]["stages"], key=lambda k: -results[-1]["stages"][k][
            "seconds_per_step"])
        for stage in stages:
            cells = []
            for r in results:
                s = r["stages"][stage]["seconds_per_step"]
                cells.append(f"{1e3 * s:.3f} ({100 * s / r['step_seconds']:.1f} %)")
            lines.append(f"| {stage} | " + " | ".join(cells) + " |")
        lines.append("| whole step | " + " | ".join(f"{1e3 * r['step_seconds']:.3f}"
                                                   for r in results) + " |")
    bandwidth = report["triad_bytes_per_second_one_thread"]
    lines += ["", f"Measured memory bandwidth (numpy STREAM triad, one thread): "
              f"{bandwidth / 1e9:.1f} GB/s.", ""]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
