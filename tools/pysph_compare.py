#!/usr/bin/env python3
"""A peer side by side: PySPH's examples/surface_tension/square_droplet.py (Debian's
python3-pysph, Morris CSF, two-phase in a periodic unit box) and Tensio on the same physical
drop (L = 0.3, sigma = 1, rho = 1, nu = 0.2, dx = 0.0125, the quintic spline with h = 1.3 dx,
c0 = 20) as a free surface with method A, each on the same machine and thread count. Reports
particle-steps per second of each, their ratio, and the Laplace pressure jump each reaches at
t_end against sigma / R with R = L / sqrt(pi).

Usage: /usr/bin/python3 tools/pysph_compare.py --tensio build/openmp/src/tensio --out DIR
           [--threads 2] [--t-end 0.3]
PySPH compiles its kernels on the first run (about 30 s)."""
import argparse
import glob
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

L, SIGMA, RHO, NU, DX, HDX, C0 = 0.3, 1.0, 1.0, 0.2, 0.0125, 1.3, 20.0
RADIUS = L / math.sqrt(math.pi)

SCENE = f"""[case]
name = "pysph_square_droplet"
description = "PySPH's square droplet as a free surface: L = 0.3, sigma = 1, rho = 1, nu = 0.2"
dimension = 2
reference = "laplace"
[geometry]
shape = "rectangle"
size = [{L}, {L}]
dx = {DX}
[fluid]
rho0 = {RHO}
mu = {NU * RHO}
sigma = {SIGMA}
c0 = {C0}
[kernel]
name = "quintic_spline"
h_over_dx = {HDX}
[surface_tension]
method = "A"
[run]
t_end = {{t_end}}
output_interval = {{t_end}}
"""


def run_pysph(out, threads, t_end):
    import pysph.examples.surface_tension.square_droplet as case
    directory = os.path.join(out, "pysph")
    steps = int(math.ceil(t_end / case.dt))
    command = ["pysph", "run", "surface_tension.square_droplet", "--openmp", "--tf", str(t_end),
               "-d", directory, "--pfreq", str(steps)]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    print(" ".join(command), flush=True)
    started = time.time()
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        raise RuntimeError(result.stdout + result.stderr)
    text = result.stdout + result.stderr
    run_seconds = float(re.search(r"Run took: ([0-9.]+) secs", text).group(1))
    from pysph.solver.utils import load
    last = sorted(glob.glob(os.path.join(directory, "square_droplet_*.hdf5")) +
                  glob.glob(os.path.join(directory, "square_droplet_*.npz")),
                  key=lambda p: int(re.search(r"_(\d+)\.", p).group(1)))[-1]
    fluid = load(last)["arrays"]["fluid"]
    x, y, p, colour = fluid.get("x"), fluid.get("y"), fluid.get("p"), fluid.get("color")
    real = len(x)
    inside = (colour > 0.5)
    cx, cy = x[inside].mean(), y[inside].mean()
    r = np.hypot(x - cx, y - cy)
    jump = p[inside & (r < RADIUS / 2)].mean() - p[~inside & (r > 1.5 * RADIUS)].mean()
    return {"particles": int(real), "drop_particles": int(inside.sum()), "steps": steps,
            "run_seconds": run_seconds, "wall_seconds": time.time() - started,
            "particle_steps_per_second": real * steps / run_seconds, "pressure_jump": jump,
            "kernel": "QuinticSpline, h = 1.3 dx (support 3.9 dx)",
            "scheme": "Morris CSF, two-phase (drop and surrounding liquid of equal density), "
                      "transport-velocity PEC integrator, periodic box, fixed dt"}


def run_tensio(tensio, out, threads, t_end):
    scene = os.path.join(out, "tensio_square_droplet.toml")
    with open(scene, "w") as f:
        f.write(SCENE.format(t_end=t_end))
    directory = os.path.join(out, "tensio")
    command = [tensio, "run", scene, "--out", directory, "--quiet", "--overwrite", "--threads",
               str(threads)]
    print(" ".join(command), flush=True)
    subprocess.run(command, check=True)
    with open(os.path.join(directory, "summary.json")) as f:
        s = json.load(f)
    return {"particles": s["particles"], "steps": s["steps"], "run_seconds": s["wall_seconds"],
            "particle_steps_per_second": s["particle_steps_per_second"],
            "pressure_jump": s["metrics"]["pressure_inside_mean"],
            "circularity": s["metrics"]["circularity"], "status": s["status"],
            "kernel": "quintic_spline, h = 1.3 dx (support 3.9 dx)",
            "scheme": "method A (corrected normals, Sirotkin curvature, gradient delta), free "
                      "surface (only the drop), adaptive dt"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tensio", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--t-end", type=float, default=0.3)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    theory = SIGMA / RADIUS
    peer = run_pysph(args.out, args.threads, args.t_end)
    ours = run_tensio(args.tensio, args.out, args.threads, args.t_end)
    ratio = ours["particle_steps_per_second"] / peer["particle_steps_per_second"]
    report = {"threads": args.threads, "t_end": args.t_end, "pressure_theory": theory,
              "pysph": peer, "tensio": ours, "throughput_ratio_tensio_over_pysph": ratio}
    with open(os.path.join(args.out, "pysph_comparison.json"), "w") as f:
        json.dump(report, f, indent=1)
    rows = []
    for name, r in (("PySPH 1.0b1", peer), ("Tensio", ours)):
        error = abs(r["pressure_jump"] - theory) / theory
        rows.append(f"| {name} | {r['scheme']} | {r['kernel']} | {r['particles']} | {r['steps']} |"
                    f" {r['run_seconds']:.1f} | {r['particle_steps_per_second']:.3g} | "
                    f"{r['pressure_jump']:.3f} ({100 * error:.1f} %) |")
    text = "\n".join([
        "# Tensio beside PySPH: the square droplet", "",
        f"Same machine, {args.threads} OpenMP threads each, t_end = {args.t_end} "
        f"(`tools/pysph_compare.py`). Laplace jump sigma / R = {theory:.3f}.", "",
        "| code | model | kernel | particles | steps | run (s) | particle-steps/s | "
        "pressure jump at t_end (error) |", "|---|---|---|---|---|---|---|---|", *rows, "",
        f"Throughput per particle-step: Tensio / PySPH = **{ratio:.1f}**. What differs: PySPH "
        "simulates the surrounding liquid too (all particles of the box count, 8 times the "
        "drop), evaluates the forces twice per step (predictor-corrector) and has no "
        "free-surface detection; Tensio simulates the drop alone with the interface stages of "
        "method A. The run seconds exclude PySPH's compilation and setup.", ""])
    with open(os.path.join(args.out, "pysph_comparison.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
