#!/usr/bin/env python3
"""The Verlet skin's default, measured: whole runs of the 2D square drop at 1e5 particles, the 3D
cube drop at 1e5, the oscillating drop of `make run` and the dam break (walls, the fastest flow),
each with neighbours.skin_over_dx at every value given, one build, the same threads (and, with
--cases, the validation's square drop, static drop and water oscillating drop, whole). For each run:
wall seconds, particle-steps/s against the skin 0 run (a list every step), the list builds, the
largest distance between a particle at the end and the same particle of the skin 0 run (over dx),
and every metric of the summary against skin 0's. Writes OUT/skin.json and OUT/skin.md.

Usage: /usr/bin/python3 tools/skin_study.py build/openmp/src/tensio --out bench/results/cpu
           [--skins 0,0.1,0.2,0.3,0.5,1] [--threads 2] [--repeat 2] [--cases square,cube]
--repeat N runs every (case, skin) N times, interleaved, and keeps the fastest (the machine is
shared: a time is the least a run took)."""
import argparse
import json
import os
import subprocess
import sys

import h5py
import numpy as np

# name: scene, overrides (the square and cube at 1e5 particles, from the start, where the corners
# move fastest)
CASES = {
    "square": ("cases/square_droplet.toml",
               ["geometry.dx=1.58e-5", "run.max_steps=300", "run.t_end=0.2",
                "run.output_interval=0.2", "run.diagnostics_interval=0.0002"]),
    "cube": ("cases/cube_droplet.toml",
             ["geometry.dx=6.45e-5", "run.max_steps=60", "run.t_end=0.05",
              "run.output_interval=0.05", "run.diagnostics_interval=0.0005"]),
    "oscillating": ("cases/oscillating_droplet.toml", []),
    # the validation's own cases, whole, for their metrics
    "square_paper": ("cases/square_droplet.toml", []),
    "static_drop": ("cases/static_drop.toml", []),
    "oscillating_water": ("cases/stiff/oscillating_water.toml", []),
    "dam_break": ("cases/dam_break.toml", ["run.t_end=0.2", "run.output_interval=0.2"]),
}


def run(binary, case, skin, threads, out):
    scene, overrides = CASES[case]
    command = [binary, "run", scene, "--out", out, "--threads", str(threads), "--quiet",
               "--overwrite", "--set", f"neighbours.skin_over_dx={skin}"]
    for o in overrides:
        command += ["--set", o]
    print(" ".join(command), flush=True)
    # a run that stops as unstable (exit 3) is a result: its summary says where and why
    done = subprocess.run(command, env=dict(os.environ, OMP_PROC_BIND="false"))
    path = os.path.join(out, "summary.json")
    if not os.path.exists(path):
        sys.exit(f"{out}: tensio wrote no summary (exit {done.returncode})")
    with open(path) as f:
        return json.load(f)


def final_positions(out):
    """The last snapshot's positions, ordered by particle id."""
    with open(os.path.join(out, "particles.xdmf")) as f:
        text = f.read()
    last = sorted(n for n in os.listdir(out) if n.startswith("particles_") and n.endswith(".h5"))
    if not last or last[-1] not in text:
        sys.exit(f"{out}: no snapshot")
    with h5py.File(os.path.join(out, last[-1]), "r") as f:
        x, ids = f["x"][...], f["id"][...]
    order = np.argsort(ids)
    return x[order]


def numbers(metrics, prefix=""):
    """The summary's metrics flattened to name: number."""
    flat = {}
    for k, v in metrics.items():
        if isinstance(v, dict):
            flat.update(numbers(v, f"{prefix}{k}."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            flat[f"{prefix}{k}"] = float(v)
    return flat


def largest_change(metrics, reference):
    """The metric whose relative change from the reference is the largest, and that change."""
    worst, name = 0.0, "-"
    for k, ref in reference.items():
        if k not in metrics or "seconds" in k:
            continue
        scale = max(abs(ref), 1e-300)
        change = abs(metrics[k] - ref) / scale
        if change > worst:
            worst, name = change, k
    return name, worst


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("--out", required=True)
    parser.add_argument("--skins", default="0,0.1,0.2,0.3,0.5,1")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--cases", default="square,cube,oscillating,dam_break")
    parser.add_argument("--work", default="/tmp/tensio_skin_study")
    args = parser.parse_args()
    skins = [s.strip() for s in args.skins.split(",")]
    if skins[0] != "0":
        skins.insert(0, "0")
    cases = [c.strip() for c in args.cases.split(",")]
    for c in cases:
        if c not in CASES:
            sys.exit(f"no case {c}: one of {', '.join(CASES)}")

    results = {c: {} for c in cases}
    for _ in range(args.repeat):
        for case in cases:
            for skin in skins:
                out = os.path.join(args.work, case, skin)
                summary = run(args.binary, case, skin, args.threads, out)
                kept = results[case].get(skin)
                if kept is None or summary["wall_seconds"] < kept["wall_seconds"]:
                    x = final_positions(out)
                    results[case][skin] = {
                        "wall_seconds": summary["wall_seconds"],
                        "particles": summary["particles"],
                        "steps": summary["steps"],
                        "status": summary["status"],
                        "particle_steps_per_second": summary["particle_steps_per_second"],
                        "list_builds": summary["neighbours"]["list_builds"],
                        "dx": summary["dx"],
                        "metrics": numbers(summary["metrics"]),
                        "x": x,
                    }

    rows = []
    for case in cases:
        ref = results[case]["0"]
        for skin in skins:
            r = results[case][skin]
            # (nan where the runs did not end at the same step: one stopped as unstable)
            moved = (float(np.max(np.linalg.norm(r["x"] - ref["x"], axis=1))) / r["dx"]
                     if r["x"].shape == ref["x"].shape and r["steps"] == ref["steps"]
                     else float("nan"))
            name, change = largest_change(r["metrics"], ref["metrics"])
            rows.append({"case": case, "skin_over_dx": float(skin), "particles": r["particles"],
                         "steps": r["steps"], "status": r["status"],
                         "list_builds": r["list_builds"], "wall_seconds": r["wall_seconds"],
                         "particle_steps_per_second": r["particle_steps_per_second"],
                         "speedup": r["particle_steps_per_second"] /
                         ref["particle_steps_per_second"],
                         "largest_position_difference_over_dx": moved,
                         "largest_metric_change": {"metric": name, "relative": change}})

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "skin.json"), "w") as f:
        json.dump({"binary": args.binary, "threads": args.threads, "repeat": args.repeat,
                   "cases": {c: [CASES[c][0]] + CASES[c][1] for c in cases}, "runs": rows}, f,
                  indent=1)
    lines = ["# The Verlet skin: whole runs at each neighbours.skin_over_dx",
             "",
             f"One build ({args.binary}), OpenMP with {args.threads} threads, fastest of "
             f"{args.repeat} interleaved rounds. Regenerate: `/usr/bin/python3 tools/skin_study.py "
             f"{args.binary} --out {args.out} --skins {args.skins} --repeat {args.repeat}`.",
             "Speed-up: particle-steps/s over the skin 0 run's (a list at every step). Position: "
             "the largest distance between a particle at the end and the same particle of the "
             "skin 0 run, over dx. Metric: the summary's metric that changed most from skin 0's, "
             "relatively.",
             "",
             "| case | particles | steps | status | skin / dx | list builds | wall s | speed-up | "
             "position / dx | metric | change |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        m = r["largest_metric_change"]
        lines.append(f"| {r['case']} | {r['particles']} | {r['steps']} | {r['status']} | "
                     f"{r['skin_over_dx']:g} | "
                     f"{r['list_builds']} | {r['wall_seconds']:.2f} | {r['speedup']:.3f} | "
                     f"{r['largest_position_difference_over_dx']:.2e} | {m['metric']} | "
                     f"{m['relative']:.1e} |")
    with open(os.path.join(args.out, "skin.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
