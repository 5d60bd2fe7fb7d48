#!/usr/bin/env python3
"""Time to accuracy against a peer: PySPH's examples/surface_tension/square_droplet.py (Debian's
python3-pysph: Morris CSF, two-phase in a periodic unit box) and Tensio on the same physical drop
(L = 0.3, sigma = 1, rho = 1, nu = 0.2, c0 = 20) as a free surface, each run as a resolution
ladder on the same machine with the same threads, in one run of this script.

Both codes are measured the same way: the pressure jump is the mean over the last quarter of the
run (t_end = 0.3 by default) of the mean pressure within R / 2 of the drop's centre, less (PySPH)
the mean pressure of the outer liquid beyond 1.5 R; the error is against the Laplace jump
sigma / R, R = L / sqrt(pi). The wall time is the whole process's, PySPH's kernels compiled
beforehand (a warm-up run at the coarsest level, not counted). The time each code needs to reach
an error is read off its ladder: log time interpolated linearly in log error between the two
levels that bracket it; a level at or below the error gives its own time; an error below every
level is "not reached".

Tensio runs its models, all with the implicit viscosity (the explicit viscous limit binds here):
`A` (the paper's method A, spiky3 at r_c = 3 dx: Tensio's default), `A_consistent` (A with the
four inconsistencies of cases/CONVERGENCE.md removed, same kernel) and `A_quintic` (method A with
PySPH's kernel, the quintic spline at h = 1.3 dx). A ladder whose signed error changes sign
reaches an error at a crossing of zero, not by converging: the report says so.

Usage: /usr/bin/python3 tools/pysph_compare.py --tensio build/openmp/src/tensio --out DIR
           [--report-only] [--threads 2] [--t-end 0.3] [--pysph-dx 0.025,0.0125,0.00625]
           [--tensio-dx 0.0125,0.00625,0.003125] [--models A,A_consistent,A_quintic]
Writes DIR/pysph_comparison.json and DIR/pysph_comparison.md; the runs stay in DIR."""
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

L, SIGMA, RHO, NU, C0 = 0.3, 1.0, 1.0, 0.2, 20.0
PYSPH_DX = 0.0125
RADIUS = L / math.sqrt(math.pi)
JUMP = SIGMA / RADIUS
TARGETS = (0.05, 0.02)

SPIKY3 = 'name = "spiky3"\nsupport_over_dx = 3.0'
# (description, [kernel] table, [surface_tension] table)
MODELS = {
    "A": ("method A, spiky3 at r_c = 3 dx (Tensio's default)", SPIKY3, 'method = "A"'),
    "A_consistent": (
        "A_consistent of cases/CONVERGENCE.md (band curvature at the interface, normalised "
        "delta and gradient), spiky3 at r_c = 3 dx", SPIKY3 + "\nnormalise_gradient = true",
        'method = "custom"\nnormals = "color_gradient_corrected"\ncurvature = "sirotkin_band"\n'
        'curvature_at = "interface"\ndelta = "gradient"\nband = "transition"\n'
        "normalise_delta = true"),
    "A_quintic": ("method A, quintic spline at h = 1.3 dx (PySPH's kernel)",
                  'name = "quintic_spline"\nh_over_dx = 1.3', 'method = "A"'),
    # The balanced models keep eq. 2's Laplacian viscous form here: the central form of
    # cases/CONVERGENCE.md is explicit only, and this drop's viscous step limit (nu = 0.2) would
    # take it 6 times the steps of the implicit solve at dx = 0.00625.
    "balanced_interface": (
        "balanced_interface of cases/CONVERGENCE.md (the balanced force with Sirotkin's curvature "
        "moved to the interface, normalised gradient) with eq. 2's Laplacian viscous term, spiky3 "
        "at r_c = 3 dx", SPIKY3 + "\nnormalise_gradient = true",
        'method = "custom"\nnormals = "color_gradient_corrected"\ncurvature = "sirotkin"\n'
        'curvature_at = "interface"\nband = "transition"\nforce = "balanced"\n'
        'balanced_curvature = "surface"'),
    "balanced_fit": (
        "balanced_fit of cases/CONVERGENCE.md (the balanced force with the curvature fitted over "
        "the surface particles, normalised gradient) with eq. 2's Laplacian viscous term, spiky3 "
        "at r_c = 3 dx", SPIKY3 + "\nnormalise_gradient = true",
        'method = "custom"\nnormals = "color_gradient_corrected"\ncurvature = "surface_fit"\n'
        'band = "transition"\nforce = "balanced"\nbalanced_curvature = "surface"'),
}

SCENE = """[case]
name = "pysph_square_droplet"
description = "PySPH's square droplet as a free surface: L = 0.3, sigma = 1, rho = 1, nu = 0.2"
dimension = 2
reference = "laplace"
[geometry]
shape = "rectangle"
size = [{L}, {L}]
dx = {dx}
[fluid]
rho0 = {rho}
mu = {mu}
sigma = {sigma}
c0 = {c0}
[kernel]
{kernel}
[surface_tension]
{surface_tension}
[viscosity]
integration = "implicit"
[run]
t_end = {t_end}
output_interval = {t_end}
"""

# The example fixes its resolution in module constants; this sets them for another dx with the
# example's own rules (h = hdx dx, dt = 0.9 min(CFL, viscous, force)), prints the steps its fixed
# dt takes to t_end and runs it, writing about OUTPUTS snapshots.
# argv: DX T_END OUTPUTS DIRECTORY
PYSPH_DRIVER = """
import math
import sys
import pysph.examples.surface_tension.square_droplet as case
dx, t_end, outputs, directory = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
case.dx = case.dy = dx
case.dxb2 = case.dyb2 = 0.5 * dx
case.volume = dx * dx
case.h0 = case.hdx * dx
case.epsilon = 0.01 / case.h0
case.dt_cfl = 0.25 * case.h0 / (1.1 * case.c0)
case.dt_viscous = 0.125 * case.h0 ** 2 / case.nu
case.dt = 0.9 * min(case.dt_cfl, case.dt_viscous, case.dt_force)
steps = int(math.ceil(t_end / case.dt))
print("steps =", steps)
case.SquareDroplet(fname="square_droplet").run(
    ["--openmp", "--tf", str(t_end), "-d", directory, "--pfreq", str(max(1, steps // outputs))])
"""


def pysph_jump(directory, t_end):
    from pysph.solver.utils import load
    files = glob.glob(os.path.join(directory, "square_droplet_*.hdf5")) + \
        glob.glob(os.path.join(directory, "square_droplet_*.npz"))
    jumps = []
    for path in files:
        data = load(path)
        if data["solver_data"]["t"] < 0.75 * t_end - 1e-12:
            continue
        fluid = data["arrays"]["fluid"]
        x, y, p, colour = fluid.get("x"), fluid.get("y"), fluid.get("p"), fluid.get("color")
        inside = colour > 0.5
        cx, cy = x[inside].mean(), y[inside].mean()
        r = np.hypot(x - cx, y - cy)
        jumps.append(p[inside & (r < RADIUS / 2)].mean() - p[~inside & (r > 1.5 * RADIUS)].mean())
    if not jumps:
        raise RuntimeError(f"no PySPH output in the last quarter of the run in {directory}")
    return float(np.mean(jumps)), len(x), len(jumps)


def run_pysph(out, threads, t_end, dx):
    directory = os.path.join(out, f"pysph_dx{dx:g}")
    command = [sys.executable, "-c", PYSPH_DRIVER, str(dx), str(t_end), "40", directory]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    print(" ".join(command[:2] + ["<driver>"] + command[3:]), flush=True)
    started = time.time()
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    wall = time.time() - started
    text = result.stdout + result.stderr
    if result.returncode != 0:
        raise RuntimeError(text)
    steps = int(re.search(r"steps = (\d+)", text).group(1))
    found = re.search(r"Run took: ([0-9.]+) secs", text)
    run_seconds = float(found.group(1)) if found else wall
    jump, particles, snapshots = pysph_jump(directory, t_end)
    return {"dx": dx, "R_over_dx": RADIUS / dx, "particles": particles, "steps": steps,
            "wall_seconds": wall, "run_seconds": run_seconds,
            "particle_steps_per_second": particles * steps / run_seconds,
            "pressure_jump": jump, "snapshots_averaged": snapshots,
            "error": abs(jump - JUMP) / JUMP, "signed_error": (jump - JUMP) / JUMP,
            "status": "completed"}


def run_tensio(tensio, out, threads, t_end, dx, model):
    directory = os.path.join(out, f"tensio_{model}_dx{dx:g}")
    os.makedirs(directory, exist_ok=True)
    scene = directory + ".toml"
    with open(scene, "w") as f:
        f.write(SCENE.format(L=L, dx=dx, rho=RHO, mu=NU * RHO, sigma=SIGMA, c0=C0,
                             kernel=MODELS[model][1], surface_tension=MODELS[model][2],
                             t_end=t_end))
    command = [tensio, "run", scene, "--out", directory, "--quiet", "--overwrite", "--threads",
               str(threads)]
    print(" ".join(command), flush=True)
    started = time.time()
    subprocess.run(command, check=False)
    wall = time.time() - started
    with open(os.path.join(directory, "summary.json")) as f:
        s = json.load(f)
    m = s["metrics"]
    jump, theory = m.get("pressure_inside_mean"), m.get("pressure_theory")
    return {"dx": dx, "R_over_dx": RADIUS / dx, "particles": s["particles"], "steps": s["steps"],
            "wall_seconds": wall, "run_seconds": s["wall_seconds"],
            "particle_steps_per_second": s["particle_steps_per_second"],
            "pressure_jump": jump, "error": m.get("laplace_pressure_error"),
            "signed_error": (jump - theory) / theory if jump is not None and theory else None,
            "status": s["status"]}


def interpolate(a, b, target):
    """log time linear in log error between levels a (above target) and b (at or below it)."""
    if a["error"] <= b["error"]:
        return b["wall_seconds"]
    s = (math.log(target) - math.log(a["error"])) / (math.log(b["error"]) - math.log(a["error"]))
    return math.exp(math.log(a["wall_seconds"]) +
                    s * (math.log(b["wall_seconds"]) - math.log(a["wall_seconds"])))


def time_to(levels, target, kept=False):
    """The wall time at which a ladder reaches an error, (seconds or None, how). The levels go
    from the coarsest dx to the finest. Reached: the first completed level at or below it.
    Kept: the first level from which every finer level completes at or below it (a finer level
    that stopped as unstable leaves it). Either is interpolated from the completed level before
    it (kept: only from the level just before, when it completed); None where no level reaches
    (keeps) it."""
    ladder = sorted(levels, key=lambda r: -r["dx"])
    good = [r["status"] == "completed" and r["error"] is not None and r["error"] <= target
            for r in ladder]
    if kept:
        first = None
        for k in range(len(ladder) - 1, -1, -1):
            if not good[k]:
                break
            first = k
    else:
        first = next((k for k, g in enumerate(good) if g), None)
    if first is None:
        return None, "not reached"
    how = "finest level only" if kept and first == len(ladder) - 1 else "interpolated"
    before = [r for r in ladder[:first] if r["status"] == "completed" and r["error"] is not None]
    if kept and first > 0 and ladder[first - 1] is not (before[-1] if before else None):
        # the level before stopped as unstable: the error is kept only from this level on
        return ladder[first]["wall_seconds"], how
    if not before:
        return ladder[first]["wall_seconds"], ("at the coarsest level" if first == 0 else
                                               "at the first completed level")
    return interpolate(before[-1], ladder[first], target), how


def crosses_zero(levels):
    signs = [r["signed_error"] > 0 for r in levels
             if r["status"] == "completed" and r.get("signed_error") is not None]
    return len(set(signs)) > 1


def level_rows(name, levels):
    rows = []
    for r in levels:
        jump = "-" if r["pressure_jump"] is None else f"{r['pressure_jump']:.3f}"
        error = "-" if r.get("signed_error") is None else f"{100 * r['signed_error']:+.2f} %"
        rows.append(f"| {name} | {r['dx']:g} | {r['R_over_dx']:.1f} | {r['particles']} | "
                    f"{r['steps']} | {r['wall_seconds']:.1f} | "
                    f"{r['particle_steps_per_second']:.3g} | {jump} | {error} | {r['status']} |")
    return rows


def seconds(t):
    return "not reached" if t is None else f"{t:.1f} s"


def report(args, ladders):
    names = list(ladders)
    lines = ["# Tensio beside PySPH: time to accuracy on the square droplet", "",
             f"Same machine, {args.threads} OpenMP threads each, one run of "
             f"`tools/pysph_compare.py` (t_end = {args.t_end}); the Laplace jump sigma / R = "
             f"{JUMP:.3f}. PySPH: Morris CSF, two-phase (the drop and the liquid around it, of "
             "equal density, in a periodic box: all its particles count), transport-velocity "
             "predictor-corrector, fixed dt, quintic spline at h = 1.3 dx. Tensio: the drop alone "
             "as a free surface, adaptive dt, implicit viscosity; "
             + "; ".join(f"`{k}` is {MODELS[k][0]}" for k in names if k in MODELS) + ".", "",
             "## Time to reach a Laplace error", "",
             "Reached: the first level at or below the error (interpolated from the level before "
             "it). Kept: the first level from which every finer level of the ladder completes at "
             "or below it; a ladder that reaches an error and leaves it again at finer levels "
             "does not converge to it. A level kept only at the finest says nothing of what a "
             "finer one would do, and the ladders do not span the same R/dx.", "",
             "| code | " + " | ".join(f"{100 * t:g} % reached | {100 * t:g} % kept" for t in TARGETS)
             + " | signed error along the ladder |",
             "|---|" + "---|---|" * len(TARGETS) + "---|"]
    times = {}
    for name in names:
        cells = []
        for target in TARGETS:
            for kept in (False, True):
                t, how = time_to(ladders[name], target, kept)
                times[(name, target, kept)] = t
                cells.append(seconds(t) + ("" if how in ("interpolated", "not reached")
                                           else f" ({how})"))
        signed = ", ".join(f"{100 * r['signed_error']:+.2f} %" if r.get("signed_error") is not None
                           else r["status"] for r in ladders[name])
        trend = " (changes sign)" if crosses_zero(ladders[name]) else ""
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {signed}{trend} |")
    lines += ["", "PySPH's time over Tensio's, each kept (above 1: Tensio keeps it sooner):", ""]
    for name in names[1:]:
        for target in TARGETS:
            p, t = times[("PySPH", target, True)], times[(name, target, True)]
            text = (f"{p / t:.2f}" if p and t else
                    "Tensio keeps it, PySPH does not on its ladder" if t else
                    "PySPH keeps it, Tensio does not on its ladder" if p else
                    "neither keeps it")
            lines.append(f"- {name}, {100 * target:g} %: {text}")
    lines += ["", "## The ladders", "",
              "| code | dx | R/dx | particles | steps | wall (s) | particle-steps/s | "
              "jump (last-quarter mean) | signed error | status |", "|---|---|---|---|---|---|---|---|---|---|"]
    for name in names:
        lines += level_rows(name, ladders[name])
    common = [(name, r) for name in names[1:] for r in ladders[name] if r["dx"] == PYSPH_DX]
    peer = [r for r in ladders["PySPH"] if r["dx"] == PYSPH_DX]
    if peer and common:
        lines += ["", f"Throughput per particle-step at PySPH's dx = {PYSPH_DX} (Tensio's over "
                  "PySPH's; PySPH evaluates its forces twice a step and simulates "
                  "the liquid around the drop too, about 11 times the drop's particles): " + ", ".join(
                      f"{name} {r['particle_steps_per_second'] / peer[0]['particle_steps_per_second']:.2f}"
                      for name, r in common) + "."]
    lines += ["", "Wall times are whole processes on a shared machine: compare them within this "
              "run, not across runs.", ""]
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tensio", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--t-end", type=float, default=0.3)
    parser.add_argument("--pysph-dx", default="0.025,0.0125,0.00625")
    parser.add_argument("--tensio-dx", default="0.0125,0.00625,0.003125")
    parser.add_argument("--models", default=",".join(MODELS))
    parser.add_argument("--report-only", action="store_true",
                        help="rewrite the report from OUT/pysph_comparison.json, running nothing")
    args = parser.parse_args()
    if args.report_only:
        with open(os.path.join(args.out, "pysph_comparison.json")) as f:
            saved = json.load(f)
        args.threads, args.t_end = saved["threads"], saved["t_end"]
        text = report(args, saved["ladders"])
        with open(os.path.join(args.out, "pysph_comparison.md"), "w") as f:
            f.write(text)
        print(text)
        return 0
    pysph_dx = [float(v) for v in args.pysph_dx.split(",")]
    tensio_dx = [float(v) for v in args.tensio_dx.split(",")]
    models = args.models.split(",")
    unknown = [m for m in models if m not in MODELS]
    if unknown:
        parser.error(f"unknown model {unknown[0]}: the models are {', '.join(MODELS)}")
    os.makedirs(args.out, exist_ok=True)
    run_pysph(os.path.join(args.out, "warmup"), args.threads, 0.01, max(pysph_dx))
    ladders = {"PySPH": [run_pysph(args.out, args.threads, args.t_end, dx) for dx in pysph_dx]}
    for model in models:
        ladders[model] = [run_tensio(args.tensio, args.out, args.threads, args.t_end, dx, model)
                          for dx in tensio_dx]
    with open(os.path.join(args.out, "pysph_comparison.json"), "w") as f:
        json.dump({"threads": args.threads, "t_end": args.t_end, "pressure_theory": JUMP,
                   "targets": TARGETS, "ladders": ladders}, f, indent=1)
    text = report(args, ladders)
    with open(os.path.join(args.out, "pysph_comparison.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
