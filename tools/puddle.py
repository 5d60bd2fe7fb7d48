#!/usr/bin/env python3
"""The puddle study (issue 18): the 2D puddle of cases/puddle.toml (a slab of 27.2 mm x 4.25 mm
on the floor under gravity, Bond number 10) at three resolutions at 90 degrees, at 60 and 120
degrees, and for 3 s at 90 degrees; its height and half width against the Young-Laplace
equilibrium of its area (src/scene/sessile_shape.hpp), and its height against the infinite
puddle's 2 l_c sin(theta / 2); the final particles are plotted over the equilibrium profiles.

The runs go to WORK/runs/<run>/ (resumable: a run whose summary.json exists is not run again),
the table to WORK/puddle.csv, the report to OUT/PUDDLE.md and the figure to OUT/puddle.png.
Usage: /usr/bin/python3 tools/puddle.py TENSIO [--work bench/results/puddle] [--out cases]
                                               [--threads 2] [--report-only]"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402
from scipy.optimize import brentq  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import study_runs  # noqa: E402
import tensio_output  # noqa: E402

CASE = "cases/puddle.toml"
SIGMA, RHO, G = 0.072, 1000.0, 9.81
L_C = math.sqrt(SIGMA / (RHO * G))
AREA = 2.72e-2 * 4.25e-3  # the slab's
SLAB_HEIGHT = 4.25e-3
HALF_WIDTH = 2.7625e-2  # the case's walls, whole multiples of every dx below
HEIGHT = 1.275e-2


def walls(dx):
    """The case's tank rounded to whole dx (the walls must be a whole number of dx apart)."""
    n = round(HALF_WIDTH / dx)
    return [f"walls.min=[{-n * dx!r}, 0.0]", f"walls.max=[{n * dx!r}, {round(HEIGHT / dx) * dx!r}]"]


# (run, prescribed angle, slab height / dx, t_end)
RUNS = ([(f"angle_90_{n}", 90, n, 1.0) for n in (5, 10, 15)] +
        [(f"angle_{a}_10", a, 10, 1.0) for a in (60, 120)] + [("angle_90_10_3s", 90, 10, 3.0)])

COLUMNS = ["run", "angle", "h_over_dx", "t_end", "status", "stop", "steps", "wall_seconds",
           "puddle_height", "puddle_height_theory", "puddle_height_error", "puddle_height_limit",
           "half_width", "half_width_theory", "half_width_error"]

# What the numbers say, written after reading them (update it when the results change).
READING = """\
- **The puddle stands too high.** At 90 degrees its height on the axis is 31, 20 and 14 % above
  the equilibrium's 3.82 mm at 5, 10 and 15 spacings across the slab: it falls with dx, at an
  order of 0.7 and then 0.9, but is far from the issue's 3 %; at 10 across, 24 % at 60 degrees
  and 12 % at 120. Its half width is 4.3, 6.4 and 6.5 % short at 90 degrees (5.5 % at 60;
  4 % wide at 120, where it is the bulge's): it does not fall with dx.
- **It does not settle there.** Over 3 s at 10 across the height stays at 4.6-4.7 mm (the
  equilibrium 3.82, the slab started at 4.25: the centre rises), the top is a dome of
  curvature about 6 /m, and from 1.6 s single particles of the first layer creep out along the
  floor (the half width, from the liquid's extent, jumps from 16.3 to 19.5 mm by 2.4 s; its
  last-quarter mean is 20.9). The edge is a wedge of about 45 degrees where the
  equilibrium at 90 degrees has a vertical side, while its curvature near the floor (about 450
  /m) is the equilibrium's there (d / l_c^2 = 520 /m): the surface force holds the edge, and what
  stops the contact line from moving out to the equilibrium is not resolved here. It is not the
  no-slip wall: the walls without their viscous term (Adami's free slip, tried and not landed)
  end as high at 1 s (4.61 mm against 4.75 mm with it, both by a sharp column of width l_c, the
  measure before the Gaussian). The wall adhesion acts within r_c = 3 dx of the
  floor, a third of the puddle's height at 10 across.
- **The start matters.** From a half disk of the same area (R0/dx = 20, the sessile drop's
  start) the puddle falls from 8.6 mm, sloshes for seconds, and stops as unstable near 0.1 s at
  60 degrees and at R0/dx = 30 (density bound, a particle of the top where the run-out's
  returning flows meet); the slab starts near the equilibrium and every run above completes.
"""


def run_dir(work, name):
    return os.path.join(work, "runs", name)


def run(tensio, work, threads, spec):
    name, angle, n, t_end = spec
    out = run_dir(work, name)
    dx = SLAB_HEIGHT / n
    sets = [f"walls.contact_angle={angle}", f"geometry.dx={dx!r}", f"run.t_end={t_end}"] + walls(dx)
    study_runs.run_scene(tensio, CASE, out, threads, sets, "puddle: " + name)


def row_of(work, spec):
    name, angle, n, t_end = spec
    r = tensio_output.Run(run_dir(work, name))
    m = r.summary.get("metrics", {})
    failure = r.summary.get("failure") or {}
    stop = ""
    if failure:
        stop = f"t = {failure.get('time', 0):.3f} s: {failure.get('reason', '')}"
    row = {"run": name, "angle": angle, "h_over_dx": n, "t_end": t_end,
           "status": r.summary["status"],
           "stop": stop, "steps": r.summary.get("steps", 0),
           "wall_seconds": r.summary.get("wall_seconds", 0)}
    for k in COLUMNS[8:]:
        v = m.get(k)
        row[k] = float("nan") if v is None else v
    return row


def write_csv(rows, path):
    study_runs.write_rows(rows, COLUMNS, path)


def read_csv(path):
    return study_runs.read_rows(path, COLUMNS)


def profile(angle, area=AREA):
    """The 2D Young-Laplace profile (x, z) of this area at this angle, as sessile_shape.hpp
    integrates it: from the apex, dpsi/ds = b + d / l_c^2, b shot to the area."""
    theta = math.radians(angle)

    def trace(b):
        def rate(_, y):
            x, d, psi, a = y
            return [math.cos(psi), math.sin(psi), b + d / L_C ** 2, 2 * x * math.sin(psi)]

        def contact(_, y):
            return y[2] - theta

        contact.terminal = True
        return solve_ivp(rate, [0, 100 * L_C], [0, 0, 0, 0], events=contact,
                         rtol=1e-10, atol=1e-14, max_step=L_C / 50)

    def excess(b):  # a profile that does not reach theta within the span encloses too much
        sol = trace(b)
        return sol.y[3, -1] - area if sol.status == 1 else area

    cap = math.sqrt(area / (theta - math.sin(theta) * math.cos(theta)))
    low = 0.5 / cap  # gravity flattens the drop: the root lies below the cap's curvature
    while excess(low) < 0:
        low *= 0.5
    b = brentq(excess, low, 1.0 / cap, xtol=1e-12 / L_C)
    sol = trace(b)
    x, d = sol.y[0], sol.y[1]
    height = d[-1]
    return np.concatenate([-x[::-1], x]), np.concatenate([height - d[::-1], height - d])


def plot(rows, work, out):
    fig, axes = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    for ax, angle, colour in zip(axes, (60, 90, 120), ("tab:blue", "tab:green", "tab:red")):
        name = f"angle_{angle}_10"
        if os.path.exists(os.path.join(run_dir(work, name), "summary.json")):
            r = tensio_output.Run(run_dir(work, name))
            files = r.snapshot_files()
            if files:
                x = r.snapshot(files[-1])["x"]
                ax.plot(x[:, 0] * 1e3, x[:, 1] * 1e3, ".", ms=3, color=colour, alpha=0.6,
                        label=f"particles at 1 s ({r.summary['status']})")
        px, pz = profile(angle)
        ax.plot(px * 1e3, pz * 1e3, "k-", lw=1.2, label="Young-Laplace equilibrium")
        ax.axhline(2 * L_C * math.sin(math.radians(angle) / 2) * 1e3, color="k", lw=0.6, ls=":",
                   label="2 l_c sin(theta / 2)")
        ax.axhline(0, color="k", lw=1)
        ax.set_aspect("equal")
        ax.set_ylim(-0.5, 6.5)
        ax.set_ylabel("y (mm)")
        ax.set_title(f"{angle} degrees", fontsize=10)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("x (mm)")
    fig.suptitle("2D puddle, Bond number 10, 10 spacings across the slab: the last snapshot over "
                 "the equilibrium of its area")
    fig.tight_layout()
    path = os.path.join(out, "puddle.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def fmt(v, digits=2):
    return "-" if isinstance(v, float) and math.isnan(v) else f"{v:.{digits}f}"


def report(rows, figure, out, threads):
    lines = [
        "# Wetting under gravity: the puddle",
        "",
        "Generated by `/usr/bin/python3 tools/puddle.py build/openmp/src/tensio` "
        f"({threads} OpenMP threads a run on a shared 2-core machine; the runs in "
        "`bench/results/puddle/runs/`, the table in `bench/results/puddle/puddle.csv`). "
        "`cases/puddle.toml`: a slab 27.2 mm long and 4.25 mm high of a liquid with sigma = "
        "0.072 N/m, rho = 1000 kg/m^3 and mu = 0.05 Pa s on the floor of a tank under g = 9.81 "
        "m/s^2, Bond number rho g R0^2 / sigma = 10 (R0 = 8.58 mm, the half disk of its area), "
        f"capillary length l_c = {L_C * 1e3:.3f} mm; method A with `walls.contact_angle` "
        "(WETTING.md), spiky3 at r_c = 3 dx, density diffusion 0.1, c0 = 6 m/s, 1 s of run "
        "(3 s for one). The reference (`case.reference = \"puddle\"`) measures the height on "
        "the liquid's vertical axis as the particles' volumes weighted by a Gaussian of width "
        "l_c / 4 of their distance to it, and the half width from the liquid's extent plus dx / 2, "
        "both as means over the last quarter of the run, against the Young-Laplace equilibrium "
        "of the drop's area at the prescribed angle (`src/scene/sessile_shape.hpp`, shot from "
        "the apex; its first integrals are unit tests) and the height against the infinite "
        "puddle's 2 l_c sin(theta / 2) (de Gennes, Brochard-Wyart & Quere 2004, ch. 2).",
        "",
        "## Reading",
        "",
        READING,
        f"![the puddles over their equilibria]({os.path.basename(figure)})",
        "",
        "## Runs",
        "",
        "| angle (deg) | slab h/dx | t_end (s) | status | height (mm) | equilibrium (mm) | error | "
        "2 l_c sin(theta/2) (mm) | half width (mm) | equilibrium (mm) | error | steps | "
        "wall (s) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        status = r["status"] + (f" ({r['stop']})" if r["stop"] else "")
        o, c = ("", "") if r["status"] == "completed" else ("(", ")")
        lines.append(
            f"| {r['angle']:.0f} | {r['h_over_dx']:.0f} | {r['t_end']:g} | {status} | "
            f"{o}{fmt(1e3 * r['puddle_height'])}{c} | {fmt(1e3 * r['puddle_height_theory'])} | "
            f"{o}{fmt(100 * r['puddle_height_error'], 1)} %{c} | "
            f"{fmt(1e3 * r['puddle_height_limit'])} | {o}{fmt(1e3 * r['half_width'])}{c} | "
            f"{fmt(1e3 * r['half_width_theory'])} | {o}{fmt(100 * r['half_width_error'], 1)} %{c} | "
            f"{r['steps']:.0f} | {r['wall_seconds']:.0f} |")
    lines += ["", "Values in parentheses: a run that stopped as unstable, its last-quarter means "
              "up to the stop.", ""]
    path = os.path.join(out, "PUDDLE.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tensio")
    parser.add_argument("--work", default="bench/results/puddle")
    parser.add_argument("--out", default="cases")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--report-only", action="store_true",
                        help="write the report from puddle.csv without running")
    args = parser.parse_args()
    csv_path = os.path.join(args.work, "puddle.csv")
    if args.report_only:
        rows = read_csv(csv_path)
    else:
        try:
            for spec in RUNS:
                run(args.tensio, args.work, args.threads, spec)
        except RuntimeError as e:
            print(f"puddle: error: {e}", file=sys.stderr)
            return 2
        rows = [row_of(args.work, spec) for spec in RUNS]
        write_csv(rows, csv_path)
    os.makedirs(args.out, exist_ok=True)
    figure = os.path.join(args.out, "puddle.png")
    if not args.report_only or os.path.isdir(os.path.join(args.work, "runs")):
        figure = plot(rows, args.work, args.out)
    path = report(rows, figure, args.out, args.threads)
    print(f"puddle: {path}, {figure}, {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
