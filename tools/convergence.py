#!/usr/bin/env python3
"""The convergence study: the drops of bench/convergence/ (in 2D static, square, rounded square,
small oscillating; in 3D the static and the oscillating sphere) at three or four resolutions each, their errors against the analytic references, the observed orders
with their fits, the issue's targets, and cases/CONVERGENCE.md.

Each case is a sweep of tools/sweep.py (resumable: runs whose summary exists are not run
again), kept in WORK/<case>/ with its sweep.csv, summary.md and plots; the report and the
figure go to OUT (cases/ in the repository).
Usage: /usr/bin/python3 tools/convergence.py TENSIO [--work bench/results/convergence]
                                                   [--out cases] [--report-only]"""
import argparse
import csv
import math
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sweep  # noqa: E402

# (case, sweep file, radius R of the drop at rest,
#  {error column: (name, target at R/dx >= 34 (2D; None in 3D, where the issue sets none),
#                  {method: bound of the CI's second level}})
# The CI runs the two coarsest levels (--levels 2 --check) and checks the methods with bounds;
# a bound is the second level's error measured in cases/CONVERGENCE.md with room for the
# scatter of another machine's thread count and compiler. Method A has none on the square
# drop: it stops as unstable on its coarsest level (R/dx = 7) and its finest, nor A_consistent (R/dx
# = 7), nor css (the surface skin wrinkles and sprays at every level), nor balanced (unstable at
# every level, with either viscous form), nor balanced_interface and balanced_fit (unstable at
# R/dx = 7, 28 and 56).
STUDY = [
    ("static_drop", "bench/convergence/static_drop.toml", 1.7e-3,
     # second level measured: A 6.3 %, A_unit45 10.8 %, A_consistent 4.05 %, css 3.32 %,
     # balanced 6.34 %, balanced_interface 4.07 %, balanced_fit 3.5e-5 % (at rest: its curvature
     # of the rings is exact, bench/convergence/FINDINGS.md)
     {"error": ("Laplace pressure error", 0.005,
                {"A": 0.075, "A_unit45": 0.13, "A_consistent": 0.05, "css": 0.045,
                 "balanced": 0.075, "balanced_interface": 0.05, "balanced_fit": 1e-5})}),
    ("square_droplet", "bench/convergence/square_droplet.toml", 5e-3 / math.sqrt(math.pi),
     # second level measured: A_unit45 24.6 %; A_consistent stops as unstable at R/dx = 7
     {"error": ("Laplace pressure error", 0.005, {"A_unit45": 0.29})}),
    ("oscillating_small", "bench/convergence/oscillating_small.toml", 1.7e-3,
     # second level measured: period A 1.4 %, A_unit45 4.5 %; decay rate A 71 % high (the
     # numerical dissipation at R/dx = 17 is 1.7 times the physical). A_unit45's decay rate is
     # 14 % and then 62 % low on the two coarsest levels: it does not fall there, so it has no
     # bound (cases/CONVERGENCE.md reports it)
     # A_consistent: period 2.46 %, decay rate 81.5 % high (82.1 % on the coarsest)
     # A_central: period 1.62 %, decay rate 79.2 % high (87 % on the coarsest)
     # A_central_c2: period 2.23 %; decay rate 25 % and then 92 % high on the two coarsest
     # levels, so no bound on it
     # balanced: period 2.17 %, decay rate 38.6 % low (64.7 % on the coarsest: the Laplacian
     # viscous form's missing half, no longer offset by the scheme's own dissipation)
     # balanced_central: period 2.28 %, decay rate 8.8 % low (46.7 % on the coarsest)
     # balanced_interface: period 0.37 % (1.20 % on the coarsest), decay rate 16.3 % low (64.9 %
     # on the coarsest); balanced_fit: period 4.10 % (9.72 %), decay rate 18.1 % low (60.3 %)
     # (balanced's periods were 1.24 and 1.35 % short before the equation of state took its
     # background pressure, which removed the 1 % the Laplace pressure's compression added to
     # every level: cases/CONVERGENCE.md, bench/convergence/FINDINGS.md)
     {"error_period_error": ("period error", 0.005,
                             {"A": 0.025, "A_unit45": 0.06, "A_consistent": 0.03,
                              "A_central": 0.025, "A_central_c2": 0.03, "balanced": 0.03,
                              "balanced_central": 0.03, "balanced_interface": 0.01,
                              "balanced_fit": 0.055}),
      "error_decay_rate_error": ("decay rate error", 0.10,
                                 {"A": 0.85, "A_consistent": 0.85, "A_central": 0.85,
                                  "balanced": 0.5, "balanced_central": 0.12,
                                  "balanced_interface": 0.22, "balanced_fit": 0.24}),
      # against the viscous normal mode (src/fits/normal_mode.hpp), measured on the methods rerun
      # since it exists: balanced_interface's second level period 0.31 %, decay rate 12.6 % low
      # (1.14 % and 63.3 % on the coarsest); balanced_central's 2.34 % and 4.7 % low (6.17 % and
      # 44.3 %), whose decay rate has no bound: it crosses the theory at R/dx = 68 (9.4 % high)
      # balanced_fit's second level: period 4.04 %, decay rate 14.5 % low (9.65 % and 58.5 % on
      # the coarsest)
      "error_period_error_normal_mode": ("period error (normal mode)", 0.005,
                                         {"balanced_interface": 0.01, "balanced_fit": 0.055}),
      "error_decay_rate_error_normal_mode": ("decay rate error (normal mode)", 0.10,
                                             {"balanced_interface": 0.17, "balanced_fit": 0.19})}),
    ("rounded_square", "bench/convergence/rounded_square.toml",
     math.sqrt((6.25e-6 + 12.5e-6 + math.pi * 1.5625e-6) / math.pi),
     # second level measured: A 11.0 %, A_consistent 5.4 %, balanced_central 9.65 %,
     # balanced_interface 4.14 % (12.6 % on the coarsest), balanced_fit 0.418 % (2.78 %); css
     # stops as unstable, and balanced on the coarsest level (116 ms). A_consistent has no bound: its
     # coarsest level (R/dx = 6.9) completes in 8 of 25 runs with run.cfl between 0.23 and 0.27
     # with the cells' order of the neighbours and in 3 of 25 with the ids' order, so whether it
     # completes is a draw (bench/convergence/FINDINGS.md)
     {"error": ("Laplace pressure error", 0.005,
                {"A": 0.13, "balanced_central": 0.12, "balanced_interface": 0.055,
                 "balanced_fit": 0.006})}),
    ("static_sphere", "bench/convergence/static_sphere.toml", 1.7e-3,
     {"error": ("Laplace pressure error", None, {})}),
    ("oscillating_sphere", "bench/convergence/oscillating_sphere.toml", 1.7e-3,
     {"error_period_error": ("period error", None, {}),
      "error_decay_rate_error": ("decay rate error", None, {}),
      "error_period_error_normal_mode": ("period error (normal mode)", None, {}),
      "error_decay_rate_error_normal_mode": ("decay rate error (normal mode)", None, {})}),
]
TARGET_RESOLUTION = 34  # the targets hold at R/dx at least this (2D)


def run_case(tensio, spec, work, levels):
    """Runs (or resumes) the case's sweep, on its `levels` coarsest resolutions where given,
    writes the sweep's own summary and plots in `work`, and returns its rows."""
    sweep_spec, methods, grids = sweep.load_sweep(spec)
    if levels:
        grids = [dict(g, **{"geometry.dx": sorted(g["geometry.dx"], reverse=True)[:levels]})
                 for g in grids]
    _, _, _, rows = sweep.run_grids(spec, sweep_spec, methods, grids, work, tensio, 0)
    title = sweep_spec.get("description", sweep_spec["case"])
    time_plot, front = sweep.plot_error_time(sweep_spec, rows, work, title)
    fits = sweep.convergence(sweep_spec, rows, grids)
    dx_plot = sweep.plot_convergence(sweep_spec, fits, grids, work, title)
    sweep.write_summary(spec, sweep_spec, grids, rows, work, front, fits, [time_plot, dx_plot])
    return rows


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def order_fit(levels):
    """Least-squares slope of log(error) against log(dx) over (dx, error) pairs, or None."""
    good = [(dx, e) for dx, e in levels if e is not None and e > 0]
    if len(good) < 2:
        return None
    dx, e = np.array(good).T
    return float(np.polyfit(np.log(dx), np.log(e), 1)[0])


def error_of(row, column):
    value = row.get(column, "")
    return float(value) if row["status"] == "completed" and value != "" else None


def planned_dx(spec):
    _, _, grids = sweep.load_sweep(spec)
    return sorted({float(dx) for g in grids for dx in g.get("geometry.dx", [])}, reverse=True)


def by_method(rows):
    """The rows of each method, in the sweep file's order of first appearance."""
    methods = {}
    for r in rows:
        methods.setdefault(r["method"], []).append(r)
    return methods


def case_table(case, radius, columns, rows, planned):
    head = "| method | R/dx | dx (m) | status | particles | steps | " + \
        " | ".join(c[0] for c in columns.values()) + " | wall (s) |"
    lines = [head, "|---" * (7 + len(columns)) + "|"]
    missing = []
    for method, of_method in by_method(rows).items():
        of_method = sorted(of_method, key=lambda r: -float(r["geometry.dx"]))
        missing += [f"{method} at R/dx = {radius / dx:.3g} (dx = {dx:g})" for dx in planned
                    if all(abs(float(r["geometry.dx"]) - dx) > 1e-5 * dx for r in of_method)]
        for r in of_method:
            dx = float(r["geometry.dx"])
            status = (r["status"] if r["status"] == "completed"
                      else f"**{r['status']}** ({r['reason']})")
            errors = " | ".join("-" if error_of(r, c) is None else f"{100 * error_of(r, c):.3g} %"
                                for c in columns)
            lines.append(f"| {method} | {radius / dx:.3g} | {dx:g} | {status} | {r['particles']} "
                         f"| {r['steps']} | {errors} | {float(r['wall_seconds']):.1f} |")
    if missing:
        lines += ["", "Not run yet: " + ", ".join(missing) +
                  " (the sweep resumes where it stopped)."]
    return lines


def assess(case, radius, columns, rows, planned):
    """Per method and error column: order over every level, order over the two finest, and
    the target."""
    out = []
    for method, of_method in by_method(rows).items():
        for column, (name, target, ci_bounds) in columns.items():
            levels = sorted(((float(r["geometry.dx"]), error_of(r, column)) for r in of_method),
                            reverse=True)
            completed = [r for r in of_method if r["status"] == "completed"]
            if column.endswith("_normal_mode") and completed and \
                    all(r.get(column, "") == "" for r in completed):
                continue  # rows from before the normal mode's columns: not measured, not failed
            fine = [e for dx, e in levels if radius / dx >= TARGET_RESOLUTION - 1e-9]
            reached = (target is not None and bool(fine) and
                       all(e is not None and e <= target for e in fine))
            worst = max((e for e in fine if e is not None), default=None)
            out.append({"case": case, "method": method, "name": name,
                        "ci_bound": ci_bounds.get(method), "order": order_fit(levels),
                        "order_fine": order_fit(levels[-2:]), "target": target,
                        "reached": reached, "worst_fine": worst,
                        "completed": all(e is not None for _, e in levels),
                        "run": f"{len(levels)} of {len(planned)}", "levels": levels})
    return out


def plot(results, radii, out):
    """One panel per case: |error| against R/dx, one colour per method, dotted for the decay
    rate, with the slopes of order 1 and 2 and the targets' resolution."""
    cases = list(dict.fromkeys(a["case"] for a in results))
    methods = list(dict.fromkeys(a["method"] for a in results))
    columns = 3
    rows = (len(cases) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(13, 3.8 * rows), layout="constrained",
                             squeeze=False)
    for ax, case in zip(axes.flat, cases):
        for a in (a for a in results if a["case"] == case):
            pts = [(radii[case] / dx, e) for dx, e in a["levels"] if e is not None and e > 0]
            if not pts:
                continue
            x, y = np.array(pts).T
            order = "-" if a["order"] is None else f"{a['order']:.2f}"
            ax.loglog(x, y, marker="o", ms=4, linestyle=":" if "decay" in a["name"] else "-",
                      color=plt.cm.tab10(methods.index(a["method"]) % 10),
                      label=f"{a['method']}: {a['name']} ({order})")
        ref = np.array([6.0, 70.0])
        ax.loglog(ref, 0.2 * (ref / 6.0) ** -1, "k:", lw=0.8, label="order 1")
        ax.loglog(ref, 0.2 * (ref / 6.0) ** -2, "k--", lw=0.8, label="order 2")
        ax.axvline(TARGET_RESOLUTION, color="grey", lw=0.8)
        ax.set_title(case, fontsize=10)
        ax.set_xlabel("R / dx")
        ax.set_ylabel("|error|")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(cases):]:
        ax.axis("off")
    fig.suptitle("Error against resolution (the observed order over every level in brackets; "
                 "the grey line: R/dx = 34, where the 2D targets hold)", fontsize=10)
    path = os.path.join(out, "convergence.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def fmt_order(v):
    return "-" if v is None else f"{v:.2f}"


def report(tables, results, plot_path, work, out, tensio_threads):
    lines = [
        "# Convergence of the drops in 2D and of the static and oscillating spheres in 3D (method A, variants "
        "of it, css and balanced)", "",
        "Generated by `/usr/bin/python3 tools/convergence.py build/openmp/src/tensio` (the runs "
        f"are resumable sweeps in `{work}/`, one folder per case with its `sweep.csv`, "
        "`summary.md` and plots; `--report-only` rewrites this file from them). Measured on "
        f"{sweep.machine()}, {tensio_threads} OpenMP threads a run, {time.strftime('%Y-%m-%d')}. "
        "Wall times are of whole runs on a shared machine: ratios, not benchmarks.", "",
        "Up to ten models run on each case (A_unit45 not on the rounded square and the spheres; "
        "the tables below list the levels run), with no kernel, coefficient or stabiliser "
        "changed between cases or levels. `A` is the paper's: spiky3 at r_c = 3 dx, corrected "
        "colour-gradient normals, Sirotkin curvature and the gradient delta with lambda 3 on "
        "the transition band. `A_unit45` is the same model at r_c = 4.5 dx with lambda computed "
        "so that the delta integrates to one across a flat free surface "
        "(`surface_tension.normalise_delta = true`, lambda 2.85; the paper's lambda 3 is "
        "calibrated for r_c = 3 dx, where the same rule gives 3.15). `A_consistent` is A at the "
        "paper's r_c = 3 dx with the four inconsistencies the reading below measures removed: "
        "`surface_tension.curvature = \"sirotkin_band\"` (eq. 18 with the band's own correction "
        "matrix), `surface_tension.curvature_at = \"interface\"` (the curvature moved along the "
        "normal to the surface), `surface_tension.normalise_delta = true` (lambda 3.15) and "
        "`kernel.normalise_gradient = true` (spiky3's gradient scaled by 1.0386, exact for a "
        "linear field on the lattice). `css` (`surface_tension.method = \"css\"`) is the "
        "momentum-conserving continuum surface stress: A's detection, corrected normals and "
        "gradient delta on the surface particles, tau = sigma delta (I - nhat nhat) summed in "
        "pairs like the pressure, with Monaghan's artificial stress (eps 0.3) and lambda set so "
        "that a flat surface pulls with sigma; it has no curvature stage. `A_central`, on the "
        "oscillating drop only, is A with `viscosity.form = \"central\"`: the viscous term in "
        "Monaghan's central form, which dissipates 2 eta e:e at a free surface where eq. 2's "
        "Laplacian form dissipates half of it (README.md, \"The models\"); `A_central_c2` is "
        "A_central at twice the rule's c0 (`fluid.c0 = 4.12`, the same at every level). "
        "`balanced` (`surface_tension.method = \"balanced\"`) keeps A's detection, normals, "
        "Sirotkin curvature and band and replaces the delta and the CSF force by the free "
        "surface's pressure condition p = sigma kappa written in the momentum equation's own "
        "pressure operator, (sigma kappa_i - p_ref) sum_j (V_i^2 + V_j^2) grad W_ij on the band, "
        "with the curvature averaged over the band and the reference pressure p_ref (the Laplace "
        "pressure of the liquid's volume) taken out of the pressure term and made the equation "
        "of state's background pressure (a drop at rest is at rho0): a uniform Laplace "
        "pressure balances it at every particle, and the pressure term's zeroth-order error no "
        "longer scales with the Laplace pressure; `balanced_central`, on the oscillating and "
        "square drops, is balanced with the central viscous form. `balanced_interface` is "
        "balanced_central with the surface particles' curvature (not the band's), moved to the "
        "interface along the normal, and the kernel gradient normalised; `balanced_fit` is "
        "balanced_interface with the interface's curvature fitted over the surface particles "
        "(`surface_tension.curvature = \"surface_fit\"`) in place of eq. 18 (both on every 2D "
        "case and the oscillating sphere, balanced_interface on the static sphere too). "
        "The round drops start on the "
        "concentric lattice at their Laplace "
        "pressure (`geometry.lattice = \"concentric\"`, `geometry.initial_pressure = "
        "\"laplace\"`), the 3D static and oscillating spheres on the concentric shells likewise, the square drop on the "
        "Cartesian lattice at p = 0, as the paper's sharp square and as `rounded_square` "
        "(`geometry.corner_radius = 1.25e-3`, L / 4: the same start at every resolution, where "
        "the sharp corner's curvature grows as 1 / dx). The errors are against the analytic references of "
        "`src/references/` (Laplace pressure (d - 1) sigma / R; the period and the decay rate of the "
        "linear theory of the mode-2 oscillation, 2D and 3D, by the damped-cosine fit: Rayleigh's "
        "omega0 and Lamb's decay rate, and in the columns marked (normal mode) the viscous "
        "normal mode, exact in linear theory, which only the runs since it exists report). The "
        "order is "
        "the least-squares slope of log |error| against log dx over every completed level "
        "(`all`) and between the two finest (`finest pair`).", "",
        f"![error against resolution]({os.path.basename(plot_path)})", "",
        "## Targets and orders", "",
        f"The issue's targets, at R/dx >= {TARGET_RESOLUTION} in 2D: the Laplace and period errors "
        "at most 0.5 %, the decay rate within 10 % of theory, every error falling at an observed "
        "order of at least 1 (in 3D only the order). The last column says whether this study "
        "reaches each.", "",
        "| case | method | error | levels run | every one completed | order (all) | "
        f"order (finest pair) | worst at R/dx >= {TARGET_RESOLUTION} | target | reached |",
        "|---|---|---|---|---|---|---|---|---|---|"]
    for a in results:
        worst = "-" if a["worst_fine"] is None else f"{100 * a['worst_fine']:.3g} %"
        target = "none (3D)" if a["target"] is None else f"{100 * a['target']:g} %"
        reached = "-" if a["target"] is None else ("yes" if a["reached"] else "**no**")
        lines.append(f"| {a['case']} | {a['method']} | {a['name']} | {a['run']} | "
                     f"{'yes' if a['completed'] else '**no**'} | "
                     f"{fmt_order(a['order'])} | {fmt_order(a['order_fine'])} | {worst} | "
                     f"{target} | {reached} |")
    findings = os.path.join(os.path.dirname(HERE), "bench", "convergence", "FINDINGS.md")
    if os.path.exists(findings):
        with open(findings) as f:
            lines += ["", f.read().rstrip()]
    for case, lines_of_case in tables:
        lines += ["", f"## {case}", "", f"Sweep file `bench/convergence/{case}.toml`; raw rows "
                  f"in `{work}/{case}/sweep.csv`.", ""] + lines_of_case
    path = os.path.join(out, "CONVERGENCE.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def check(results):
    """The CI's assertions on the levels run: every run completed, and each error fell from the
    coarsest level to the finest and stays under the case's bound there."""
    failures = []
    for a in results:
        if a["ci_bound"] is None:
            print(f"{a['case']} {a['method']} {a['name']}: not checked (no bound in STUDY)")
            continue
        errors = [e for _, e in a["levels"]]
        if not a["completed"]:
            failures.append(f"{a['case']} {a['method']}: a level did not complete")
            continue
        coarse, fine = errors[0], errors[-1]
        verdict = "ok"
        if not fine < coarse:
            verdict = "FAILED: does not fall"
        elif fine > a["ci_bound"]:
            verdict = f"FAILED: over {100 * a['ci_bound']:g} %"
        print(f"{a['case']} {a['method']} {a['name']}: {100 * coarse:.3g} % -> {100 * fine:.3g} % "
              f"(bound {100 * a['ci_bound']:g} %): {verdict}")
        if verdict != "ok":
            failures.append(f"{a['case']} {a['method']} {a['name']}: {verdict}")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tensio")
    parser.add_argument("--work", default="bench/results/convergence")
    parser.add_argument("--out", default="cases")
    parser.add_argument("--report-only", action="store_true",
                        help="write the report from the sweeps' results without running")
    parser.add_argument("--levels", type=int, default=0,
                        help="run only the coarsest N resolutions of each case")
    parser.add_argument("--cases", nargs="+", metavar="CASE",
                        help="run (and with --check, check) only these cases of STUDY; the report "
                        "needs every case")
    parser.add_argument("--check", action="store_true",
                        help="assert completion and falling errors (CI), write no report")
    args = parser.parse_args()
    tables, results, radii, threads = [], [], {}, set()
    try:
        for case, spec, radius, columns in STUDY:
            work = os.path.join(args.work, case)
            csv_path = os.path.join(work, "sweep.csv")
            if args.check and not any(c[2] for c in columns.values()):
                continue
            if args.cases and case not in args.cases:
                continue
            if args.report_only:
                if not os.path.exists(csv_path):
                    raise sweep.SweepError(f"{csv_path} does not exist: run without "
                                           "--report-only")
                rows = read_rows(csv_path)
            else:
                rows = run_case(args.tensio, spec, work, args.levels)
            threads |= {str(r["threads"]) for r in rows}
            radii[case] = radius
            planned = planned_dx(spec)[:args.levels] if args.levels else planned_dx(spec)
            tables.append((case, case_table(case, radius, columns, rows, planned)))
            results += assess(case, radius, columns, rows, planned)
    except sweep.SweepError as e:
        print(f"convergence: error: {e}", file=sys.stderr)
        return 2
    if args.cases and not args.check:
        return 0
    if args.check:
        failures = check(results)
        for f in failures:
            print(f"convergence: {f}", file=sys.stderr)
        return 1 if failures else 0
    os.makedirs(args.out, exist_ok=True)
    figure = plot(results, radii, args.out)
    path = report(tables, results, figure, args.work, args.out, ", ".join(sorted(threads)))
    print(f"convergence: {path}, {figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
