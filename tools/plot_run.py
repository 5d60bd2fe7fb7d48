#!/usr/bin/env python3
"""Plots and a Markdown report for one Tensio run: RUN_DIR/plots/*.png and RUN_DIR/report.md.
Usage: /usr/bin/python3 tools/plot_run.py RUN_DIR"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tensio_output import Run  # noqa: E402


def plot_particles(run, out):
    files = run.snapshot_files()
    if not files:
        return None
    chosen = [files[0], files[len(files) // 2], files[-1]]
    fig, axes = plt.subplots(1, len(chosen), figsize=(5 * len(chosen), 4.6), squeeze=False,
                             layout="constrained")
    first = run.snapshot(files[0])
    colour = "p" if "p" in first else "rho"
    values = np.concatenate([run.snapshot(f)[colour] for f in chosen])
    lo, hi = np.percentile(values, [1, 99])
    for ax, path in zip(axes[0], chosen):
        s = run.snapshot(path)
        x = s["x"]
        sc = ax.scatter(x[:, 0] * 1e3, x[:, 1] * 1e3, c=s[colour], s=4, cmap="viridis",
                        vmin=lo, vmax=hi)
        ax.set_aspect("equal")
        ax.set_title(f"t = {s['time'] * 1e3:.3f} ms")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)" if run.dimension == 2 else "y (mm), projection")
    fig.colorbar(sc, ax=axes[0].tolist(), label=colour + (" (Pa)" if colour == "p" else " (kg/m^3)"))
    path = os.path.join(out, "particles.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_diagnostics(run, out):
    d = run.diagnostics()
    t = d["t"] * 1e3
    panels = [("kinetic_energy", "kinetic energy (J)"), ("max_speed", "max |v| (m/s)"),
              ("dt", "dt (s)")]
    # the case reference's own columns follow the extent columns in diagnostics.csv
    standard = {"step", "t", "dt", "dt_limit", "kinetic_energy", "max_speed"}
    extra = [c for c in d if c not in standard and not c.startswith(("com_", "lower_", "upper_"))]
    units = {"center_of_mass_error": "m", "y_extent": "m", "pressure_inside": "Pa"}
    panels += [(c, f"{c.replace('_', ' ')} ({units.get(c, '-')})") for c in extra]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), layout="constrained")
    for ax, (column, label) in zip(axes, panels):
        ax.plot(t, d[column], lw=1.2)
        ax.set_xlabel("t (ms)")
        ax.set_ylabel(label)
        if column in ("dt", "center_of_mass_error"):
            ax.set_yscale("log")
    path = os.path.join(out, "diagnostics.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def report(run, plots):
    s = run.summary
    lines = [f"# {s['case']}", "", s.get("description", ""), "",
             f"- status: **{s['status']}**",
             f"- {s['dimension']}D, {s['particles']} particles, dx = {s['dx']:g} m, kernel "
             f"{s['kernel']['name']} (r_c = {s['kernel']['support_over_dx']:g} dx)",
             f"- {s['steps']} steps to t = {s['t_end']:.6g} s in {s['wall_seconds']:.3g} s "
             f"({s['particle_steps_per_second']:.3g} particle-steps/s, {s['backend']}, "
             f"{s['threads']} threads, Kokkos {s['kokkos_version']})", ""]
    if "failure" in s:
        f = s["failure"]
        particle = f" (particle {f['particle_id']})" if f["particle_id"] >= 0 else ""
        lines += [f"Stopped at step {f['step']}, t = {f['time']:.6g} s: {f['reason']}"
                  f"{particle}.", ""]
    lines += ["## Metrics", "", "| metric | value |", "|---|---|"]
    lines += [f"| {k} | {v:.6g} |" for k, v in sorted(s["metrics"].items())
              if isinstance(v, (int, float))]
    lines += ["", "## Plan", ""]
    for phase in ("setup", "step"):
        stages = ", ".join(st["stage"] for st in s["plan"][phase]) or "(none)"
        lines.append(f"- {phase}: {stages}")
    lines += ["", "## Time per stage", "", "| stage | seconds | share |", "|---|---|---|"]
    total = sum(s["stage_seconds"].values()) or 1.0
    for name, seconds in sorted(s["stage_seconds"].items(), key=lambda kv: -kv[1]):
        lines.append(f"| {name} | {seconds:.4g} | {100 * seconds / total:.1f} % |")
    lines += ["", "## Plots", ""]
    lines += [f"![{os.path.basename(p)}](plots/{os.path.basename(p)})" for p in plots if p]
    path = os.path.join(run.directory, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main(directory):
    run = Run(directory)
    out = os.path.join(directory, "plots")
    os.makedirs(out, exist_ok=True)
    plots = [plot_particles(run, out), plot_diagnostics(run, out)]
    print(f"plots: {', '.join(p for p in plots if p)}\nreport: {report(run, plots)}")


if __name__ == "__main__":
    main(sys.argv[1])
