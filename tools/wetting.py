#!/usr/bin/env python3
"""The wetting study (issue 18): the sessile drops of cases/sessile_drop.toml (2D) and
cases/sessile_drop_3d.toml (3D) at prescribed contact angles, their measured angle, cap height
and base radius against the cap of their area (volume), the 2D drop at three resolutions, and
the viscosity at which the drop first holds; the shapes are plotted over the analytic caps.

The runs go to WORK/runs/<run>/ (resumable: a run whose summary.json exists is not run again),
the table to WORK/wetting.csv, the report to OUT/WETTING.md and the figure to OUT/wetting.png.
Usage: /usr/bin/python3 tools/wetting.py TENSIO [--work bench/results/wetting] [--out cases]
                                                [--threads 2] [--report-only]"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import study_runs  # noqa: E402
import tensio_output  # noqa: E402

CASE_2D = "cases/sessile_drop.toml"
CASE_3D = "cases/sessile_drop_3d.toml"
R0 = 1.0e-3
ANGLES_2D = [30, 45, 60, 75, 90, 105, 120, 135, 150]
TARGET_ANGLE_2D, TARGET_SHAPE_2D, TARGET_ANGLE_3D = 3.0, 0.03, 5.0

# (run, scene, dimension, prescribed angle, dx, mu, what it shows, extra overrides)
RUNS = ([(f"angle_{a}", CASE_2D, 2, a, 5.0e-5, 0.01, "angle", []) for a in ANGLES_2D] +
        [(f"resolution_{a}_{n}", CASE_2D, 2, a, R0 / n, 0.01, "resolution", [])
         for a in (60, 120) for n in (10, 40)] +
        [(f"viscosity_{mu}", CASE_2D, 2, 60, 5.0e-5, mu, "viscosity", [])
         for mu in (0.001, 0.003, 0.005)] +
        [(f"angle_3d_{a}", CASE_3D, 3, a, 1.0e-4, 0.01, "angle_3d", []) for a in (60, 90, 120)] +
        # R0 / dx = 15: the tank's height cut to a whole number of dx
        [("resolution_3d_60_15", CASE_3D, 3, 60, R0 / 15, 0.01, "resolution_3d",
          ["walls.max=[2.5e-3, 2.5e-3, 2.4e-3]"])])

COLUMNS = ["run", "what", "dimension", "angle", "R0_over_dx", "mu", "status", "stop", "steps",
           "wall_seconds", "contact_angle", "contact_angle_error", "cap_height_error",
           "base_radius_error", "speed_end"]

# What the numbers say, written after reading them (update it when the results change).
READING = """\
- **Moderate angles hold the targets.** At R0/dx = 20 the measured angle is within 3 degrees of
  the prescribed one from 45 to 120 degrees (errors +2.9, +1.4, +2.4, +1.3, +0.3, -2.2); the
  height and base are within 3 % at 60, 75, 90 and 105 degrees, and just outside at 45 (3.6 %,
  3.3 %) and at 120 (base 3.5 %).
- **Strong wetting and dewetting miss them.** At 30 degrees the film ends 3.6 degrees steep (its
  base 5 % short); at 135 and 150 degrees the drop does not dewet far enough: -3.6 and -18.7
  degrees, the base 8 % and 57 % too wide. The walls count as liquid in the colour and the
  detection (so that the floor under the drop is not flagged as surface); in the thin gas wedge
  under an overhanging drop the particles next to the contact line then see wall and liquid all
  round, are not surface, and the contact line stops short of the small base of a strongly
  dewetting cap.
- **Resolution.** At 60 degrees the error falls from +4.2 degrees at R0/dx = 10 to +1.4 at 20;
  at 120 degrees it is -1.7 and -2.2. At R0/dx = 40 both stop as unstable within 7 ms, a surface
  particle near the contact line thrown off (density bound): the 60 degree drop had reached 59
  degrees by then. This is method A's fine-resolution instability of the free surface (issue 14),
  here at the contact line; no stabiliser is on (the shifting does not see walls).
- **3D.** The hemisphere at R0/dx = 10 ends at 91.6 degrees for 90 and 65.7 for 60 (5.7 degrees
  steep: the 5 degree target is missed), and 63.0 at R0/dx = 15; at 120 degrees it stops at 34 ms,
  a particle thrown off the cap leaving the domain.
- **Viscosity.** At water's viscosity (mu = 0.001) the 60 degree drop stops as unstable at 13.9
  ms (density bound, a particle of the first layer at the contact line); it first holds at
  mu = 0.003 (61.5 degrees) and holds at 0.005 (62.6). With less viscosity the contact line
  spreads faster and less damped, and a first-layer particle there leaves the density bound.
"""


def run_dir(work, name):
    return os.path.join(work, "runs", name)


def run(tensio, work, threads, spec):
    name, scene, dim, angle, dx, mu, _, extra = spec
    out = run_dir(work, name)
    sets = [f"walls.contact_angle={angle}", f"geometry.dx={dx!r}", f"fluid.mu={mu}"] + extra
    study_runs.run_scene(tensio, scene, out, threads, sets, "wetting: " + name)


def row_of(work, spec):
    name, _, dim, angle, dx, mu, what, _ = spec
    r = tensio_output.Run(run_dir(work, name))
    m = r.summary.get("metrics", {})
    failure = r.summary.get("failure") or {}
    stop = ""
    if failure:
        stop = f"t = {failure.get('time', 0) * 1e3:.2f} ms: {failure.get('reason', '')}"
    return {"run": name, "what": what, "dimension": dim, "angle": angle,
            "R0_over_dx": round(R0 / dx), "mu": mu, "status": r.summary["status"], "stop": stop,
            "steps": r.summary.get("steps", 0), "wall_seconds": r.summary.get("wall_seconds", 0),
            "contact_angle": m.get("contact_angle", float("nan")),
            "contact_angle_error": m.get("contact_angle_error", float("nan")),
            "cap_height_error": m.get("cap_height_error", float("nan")),
            "base_radius_error": m.get("base_radius_error", float("nan")),
            "speed_end": m.get("speed_end", float("nan"))}


def write_csv(rows, path):
    study_runs.write_rows(rows, COLUMNS, path)


def read_csv(path):
    return study_runs.read_rows(path, COLUMNS)


def cap(angle, area):
    """The 2D cap of this area at this angle: its circle's centre height and radius."""
    t = math.radians(angle)
    radius = math.sqrt(area / (t - math.sin(t) * math.cos(t)))
    return -radius * math.cos(t), radius


def last_surface(work, name):
    r = tensio_output.Run(run_dir(work, name))
    files = r.snapshot_files()
    if not files:
        return None
    s = r.snapshot(files[-1])
    return s["x"], s.get("surface", np.zeros(len(s["x"]), dtype=int))


def plot(rows, work, out):
    fig, (ax_angle, ax_shape) = plt.subplots(1, 2, figsize=(12, 5))
    for what, marker, label in (("angle", "o", "2D, R0/dx = 20"), ("angle_3d", "s", "3D, R0/dx = 10")):
        sel = [r for r in rows if r["what"] == what]
        done = [r for r in sel if r["status"] == "completed"]
        ax_angle.plot([r["angle"] for r in done], [r["contact_angle"] for r in done], marker,
                      label=label)
        failed = [r for r in sel if r["status"] != "completed"]
        if failed:
            ax_angle.plot([r["angle"] for r in failed], [25.0] * len(failed), "x",
                          color="red", label=label + ": stopped as unstable (drawn at 25)")
    ax_angle.plot([0, 180], [0, 180], "k-", lw=0.8, label="prescribed")
    ax_angle.fill_between([0, 180], [-3, 177], [3, 183], color="0.9", label="+- 3 deg")
    ax_angle.set_xlim(20, 160)
    ax_angle.set_ylim(20, 160)
    ax_angle.set_xlabel("prescribed contact angle (deg)")
    ax_angle.set_ylabel("measured contact angle (deg)")
    ax_angle.legend(fontsize=8)
    ax_angle.set_title("Sessile drop: measured against prescribed angle")
    area = 0.5 * math.pi * R0 * R0
    colours = plt.cm.viridis(np.linspace(0, 0.9, 5))
    for colour, a in zip(colours, (30, 60, 90, 120, 150)):
        shape = last_surface(work, f"angle_{a}")
        if shape is None:
            continue
        x, surface = shape
        ax_shape.plot(x[:, 0] * 1e3, x[:, 1] * 1e3, ".", ms=1.5, color=colour, alpha=0.35)
        s = surface.astype(bool)
        ax_shape.plot(x[s, 0] * 1e3, x[s, 1] * 1e3, ".", ms=3, color=colour)
        zc, radius = cap(a, area)
        phi = np.linspace(0, 2 * math.pi, 400)
        cx, cy = radius * np.cos(phi), zc + radius * np.sin(phi)
        keep = cy >= 0
        ax_shape.plot(cx[keep] * 1e3, cy[keep] * 1e3, "-", color=colour, lw=1.2,
                      label=f"{a} deg")
    ax_shape.axhline(0, color="k", lw=1)
    ax_shape.set_aspect("equal")
    ax_shape.set_xlabel("x (mm)")
    ax_shape.set_ylabel("y (mm)")
    ax_shape.legend(fontsize=8, title="cap of the area (lines),\nparticles at 50 ms")
    ax_shape.set_title("2D shapes at the end over the analytic caps")
    fig.tight_layout()
    path = os.path.join(out, "wetting.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def fmt(v, digits=2):
    return "-" if isinstance(v, float) and math.isnan(v) else f"{v:.{digits}f}"


def table(rows, title):
    lines = [f"### {title}", "",
             "| angle (deg) | R0/dx | mu (Pa s) | status | measured (deg) | error (deg) | height | "
             "base | steps | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        status = r["status"] + (f" ({r['stop']})" if r["stop"] else "")
        # a run that stopped: its means up to the stop, in parentheses (not an equilibrium)
        o, c = ("", "") if r["status"] == "completed" else ("(", ")")
        lines.append(
            f"| {r['angle']:.0f} | {r['R0_over_dx']:.0f} | {r['mu']:g} | {status} | "
            f"{o}{fmt(r['contact_angle'])}{c} | {o}{fmt(r['contact_angle_error'])}{c} | "
            f"{o}{fmt(100 * r['cap_height_error'], 1)} %{c} | "
            f"{o}{fmt(100 * r['base_radius_error'], 1)} %{c} | "
            f"{r['steps']:.0f} | {r['wall_seconds']:.0f} |")
    if any(r["status"] != "completed" for r in rows):
        lines += ["", "Values in parentheses: a run that stopped as unstable, its last-quarter "
                  "means up to the stop."]
    return lines + [""]


def verdict(rows):
    angle = [r for r in rows if r["what"] == "angle"]
    inside = [r for r in angle if r["status"] == "completed" and
              abs(r["contact_angle_error"]) <= TARGET_ANGLE_2D and
              r["cap_height_error"] <= TARGET_SHAPE_2D and r["base_radius_error"] <= TARGET_SHAPE_2D]
    three = [r for r in rows if r["what"] == "angle_3d"]
    inside_3d = [r for r in three if r["status"] == "completed" and
                 abs(r["contact_angle_error"]) <= TARGET_ANGLE_3D]
    names = ", ".join("%.0f" % r["angle"] for r in inside)
    names_3d = ", ".join("%.0f" % r["angle"] for r in inside_3d)
    return (f"- 2D, R0/dx = 20: {len(inside)} of {len(angle)} angles within 3 degrees with the "
            f"height and base within 3 % ({names}).\n"
            f"- 3D, R0/dx = 10: {len(inside_3d)} of {len(three)} angles within 5 degrees "
            f"({names_3d}).\n")


def report(rows, figure, out, threads):
    lines = [
        "# Wetting: the sessile drop at a prescribed contact angle",
        "",
        "Generated by `/usr/bin/python3 tools/wetting.py build/openmp/src/tensio` "
        f"({threads} OpenMP threads a run, on a shared 2-core machine where other builds ran "
        "beside some runs: read the wall times as rough; the runs in "
        "`bench/results/wetting/runs/`, the table in `bench/results/wetting/wetting.csv`). The model is `walls.contact_angle` "
        "(`kernels/wetting.hpp`): near a wall the band's outward normals turn to "
        "n_w cos(theta) + t_w sin(theta) (Brackbill et al. 1992, as Breinlinger et al. 2013 use it "
        "in SPH), blended over the support, and the wall takes the wall-normal part of the surface "
        "force (Young's balance). The reference (`case.reference = \"sessile_drop\"`) fits a "
        "circle (sphere) to the surface particles more than dx above the floor and compares its "
        "angle, height and base with the cap of the drop's area (volume) at the prescribed angle; "
        "the metrics are means over the last quarter of the 50 ms (13 capillary times) run. "
        "Method A, spiky3 at r_c = 3 dx, mu = 0.01 Pa s, sigma = 0.072 N/m, c0 = 5 m/s; "
        "a half disk (hemisphere) of R0 = 1 mm starts on the floor.",
        "",
        "Targets (issue 18): 2D at R0/dx of about 20, 30 to 150 degrees, the angle within 3 "
        "degrees and the height and base within 3 %; 3D within 5 degrees.",
        "",
        verdict(rows),
        "## Reading",
        "",
        READING,
        f"![measured against prescribed angle, and the shapes]({os.path.basename(figure)})",
        "",
        "## Runs",
        "",
    ]
    for what, title in (("angle", "2D, R0/dx = 20: every angle"),
                        ("resolution", "2D: the resolution (with the R0/dx = 20 runs above)"),
                        ("viscosity", "2D, 60 degrees: lower viscosities"),
                        ("angle_3d", "3D, R0/dx = 10"),
                        ("resolution_3d", "3D: a finer resolution")):
        sel = [r for r in rows if r["what"] == what]
        if what == "resolution":
            sel = sorted(sel + [r for r in rows if r["what"] == "angle" and r["angle"] in (60, 120)],
                         key=lambda r: (r["angle"], r["R0_over_dx"]))
        lines += table(sel, title)
    lines += ["The puddle under gravity is `cases/PUDDLE.md` (tools/puddle.py). Not done here: "
              "the css force with a contact angle (refused), contact-angle hysteresis and moving "
              "walls.", ""]
    path = os.path.join(out, "WETTING.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tensio")
    parser.add_argument("--work", default="bench/results/wetting")
    parser.add_argument("--out", default="cases")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--report-only", action="store_true",
                        help="write the report from wetting.csv without running")
    args = parser.parse_args()
    csv_path = os.path.join(args.work, "wetting.csv")
    if args.report_only:
        rows = read_csv(csv_path)
    else:
        try:
            for spec in RUNS:
                run(args.tensio, args.work, args.threads, spec)
        except RuntimeError as e:
            print(f"wetting: error: {e}", file=sys.stderr)
            return 2
        rows = [row_of(args.work, spec) for spec in RUNS]
        write_csv(rows, csv_path)
    os.makedirs(args.out, exist_ok=True)
    figure = os.path.join(args.out, "wetting.png")
    # the figure reads the runs' snapshots: a report-only pass without them keeps the one there
    if not args.report_only or os.path.isdir(os.path.join(args.work, "runs")):
        figure = plot(rows, args.work, args.out)
    path = report(rows, figure, args.out, args.threads)
    print(f"wetting: {path}, {figure}, {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
