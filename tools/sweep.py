#!/usr/bin/env python3
"""Error against run time: runs a grid of variants of one case (methods x resolution x support x
kernel ...), records each run's error, wall time, particle-steps per second and per-stage seconds
in DIR/sweep.csv, and draws error against wall time (with the Pareto front) and error against dx
(with the fitted convergence order). DIR/summary.md names the cheapest run that reaches each
target error.

A sweep resumes: runs already in sweep.csv (or whose summary.json exists) are not run again.

Usage: /usr/bin/python3 tools/sweep.py SWEEP.toml --out DIR [--tensio build/openmp/src/tensio]
                                       [--threads N]

SWEEP.toml (paths relative to the repository root, where the command runs):

    [sweep]
    case = "cases/static_drop.toml"
    threads = 1                                # OpenMP threads of every run
    set = ["run.t_end=0.04"]                   # overrides common to every run
    error = "laplace_pressure_error"           # metric (a dotted path in metrics), |value| is the error
    series = []                                # optional: error = "a.{series}.b", one line per series
    targets = [0.01, 0.02, 0.05]

    [methods]                                  # named override sets; a grid picks among them
    A = ["surface_tension.method=A"]

    [[grid]]                                   # the runs are the union of the grids' products
    methods = ["A"]
    "geometry.dx" = [4e-4, 2e-4, 1e-4]
    "kernel.support_over_dx" = [3.0]
"""
import argparse
import csv
import itertools
import json
import math
import os
import platform
import subprocess
import sys
import time
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FIXED_COLUMNS = ["id", "method", "status", "reason", "particles", "steps", "wall_seconds",
                 "particle_steps_per_second", "backend", "threads"]


class SweepError(Exception):
    pass


def load_sweep(path):
    try:
        with open(path, "rb") as f:
            spec = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise SweepError(f"{path}: {e}")
    known = {"sweep", "methods", "grid"}
    for key in spec:
        if key not in known:
            raise SweepError(f"{path}: unknown table '{key}' (known: {', '.join(sorted(known))})")
    sweep = spec.get("sweep")
    if not isinstance(sweep, dict) or "case" not in sweep or "error" not in sweep:
        raise SweepError(f"{path}: [sweep] needs 'case' and 'error'")
    allowed = {"case", "threads", "set", "error", "series", "targets", "description"}
    for key in sweep:
        if key not in allowed:
            raise SweepError(f"{path}: sweep.{key} is not a key (known: {', '.join(sorted(allowed))})")
    methods = spec.get("methods", {"-": []})
    grids = spec.get("grid")
    if not grids:
        raise SweepError(f"{path}: at least one [[grid]] is needed")
    for g in grids:
        for name in g.get("methods", list(methods)):
            if name not in methods:
                raise SweepError(f"{path}: grid method '{name}' is not in [methods]")
        for key, values in g.items():
            if key != "methods" and (not isinstance(values, list) or not values):
                raise SweepError(f"{path}: grid key '{key}' needs a non-empty list of values")
    return sweep, methods, grids


def value_text(v):
    return f"{v:g}" if isinstance(v, float) else str(v)


def expand(methods, grids):
    """Every run as (id, method, {key: value}), in grid order, without duplicates."""
    runs, seen = [], set()
    for g in grids:
        axes = {k: v for k, v in g.items() if k != "methods"}
        keys = list(axes)
        for method in g.get("methods", list(methods)):
            for values in itertools.product(*(axes[k] for k in keys)):
                point = dict(zip(keys, values))
                tag = "_".join(f"{k.split('.')[-1]}={value_text(v)}" for k, v in point.items())
                run_id = "_".join(x for x in [method if method != "-" else "", tag] if x)
                if run_id not in seen:
                    seen.add(run_id)
                    runs.append((run_id, method, point))
    return runs


def metric(metrics, path):
    value = metrics
    for part in path.split("."):
        if not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    return value if isinstance(value, (int, float)) else None


def error_names(sweep):
    series = sweep.get("series", [])
    if not series:
        return {"error": sweep["error"]}
    return {f"error_{s}": sweep["error"].replace("{series}", s) for s in series}


def row_from_summary(run_id, method, point, summary, sweep):
    row = {"id": run_id, "method": method, "status": summary["status"],
           "reason": summary.get("failure", {}).get("reason", ""),
           "particles": summary["particles"], "steps": summary.get("steps", 0),
           "wall_seconds": summary["wall_seconds"],
           "particle_steps_per_second": summary.get("particle_steps_per_second", 0.0),
           "backend": summary["backend"], "threads": summary["threads"]}
    row.update({k: value_text(v) for k, v in point.items()})
    for column, path in error_names(sweep).items():
        v = metric(summary["metrics"], path) if summary["status"] == "completed" else None
        row[column] = "" if v is None else abs(v)
    for stage, seconds in summary.get("stage_seconds", {}).items():
        row[f"stage_{stage}_s"] = seconds
    return row


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def write_rows(path, rows):
    columns = list(FIXED_COLUMNS)
    for r in rows:
        columns += [k for k in r if k not in columns]
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, restval="")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def run_sweep(spec_path, out, tensio, threads):
    sweep, methods, grids = load_sweep(spec_path)
    return run_grids(spec_path, sweep, methods, grids, out, tensio, threads)


def run_grids(spec_path, sweep, methods, grids, out, tensio, threads):
    runs = expand(methods, grids)
    threads = threads or sweep.get("threads", 1)
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    csv_path = os.path.join(out, "sweep.csv")
    rows = {r["id"]: r for r in read_rows(csv_path)}
    todo = [r for r in runs if r[0] not in rows]
    print(f"sweep {spec_path}: {len(runs)} runs, {len(runs) - len(todo)} already done, "
          f"{len(todo)} to run ({threads} threads)", flush=True)
    started = time.time()
    for k, (run_id, method, point) in enumerate(todo, start=1):
        directory = os.path.join(out, "runs", run_id)
        summary_path = os.path.join(directory, "summary.json")
        if not os.path.exists(summary_path):
            # a directory without a summary holds a run that was cut short: it runs again
            # the stage seconds of sweep.csv: every stage fenced and timed
            command = [tensio, "run", sweep["case"], "--out", directory, "--quiet", "--overwrite",
                       "--threads", str(threads), "--set", "run.stage_timing=true"]
            for o in sweep.get("set", []) + methods[method] + \
                    [f"{key}={value_text(v)}" for key, v in point.items()]:
                command += ["--set", o]
            result = subprocess.run(command, capture_output=True, text=True)
            if not os.path.exists(summary_path):
                raise SweepError(f"{run_id}: tensio wrote no summary (exit {result.returncode}):\n"
                                 f"{result.stderr.strip()}")
        with open(summary_path) as f:
            summary = json.load(f)
        rows[run_id] = row_from_summary(run_id, method, point, summary, sweep)
        write_rows(csv_path, [rows[r[0]] for r in runs if r[0] in rows])
        elapsed = time.time() - started
        errors = " ".join(f"{c}={float(rows[run_id][c]):.3g}" if rows[run_id][c] != "" else f"{c}=-"
                          for c in error_names(sweep))
        print(f"  [{k}/{len(todo)}] {run_id}: {summary['status']}, {errors}, "
              f"{summary['wall_seconds']:.1f} s; elapsed {elapsed:.0f} s, "
              f"ETA {elapsed / k * (len(todo) - k):.0f} s", flush=True)
    return sweep, methods, grids, [rows[r[0]] for r in runs if r[0] in rows]


def lines_of(sweep, rows):
    """(label, error column, rows) for each plotted line: a method, a series, or both."""
    columns = list(error_names(sweep))
    method_names = sorted({r["method"] for r in rows})
    lines = []
    for m in method_names:
        for c in columns:
            label = " ".join(x for x in [m if m != "-" else "", c[6:] if c != "error" else ""] if x)
            lines.append((label or "run", c, [r for r in rows if r["method"] == m]))
    return lines


def pareto(points):
    """The runs no other run beats in both time and error, in order of time."""
    front, best = [], math.inf
    for t, e, run_id in sorted(points):
        if e < best:
            front.append((t, e, run_id))
            best = e
    return front


def finite_error(row, column):
    return row.get(column, "") not in ("", None) and float(row[column]) > 0


def plot_error_time(sweep, rows, out, title):
    fig, ax = plt.subplots(figsize=(7.5, 5), layout="constrained")
    markers = itertools.cycle("os^vDP*X<>")
    everything = []
    for label, column, line_rows in lines_of(sweep, rows):
        good = [r for r in line_rows if finite_error(r, column)]
        marker = next(markers)
        if good:
            t = [float(r["wall_seconds"]) for r in good]
            e = [float(r[column]) for r in good]
            ax.loglog(t, e, marker, ls="none", label=label, alpha=0.8)
            everything += [(ti, ei, f"{label}: {r['id']}") for ti, ei, r in zip(t, e, good)]
        bad = [r for r in line_rows if r["status"] != "completed"]
        if bad:
            ax.plot([float(r["wall_seconds"]) for r in bad], [1.0] * len(bad), "x", color="red",
                    ms=7, ls="none")
    front = pareto(everything)
    if front:
        ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="k", lw=1.2,
                label="Pareto front")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel(f"error ({sweep['error']})")
    ax.set_title(f"{title}: error against run time (red x at 1: unstable)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    path = os.path.join(out, "error_vs_time.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path, front


def convergence(sweep, rows, grids):
    """Least-squares slope of log(error) against log(dx), per line and per value of the other
    axes, on the completed runs (at least two resolutions)."""
    axes = sorted({k for g in grids for k in g if k not in ("methods", "geometry.dx")})
    fits = []
    for label, column, line_rows in lines_of(sweep, rows):
        groups = {}
        for r in line_rows:
            if "geometry.dx" in r and finite_error(r, column):
                groups.setdefault(tuple(r.get(a, "") for a in axes), []).append(r)
        for others, group in groups.items():
            dx = np.array([float(r["geometry.dx"]) for r in group])
            if len(set(dx)) < 2:
                continue
            e = np.array([float(r[column]) for r in group])
            order = np.polyfit(np.log(dx), np.log(e), 1)[0]
            fits.append((label, column, dict(zip(axes, others)), order, dx, e))
    return fits


def plot_convergence(sweep, fits, grids, out, title):
    """The fits at the first value of every other axis (the sweep's baseline); the summary's
    table has them all."""
    baseline = {}
    for g in grids:
        if len(g.get("geometry.dx", [])) > 1:
            for k, v in g.items():
                if k not in ("methods", "geometry.dx"):
                    baseline.setdefault(k, value_text(v[0]))
    shown = [f for f in fits if all(v in ("", baseline.get(k)) for k, v in f[2].items())]
    if not shown:
        return None
    fig, ax = plt.subplots(figsize=(7.5, 5), layout="constrained")
    for label, _, others, order, dx, e in shown:
        idx = np.argsort(dx)
        ax.loglog(dx[idx], e[idx], "o-", label=f"{label}: order {order:.2f}")
    ax.set_xlabel("dx (m)")
    ax.set_ylabel(f"error ({sweep['error']})")
    ax.set_title(f"{title}: error against dx at the baseline " +
                 ", ".join(f"{k.split('.')[-1]}={v}" for k, v in baseline.items()), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    path = os.path.join(out, "error_vs_dx.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} logical cores"


def write_summary(spec_path, sweep, grids, rows, out, front, fits, plots):
    title = sweep.get("description", sweep["case"])
    first = rows[0] if rows else {}
    lines = [f"# Sweep: {title}", "",
             f"Sweep file `{spec_path}`, case `{sweep['case']}`, {len(rows)} runs. Measured on "
             f"{machine()}; Kokkos backend {first.get('backend', '-')}, "
             f"{first.get('threads', '-')} threads per run, {time.strftime('%Y-%m-%d')}. "
             f"Error: `{sweep['error']}` (absolute value). Wall times are of whole runs on a "
             "shared machine: read them as ratios.", ""]
    lines += [f"![error against run time]({os.path.basename(plots[0])})", ""]
    if plots[1]:
        lines += [f"![error against dx]({os.path.basename(plots[1])})", ""]
    lines += ["## Cheapest run reaching each error", "",
              "A single run under a target can be a cancellation of errors: trust it where the "
              "finer runs of the same line stay under it too (see the convergence table).", "",
              "| target | run | error | wall (s) |", "|---|---|---|---|"]
    candidates = []
    for label, column, line_rows in lines_of(sweep, rows):
        candidates += [(float(r["wall_seconds"]), float(r[column]), f"{label}: `{r['id']}`")
                       for r in line_rows if finite_error(r, column)]
    for target in sweep.get("targets", [0.01, 0.02, 0.05]):
        ok = sorted(c for c in candidates if c[1] <= target)
        if ok:
            lines.append(f"| {100 * target:g} % | {ok[0][2]} | {ok[0][1]:.3g} | {ok[0][0]:.3g} |")
        else:
            lines.append(f"| {100 * target:g} % | none reaches it | - | - |")
    lines += ["", "## Pareto front (no run is both faster and more accurate)", "",
              "| wall (s) | error | run |", "|---|---|---|"]
    lines += [f"| {t:.3g} | {e:.3g} | {name} |" for t, e, name in front]
    if fits:
        lines += ["", "## Convergence order (slope of log error against log dx)", "",
                  "| line | other axes | dx levels | order |", "|---|---|---|---|"]
        for label, _, others, order, dx, _ in fits:
            other = ", ".join(f"{k}={v}" for k, v in others.items() if v) or "-"
            lines.append(f"| {label} | {other} | {len(set(dx))} | {order:.2f} |")
    axis_keys = [k for k in rows[0] if "." in k] if rows else []
    error_columns = list(error_names(sweep))
    lines += ["", "## Every run", "",
              "| run | status | " + " | ".join(axis_keys) + " | particles | steps | " +
              " | ".join(error_columns) + " | wall (s) | particle-steps/s |",
              "|---" * (6 + len(axis_keys) + len(error_columns)) + "|"]
    for r in rows:
        status = r["status"] if r["status"] == "completed" else f"**{r['status']}** ({r['reason']})"
        errs = " | ".join(f"{float(r[c]):.3g}" if r.get(c, "") != "" else "-" for c in error_columns)
        lines.append(f"| `{r['id']}` | {status} | " + " | ".join(r.get(k, "") for k in axis_keys) +
                     f" | {r['particles']} | {r['steps']} | {errs} | {float(r['wall_seconds']):.2f}"
                     f" | {float(r['particle_steps_per_second']):.3g} |")
    path = os.path.join(out, "summary.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep")
    parser.add_argument("--out", required=True)
    parser.add_argument("--tensio", default="build/openmp/src/tensio")
    parser.add_argument("--threads", type=int, default=0, help="override sweep.threads")
    args = parser.parse_args()
    try:
        sweep, methods, grids, rows = run_sweep(args.sweep, args.out, args.tensio, args.threads)
    except SweepError as e:
        print(f"tensio sweep: error: {e}", file=sys.stderr)
        return 2
    title = sweep.get("description", sweep["case"])
    time_plot, front = plot_error_time(sweep, rows, args.out, title)
    fits = convergence(sweep, rows, grids)
    dx_plot = plot_convergence(sweep, fits, grids, args.out, title)
    summary = write_summary(args.sweep, sweep, grids, rows, args.out, front, fits,
                            [time_plot, dx_plot])
    print(f"sweep: {os.path.join(args.out, 'sweep.csv')}, {summary}, {time_plot}"
          + (f", {dx_plot}" if dx_plot else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
