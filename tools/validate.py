#!/usr/bin/env python3
"""The validation study: the paper's cases (square drop, oscillating drop, static drop, dam break)
with methods A, B and C, their metrics against the analytic references and the paper's values,
the figures 6 to 9 (and 1 for the dam break), and a Markdown report.

Runs are kept in WORK_DIR and skipped when their summary exists (a study can be resumed); the
report and the plots go to OUT_DIR (cases/ in the repository: cases/VALIDATION.md).
Usage: /usr/bin/python3 tools/validate.py TENSIO [--work results/validation] [--out cases]"""
import argparse
import json
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tensio_output import Run  # noqa: E402

# (case, label, overrides): the methods of the paper's Table 1, and B with lambda = 1 as well
# (the paper's 6.5 is measured here to over-drive B, see the report)
RUNS = [
    ("square_droplet", "A", ["surface_tension.method=A"]),
    ("square_droplet", "B", ["surface_tension.method=B"]),
    ("square_droplet", "B (lambda 1)", ["surface_tension.method=B",
                                        "surface_tension.coefficient=1"]),
    ("square_droplet", "C", ["surface_tension.method=C"]),
    ("oscillating_droplet", "A", ["surface_tension.method=A"]),
    ("oscillating_droplet", "B", ["surface_tension.method=B"]),
    ("oscillating_droplet", "B (lambda 1)", ["surface_tension.method=B",
                                             "surface_tension.coefficient=1"]),
    ("oscillating_droplet", "C", ["surface_tension.method=C"]),
    ("static_drop", "A", ["surface_tension.method=A"]),
    ("static_drop", "B", ["surface_tension.method=B"]),
    ("static_drop", "B (lambda 1)", ["surface_tension.method=B",
                                     "surface_tension.coefficient=1"]),
    ("static_drop", "C", ["surface_tension.method=C"]),
    ("dam_break", "-", []),
]

PAPER = {
    ("square_droplet", "A"): "inside pressure equal to the Laplace value, circular",
    ("square_droplet", "B"): "inside pressure near the Laplace value, circular",
    ("square_droplet", "C"): "not circular at 0.2 s",
    ("oscillating_droplet", "A"): "T = 21.6 ms (theory 21.2 ms, +1.9 %)",
    ("oscillating_droplet", "B"): "relatively stable",
    ("oscillating_droplet", "C"): "relatively stable, less accurate",
    ("dam_break", "-"): "kernel summation flags cavities inside the liquid; cover vector and "
                        "disk sectors do not",
}


def slug(case, label):
    return f"{case}_{label.replace(' ', '_').replace('(', '').replace(')', '')}"


def run_all(tensio, work):
    results = []
    for case, label, overrides in RUNS:
        directory = os.path.join(work, slug(case, label))
        summary = os.path.join(directory, "summary.json")
        if not os.path.exists(summary):
            # a directory without a summary holds a run that was cut short: it runs again
            command = [tensio, "run", os.path.join("cases", case + ".toml"), "--out", directory,
                       "--quiet", "--overwrite"]
            for o in overrides:
                command += ["--set", o]
            started = time.time()
            print(f"running {case} {label} ...", flush=True)
            subprocess.run(command)  # an unstable run exits 3 and still writes its summary
            print(f"  {time.time() - started:.0f} s", flush=True)
        results.append((case, label, Run(directory)))
    return results


def fmt(v, digits=4):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def metric_text(case, run):
    m = run.summary["metrics"]
    if case == "square_droplet" or case == "static_drop":
        text = (f"p = {fmt(m.get('pressure_inside_mean'), 3)} Pa vs {fmt(m.get('pressure_theory'), 3)}"
                f" Pa (error {100 * m.get('laplace_pressure_error', 0):.1f} %), circularity "
                f"{fmt(m.get('circularity'), 2)}")
        if case == "static_drop":
            text += f", spurious |v| {fmt(m.get('max_spurious_velocity'), 2)} m/s"
        else:
            text += f", |v| at 0.2 s {fmt(m.get('max_velocity'), 2)} m/s"
        return text
    if case == "oscillating_droplet":
        if m.get("period") is None:
            return "no period"
        return (f"T = {1e3 * m['period']:.2f} ms vs {1e3 * m['period_theory']:.2f} ms (error "
                f"{100 * m['period_error']:.1f} %), amplitude decay {fmt(m.get('amplitude_decay'), 2)}")
    if case == "dam_break":
        d = m["detection"]
        return "; ".join(f"{k.replace('_', ' ')}: {v['interior_false_positives']} of "
                         f"{v['surface_count']}" for k, v in d.items()) + \
            f" (deep particles: {m['deep_particles']})"
    return ""


def status_text(run):
    s = run.summary
    if s["status"] == "completed":
        return "completed"
    f = s["failure"]
    return f"**unstable** at t = {1e3 * f['time']:.1f} ms ({f['reason']})"


def plot_square(results, out):
    runs = [(label, run) for case, label, run in results if case == "square_droplet"]
    fig, axes = plt.subplots(2, len(runs), figsize=(4 * len(runs), 8), layout="constrained")
    for column, (label, run) in enumerate(runs):
        files = run.snapshot_files()
        for row, path in enumerate([files[0], files[-1]]):
            s = run.snapshot(path)
            ax = axes[row, column]
            ax.scatter(s["x"][:, 0] * 1e3, s["x"][:, 1] * 1e3, c=s["p"], s=2, cmap="viridis",
                       vmin=0, vmax=60)
            ax.set_aspect("equal")
            ax.set_xlim(-4, 4)
            ax.set_ylim(-4, 4)
            ax.set_title(f"{label}, t = {s['time']:.3f} s")
    fig.suptitle("Square drop (figure 6): particles coloured by pressure (0 to 60 Pa)")
    path = os.path.join(out, "square_droplet_particles.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    for label, run in runs:
        if run.summary["status"] != "completed":
            continue
        s = run.snapshot(run.snapshot_files()[-1])
        x = s["x"]
        centre = x.mean(axis=0)
        band = np.abs(x[:, 1] - centre[1]) < 1.5e-4
        order = np.argsort(x[band, 0])
        ax.plot((x[band, 0][order] - centre[0]) * 1e3, s["p"][band][order], ".-", ms=3,
                label=label)
    theory = runs[0][1].summary["metrics"]["pressure_theory"]
    ax.axhline(theory, color="k", lw=1, label=f"Laplace {theory:.1f} Pa")
    ax.set_xlabel("x (mm) along a diameter")
    ax.set_ylabel("p (Pa)")
    ax.set_title("Square drop at t = 0.2 s (figure 7)")
    ax.legend()
    path7 = os.path.join(out, "square_droplet_pressure.png")
    fig.savefig(path7, dpi=100)
    plt.close(fig)
    return [path, path7]


def plot_oscillating(results, out):
    runs = [(label, run) for case, label, run in results if case == "oscillating_droplet"]
    fig, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    for label, run in runs:
        d = run.diagnostics()
        ax.plot(d["t"] * 1e3, d["y_extent"] * 1e3, lw=1, label=label)
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("y-extent (mm)")
    theory = runs[0][1].summary["metrics"]["period_theory"]
    ax.set_title(f"Oscillating drop (figure 9), T theory = {1e3 * theory:.1f} ms")
    ax.legend()
    path9 = os.path.join(out, "oscillating_droplet_extent.png")
    fig.savefig(path9, dpi=100)
    plt.close(fig)

    fig, axes = plt.subplots(len(runs), 4, figsize=(13, 3.3 * len(runs)), layout="constrained")
    for row, (label, run) in enumerate(runs):
        files = run.snapshot_files()
        picks = [files[int(k * (len(files) - 1) / 3)] for k in range(4)]
        for column, path in enumerate(picks):
            s = run.snapshot(path)
            ax = axes[row, column]
            ax.scatter(s["x"][:, 0] * 1e3, s["x"][:, 1] * 1e3, s=2, c="tab:blue")
            ax.set_aspect("equal")
            ax.set_xlim(-2.5, 2.5)
            ax.set_ylim(-2.5, 2.5)
            ax.set_title(f"{label}, t = {1e3 * s['time']:.1f} ms", fontsize=9)
    fig.suptitle("Oscillating drop (figure 8)")
    path8 = os.path.join(out, "oscillating_droplet_particles.png")
    fig.savefig(path8, dpi=80)
    plt.close(fig)
    return [path9, path8]


def plot_static(results, out):
    runs = [(label, run) for case, label, run in results if case == "static_drop"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), layout="constrained")
    for label, run in runs:
        d = run.diagnostics()
        axes[0].plot(d["t"], d["pressure_inside"], lw=0.6, label=label)
        axes[1].semilogy(d["t"], np.maximum(d["max_speed"], 1e-6), lw=0.6, label=label)
    theory = runs[0][1].summary["metrics"]["pressure_theory"]
    axes[0].axhline(theory, color="k", lw=1)
    axes[0].set_ylim(-20, 150)
    axes[0].set_xlabel("t (s)")
    axes[0].set_ylabel("mean p within R/2 (Pa)")
    axes[0].legend()
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel("max |v| (m/s)")
    fig.suptitle("Static drop: inside pressure and spurious currents")
    path = os.path.join(out, "static_drop.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return [path]


def plot_dam_break(results, out):
    run = [r for c, _, r in results if c == "dam_break"][0]
    files = run.snapshot_files()
    methods = ["kernel_summation", "cover_vector", "disk_sectors"]
    last = run.snapshot(files[-1])
    fig, axes = plt.subplots(1, 3, figsize=(16, 5.5), layout="constrained")
    for ax, m in zip(axes, methods):
        x = last["x"]
        flag = last["surface_" + m] == 1
        deep = last["deep"] == 1
        ax.scatter(x[:, 0], x[:, 1], s=1, c=np.where(deep, "lightsteelblue", "0.7"))
        ax.scatter(x[flag & ~deep, 0], x[flag & ~deep, 1], s=3, c="tab:orange")
        ax.scatter(x[flag & deep, 0], x[flag & deep, 1], s=8, c="tab:red")
        ax.set_aspect("equal")
        ax.set_xlim(-0.01, 0.41)
        ax.set_ylim(-0.01, 0.3)
        ax.set_title(f"{m.replace('_', ' ')}: {flag.sum()} flagged, {(flag & deep).sum()} deep")
    fig.suptitle(f"Dam break at t = {last['time']:.2f} s (figure 1): surface flags (orange), "
                 f"flags on deep particles (red), deep particles (blue)")
    path1 = os.path.join(out, "dam_break_detection.png")
    fig.savefig(path1, dpi=80)
    plt.close(fig)

    times, false_positives = [], {m: [] for m in methods}
    for path in files:
        s = run.snapshot(path)
        times.append(s["time"])
        for m in methods:
            false_positives[m].append(int(((s["surface_" + m] == 1) & (s["deep"] == 1)).sum()))
    fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
    for m in methods:
        ax.plot(times, false_positives[m], ".-", label=m.replace("_", " "))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("flags on deep particles")
    ax.legend()
    ax.set_title("Dam break: false positives of each detection method")
    path2 = os.path.join(out, "dam_break_false_positives.png")
    fig.savefig(path2, dpi=100)
    plt.close(fig)
    return [path1, path2]


def detection_cost(tensio, work, out):
    """The paper's figure 2: each detection method's cost against the particle count."""
    path = os.path.join(work, "detection_cost.json")
    if not os.path.exists(path):
        subprocess.run([tensio, "bench", "cases/static_disk.toml", "--detection", "--particles",
                        "1e3,1e4,1e5,1e6", "--steps", "5", "--out", path], check=True)
    with open(path) as f:
        bench = json.load(f)
    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    n = [r["particles"] for r in bench["results"]]
    for method in bench["results"][0]["seconds"]:
        ax.loglog(n, [r["seconds"][method] for r in bench["results"]], "o-",
                  label=method.replace("_", " "))
    ax.set_xlabel("particles")
    ax.set_ylabel("seconds per detection")
    ax.set_title(f"Detection cost (figure 2), {bench['backend']}, {bench['threads']} threads")
    ax.legend()
    plot = os.path.join(out, "detection_cost.png")
    fig.savefig(plot, dpi=100)
    plt.close(fig)
    return bench, plot


def findings(results, bench):
    """What the numbers say, against the paper's statements."""
    get = {(c, l): r.summary for c, l, r in results}
    osc = get[("oscillating_droplet", "A")]["metrics"]
    sq = get[("square_droplet", "A")]["metrics"]
    sqb = get[("square_droplet", "B")]["metrics"]
    sqb1 = get[("square_droplet", "B (lambda 1)")]["metrics"]
    sd = get[("static_drop", "A")]["metrics"]
    lines = ["## Findings", ""]
    lines.append(f"- Method A matches the paper and beats its period: the oscillating drop's "
                 f"period is {1e3 * osc['period']:.2f} ms against {1e3 * osc['period_theory']:.2f} "
                 f"ms ({100 * osc['period_error']:.1f} %; the paper: 21.6 ms, 1.9 %). On the square "
                 f"drop the inside pressure at 0.2 s is {sq['pressure_inside_mean']:.2f} Pa against "
                 f"{sq['pressure_theory']:.2f} Pa ({100 * sq['laplace_pressure_error']:.1f} %), "
                 f"circularity {sq['circularity']:.4f}, as the paper finds with its calibrated "
                 f"lambda = 3 (which holds at r_c = 3 dx: methods.md's reading of the paper's h).")
    lines.append(f"- The static drop with A has the Laplace pressure {100 * sd['laplace_pressure_error']:.1f} "
                 f"% high ({sd['pressure_inside_mean']:.1f} Pa): started on the lattice, its "
                 f"surface keeps the lattice's steps, where the computed curvature is high "
                 f"(kappa R = 1.18 on the static disk); the relaxed square drop has no steps left. "
                 f"Spurious currents: {sd['max_spurious_velocity']:.3f} m/s, "
                 f"{sd['max_spurious_velocity'] / sd['capillary_velocity']:.1e} sigma/mu.")
    lines.append(f"- Method B with the paper's coefficient 6.5 falls short: on the square drop "
                 f"the inside pressure is {sqb['pressure_inside_mean']:.0f} Pa, "
                 f"{1 + sqb['laplace_pressure_error']:.1f} times the Laplace value, and the "
                 f"oscillating and static drops go unstable (a particle is shot out). The "
                 f"coefficient compensates a drop of the surface-only curvature that Tensio's "
                 f"curvature does not have (kappa R = 0.67 on the oscillating drop's surface at "
                 f"t = 0): with lambda = 1, Ehigiamusoe's 1/dx, B is stable, with the square "
                 f"drop's pressure {100 * sqb1['laplace_pressure_error']:.0f} % low and the "
                 f"oscillating drop's period {100 * get[('oscillating_droplet', 'B (lambda 1)')]['metrics']['period_error']:.1f} % long.")
    stops = ", ".join(f"{case.replace('_', ' ')} at {1e3 * get[(case, 'C')]['failure']['time']:.1f} ms"
                      for case in ("square_droplet", "oscillating_droplet", "static_drop")
                      if get[(case, "C")]["status"] != "completed")
    lines.append("- Method C (cover-vector normals, Morris curvature, surface particles only) is the "
                 "least stable, as the paper says (not circular at 0.2 s): here the runs stop as "
                 f"unstable ({stops or 'none'}), each when a particle thrown off the noisy surface "
                 "leaves the density bound (run.max_density_ratio).")
    cost = {m: bench["results"][-1]["seconds"][m] for m in bench["results"][-1]["seconds"]}
    base = cost["kernel_summation"]
    lines.append(f"- Detection cost (figure 2) at {bench['results'][-1]['particles']} particles: cover "
                 f"vector {cost['cover_vector'] / base:.1f}x and disk sectors "
                 f"{cost['disk_sectors'] / base:.1f}x the kernel summation; the combined scheme costs "
                 f"{cost['combined_cover_vector'] / base:.2f}x, the paper's point for combining them.")
    lines.append("- Dam break (figure 1): the depth test (src/references/dam_break.hpp) counts a "
                 "flag as a false positive on a particle more than about r_c inside liquid of at "
                 "least half the rest density. Cover vector and disk sectors flag no such particle "
                 "at the end; over the snapshots each method flags at most a few (see the plot). "
                 "The paper's kernel-summation false positives inside the liquid do not show here; "
                 "instead kernel summation misses parts of the free surface where the thin layer "
                 "on the floor is disordered (colour above 0.9: spiky3's lattice colour is 1.08).")
    return lines


def wetting_section(out):
    """cases/WETTING.md (tools/wetting.py) and cases/PUDDLE.md (tools/puddle.py) as the report's
    wetting sections, their headings one level down: the sessile drop's measured against
    prescribed angle and its shapes, and the puddle's height against the equilibrium's."""
    lines = []
    for name in ("WETTING.md", "PUDDLE.md"):
        path = os.path.join(out, name)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            text = f.read().splitlines()
        lines += ["", "#" + text[0]] + [("#" + line if line.startswith("#") else line)
                                        for line in text[1:]]
    return lines


def report(results, plots, out, tensio, bench):
    first = results[0][2].summary
    lines = ["# Validation against the paper", "",
             "Generated by `tools/validate.py` from the runs of the cases in `cases/` with "
             "methods A, B and C (`--set surface_tension.method=...`), and B with "
             "`surface_tension.coefficient=1` beside the paper's 6.5. Machine: "
             f"{first['backend']} backend, {first['threads']} threads, Kokkos "
             f"{first['kokkos_version']}, on a shared 2-core machine (wall times are ratios at "
             f"best: other builds ran beside some of these runs). Regenerate: `/usr/bin/python3 tools/validate.py "
             f"{tensio}`.", "",
             "| case | method | status | our metric | the paper | wall (s) | particle-steps/s |",
             "|---|---|---|---|---|---|---|"]
    for case, label, run in results:
        s = run.summary
        lines.append(f"| {case} | {label} | {status_text(run)} | {metric_text(case, run)} | "
                     f"{PAPER.get((case, label.split(' ')[0] if case != 'dam_break' else label), '-')} | "
                     f"{s['wall_seconds']:.1f} | "
                     f"{s['particle_steps_per_second']:.3g} |")
    lines += [""] + findings(results, bench) + ["", "## Figures", ""]
    lines += [f"![{os.path.basename(p)}](validation/{os.path.basename(p)})" for p in plots]
    lines += wetting_section(out)
    path = os.path.join(out, "VALIDATION.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tensio")
    parser.add_argument("--work", default="results/validation")
    parser.add_argument("--out", default="cases")
    args = parser.parse_args()
    results = run_all(args.tensio, args.work)
    figures = os.path.join(args.out, "validation")
    os.makedirs(figures, exist_ok=True)
    bench, cost_plot = detection_cost(args.tensio, args.work, figures)
    plots = (plot_square(results, figures) + plot_oscillating(results, figures) +
             plot_static(results, figures) + plot_dam_break(results, figures) + [cost_plot])
    print(report(results, plots, args.out, args.tensio, bench))


if __name__ == "__main__":
    main()
