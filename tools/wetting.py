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
          ["walls.max=[2.5e-3, 2.5e-3, 2.4e-3]"]),
         ("resolution_3d_60_20", CASE_3D, 3, 60, R0 / 20, 0.01, "resolution_3d", [])])

COLUMNS = ["run", "what", "dimension", "angle", "R0_over_dx", "mu", "status", "stop", "steps",
           "wall_seconds", "contact_angle", "contact_angle_error", "cap_height_error",
           "base_radius_error", "detached", "speed_end"]

# What the numbers say, written after reading them (update it when the results change).
READING = """\
- **The shifting now sees the walls, and is on.** The Fickian shifting summed its concentration
  gradient over the liquid only, so at a wall the one-sided sum pushed the first layer into the
  wall (a 60 degree drop with shifting stopped at 2.8 ms, a particle below the floor). The wall
  particles now count in it with their volume m_w / rho_w, as they count in the colour and the
  detection: on a wetted floor the first layer's shift normal to the wall is 4e-8 dx where it was
  2e-3 dx (`WallShifting.TheFirstLayerOnTheFloorIsNotShiftedIntoIt`). With it on, every 2D run
  below completes but the 30 degree film, where before the fine and the water runs stopped.
- **Moderate angles hold the targets.** At R0/dx = 20 the angle is within 3 degrees from 45 to
  120 degrees (+2.5, +0.7, +1.6, +1.3, +0.1, -2.9); the height and base are within 3 % at 60,
  75, 90 and 105 degrees, outside at 45 (height 4.2 %) and at 120 (base 4.6 %).
- **Resolution.** At 60 degrees the error falls from +6.0 degrees at R0/dx = 10 to +0.65 at 20
  and -0.45 at 40 (height 0.04 %, base 1.0 %); the 40 run stopped as unstable at 6.7 ms before
  the shifting saw the walls. At 120 degrees it is -8.5, -2.85 and -2.9: the coarse level is
  worse than without shifting (-1.7), and the finer two do not converge further.
- **Dewetting.** A drop above 90 degrees ends with its base too wide: -2.9, -5.6 and -14.4
  degrees at 120, 135 and 150 (bases 4.6, 12 and 45 % wide). The shifting makes it worse at 120
  and 135 (-2.2 and -3.6 without it) and better at 150 (-18.7): its tangential part moves the
  surface particles at the contact line along the surface, and so the contact line along the
  wall. Tried and not kept, each measured on the same runs:
  - no shifting of a surface particle with a wall in its support: 120 degrees -0.41 at R0/dx =
    20 (-2.8 at 10), but at 40 and at water's viscosity the drop stops as unstable (1.4 and 18 ms,
    a first-layer particle at the contact line);
  - counting a wall particle as liquid in the colour and the detection only where liquid lies on
    its column, so that a particle over the gas wedge of a dewetting drop is surface: 120, 135
    and 150 degrees end at -2.9, -6.2 and -15.7, no better. The wedge's detection is not what
    holds the contact line.
- **Strong wetting.** The 30 degree film stops as unstable at 13 ms (the density bound, a
  surface particle of the thin film), 12 particles thrown off its tip by then; without shifting
  it completes at +3.6 degrees.
- **3D.** The hemisphere at 60 degrees ends +5.8, +3.6 and +2.3 degrees steep at R0/dx = 10, 15
  and 20 (order 1.3; the 5 degree target holds from 15), at 90 degrees +2.1 at R0/dx = 10; at 120
  it now completes (it stopped at 34 ms without shifting) but ends 11 degrees flat, its base 15 %
  wide: the dewetting error of 2D, at a coarser resolution.
- **Viscosity.** At water's viscosity (mu = 0.001) the 60 degree drop completes (it stopped at
  13.9 ms without shifting) at +3.1 degrees; at 0.003 +3.0, at 0.005 +4.5, against +0.65 at
  0.01. The less viscous drops overshoot (to 41 degrees at mu = 0.001, at 5 ms) and rock about a
  steeper angle than the equilibrium's: still from 57 to 66 degrees in the last quarter at
  0.001, and run to 100 ms the mean is +3.8. The contact line recedes less far than it advanced,
  a hysteresis of the discrete contact line that the targets do not allow for.
- **Detached particles.** The fit takes the drop only (the largest body of particles within
  1.5 dx of each other); the particles thrown off the contact line are counted (`detached`).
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
            "detached": m.get("detached_particles_end", float("nan")),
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
    ax_shape.legend(fontsize=8, title="cap of the area (lines),\nparticles at the last snapshot")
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
             "base | detached | steps | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        status = r["status"] + (f" ({r['stop']})" if r["stop"] else "")
        # a run that stopped: its means up to the stop, in parentheses (not an equilibrium)
        o, c = ("", "") if r["status"] == "completed" else ("(", ")")
        lines.append(
            f"| {r['angle']:.0f} | {r['R0_over_dx']:.0f} | {r['mu']:g} | {status} | "
            f"{o}{fmt(r['contact_angle'])}{c} | {o}{fmt(r['contact_angle_error'])}{c} | "
            f"{o}{fmt(100 * r['cap_height_error'], 1)} %{c} | "
            f"{o}{fmt(100 * r['base_radius_error'], 1)} %{c} | {fmt(r['detached'], 0)} | "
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
    finer_3d = [r for r in rows if r["what"] == "resolution_3d"]
    names = ", ".join("%.0f" % r["angle"] for r in inside)
    names_3d = ", ".join("%.0f" % r["angle"] for r in inside_3d)
    levels_3d = ", ".join(
        "%+.2f at R0/dx = %.0f (%s)" % (r["contact_angle_error"], r["R0_over_dx"],
                                         "within" if r["status"] == "completed" and
                                         abs(r["contact_angle_error"]) <= TARGET_ANGLE_3D
                                         else "outside")
        for r in sorted(finer_3d, key=lambda r: r["R0_over_dx"]))
    return (f"- 2D, R0/dx = 20: {len(inside)} of {len(angle)} angles within 3 degrees with the "
            f"height and base within 3 % ({names}).\n"
            f"- 3D, R0/dx = 10: {len(inside_3d)} of {len(three)} angles within 5 degrees "
            f"({names_3d}); at 60 degrees, finer: {levels_3d}.\n")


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
        "circle (sphere) to the surface particles of the drop more than dx above the floor (the "
        "drop: the largest body of particles linked within 1.5 dx; the particles off it are the "
        "table's `detached`, counted at the end) and compares its "
        "angle, height and base with the cap of the drop's area (volume) at the prescribed angle; "
        "the metrics are means over the last quarter of the 50 ms (13 capillary times) run. "
        "Method A, spiky3 at r_c = 3 dx, Fickian shifting (the wall particles counted in its "
        "concentration gradient), mu = 0.01 Pa s, sigma = 0.072 N/m, c0 = 5 m/s; "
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
                        ("resolution_3d", "3D, 60 degrees: the resolution (with R0/dx = 10)")):
        sel = [r for r in rows if r["what"] == what]
        if what == "resolution":
            sel = sorted(sel + [r for r in rows if r["what"] == "angle" and r["angle"] in (60, 120)],
                         key=lambda r: (r["angle"], r["R0_over_dx"]))
        if what == "resolution_3d":
            sel = sorted(sel + [r for r in rows if r["what"] == "angle_3d" and r["angle"] == 60],
                         key=lambda r: r["R0_over_dx"])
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
