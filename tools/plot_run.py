#!/usr/bin/env python3
"""Plots and a Markdown report for one Tensio run: RUN_DIR/plots/*.png and RUN_DIR/report.md,
each measured signal drawn with the analytic reference it is judged against; with --movie also
RUN_DIR/particles.gif, the particles coloured by pressure over the run.
Usage: /usr/bin/python3 tools/plot_run.py RUN_DIR [--movie]"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tensio_output import Run  # noqa: E402
import plot_static_disk  # noqa: E402

MOVIE_FRAMES = 120  # at most: longer runs show every k-th snapshot


def title(run, what):
    """What a plot shows, with the case, the surface-tension method and the resolution."""
    s = run.summary
    method = s.get("surface_tension", {}).get("method", "none")
    radius = s["geometry"].get("radius")
    resolution = f"R/dx = {radius / s['dx']:.3g}" if radius else f"dx = {s['dx']:g} m"
    return f"{s['case']}: {what} (method {method}, {resolution})"


def save(fig, path, dpi=120):
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def colour_label(colour):
    return colour + (" (Pa)" if colour == "p" else " (kg/m^3)")


def colour_field(fields):
    return "p" if "p" in fields else "rho"


def percentile_limits(arrays):
    """Colour limits shared by several frames: the 1st and 99th percentiles of their values."""
    return np.percentile(np.concatenate(arrays), [1, 99])


def plot_particles(run, out):
    files = run.snapshot_files()
    if not files:
        return None
    chosen = [files[0], files[len(files) // 2], files[-1]]
    fig, axes = plt.subplots(1, len(chosen), figsize=(5 * len(chosen), 4.6), squeeze=False,
                             layout="constrained")
    colour = colour_field(run.snapshot(files[0]))
    lo, hi = percentile_limits([run.snapshot(f)[colour] for f in chosen])
    for ax, path in zip(axes[0], chosen):
        s = run.snapshot(path)
        x = s["x"]
        sc = ax.scatter(x[:, 0] * 1e3, x[:, 1] * 1e3, c=s[colour], s=4, cmap="viridis",
                        vmin=lo, vmax=hi)
        ax.set_aspect("equal")
        ax.set_title(f"t = {s['time'] * 1e3:.3f} ms")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)" if run.dimension == 2 else "y (mm), projection")
    fig.colorbar(sc, ax=axes[0].tolist(), label=colour_label(colour))
    fig.suptitle(title(run, "particles"), fontsize=10)
    return save(fig, os.path.join(out, "particles.png"))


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
    fig.suptitle(title(run, "diagnostics"), fontsize=10)
    return save(fig, os.path.join(out, "diagnostics.png"))


def damped_cosine(t, signal, omega, gamma):
    """mean + exp(-gamma t) (a cos(omega t) + b sin(omega t)), least squares in mean, a, b for the
    given omega and gamma: at the run's fitted omega and gamma this is the summary's fit."""
    decay = np.exp(-gamma * t)
    basis = np.column_stack([np.ones_like(t), decay * np.cos(omega * t), decay * np.sin(omega * t)])
    coefficients, *_ = np.linalg.lstsq(basis, signal, rcond=None)
    return basis @ coefficients


def plot_deformation(run, d, out):
    """The deformation against the fitted damped cosine and against linear theory's (its period
    and decay rate, with the amplitude and phase that fit the signal best)."""
    m = run.summary["metrics"]
    if "deformation" not in d or not {"period", "decay_rate", "period_theory"} <= m.keys():
        return None
    t, signal = d["t"], d["deformation"]
    fig, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    ax.plot(t * 1e3, signal * 1e6, "k-", lw=1.4, label="measured")
    fitted = damped_cosine(t, signal, 2 * np.pi / m["period"], m["decay_rate"])
    ax.plot(t * 1e3, fitted * 1e6, "C0--", lw=1.2,
            label=f"fit: period {m['period'] * 1e3:.4g} ms, decay {m['decay_rate']:.3g} /s")
    theory = damped_cosine(t, signal, 2 * np.pi / m["period_theory"], m["decay_rate_theory"])
    ax.plot(t * 1e3, theory * 1e6, "C3:", lw=1.6,
            label=f"linear theory: period {m['period_theory'] * 1e3:.4g} ms, decay "
                  f"{m['decay_rate_theory']:.3g} /s")
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("<(y - y_c)^2> - <(x - x_c)^2> (mm^2)")
    ax.set_title(title(run, f"deformation, period error {100 * m['period_error_signed']:+.2f} %, "
                            f"decay rate error {100 * m['decay_rate_error']:+.1f} %"), fontsize=9)
    ax.legend(fontsize=8)
    return save(fig, os.path.join(out, "deformation.png"))


def plot_pressure(run, d, out):
    """The inside pressure against sigma (d - 1) / R over time, and along a radius at the end."""
    s = run.summary
    radius = s["geometry"].get("radius") or s["metrics"].get("equivalent_radius")
    if "pressure_inside" not in d or not radius:
        return None
    laplace = s["metrics"].get("pressure_theory")
    if laplace is None:
        laplace = s["fluid"]["sigma"] * (s["dimension"] - 1) / radius
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), layout="constrained")
    axes[0].plot(d["t"] * 1e3, d["pressure_inside"], "k-", lw=1.2, label="inside the drop")
    axes[0].axhline(laplace, color="C3", ls="--", label=f"sigma (d - 1) / R = {laplace:.4g} Pa")
    axes[0].set_xlabel("t (ms)")
    axes[0].set_ylabel("p (Pa)")
    axes[0].legend(fontsize=8)
    files = run.snapshot_files()
    if files:
        last = run.snapshot(files[-1])
        x = last["x"] - last["x"].mean(axis=0)
        r = np.linalg.norm(x, axis=1) / radius
        axes[1].plot(r, last["p"], ".", ms=2, color="k", label=f"t = {last['time'] * 1e3:.4g} ms")
        axes[1].plot([0, 1, 1, 1.15], [laplace, laplace, 0, 0], "C3--", label="sigma (d - 1) / R")
        axes[1].set_xlabel("r / R")
        axes[1].set_ylabel("p (Pa)")
        axes[1].legend(fontsize=8)
    else:
        axes[1].set_axis_off()
    error = s["metrics"].get("laplace_pressure_error")
    what = "pressure" + (f", Laplace error {100 * error:.2f} %" if error is not None else "")
    fig.suptitle(title(run, what), fontsize=10)
    return save(fig, os.path.join(out, "pressure.png"))


def plot_curvature(run, out):
    """A static-disk run: the curvature of each formula against (d - 1) / R."""
    files = run.snapshot_files()
    if not files or "curvature_prescribed_morris" not in run.snapshot(files[0]):
        return None
    _, fields, _, r, radius = plot_static_disk.load(run.directory)
    return plot_static_disk.plot_curvature(run, fields, r, radius, out)


def plot_movie(run):
    """RUN_DIR/particles.gif: the particles coloured by pressure (or density) over the run, on
    fixed axes and colour limits."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    files = run.snapshot_files()
    if len(files) < 2:
        return None
    files = files[::max(1, -(-len(files) // MOVIE_FRAMES))]
    frames = [run.snapshot(f) for f in files]
    colour = colour_field(frames[0])
    lo, hi = percentile_limits([f[colour] for f in frames])
    x = np.concatenate([f["x"] for f in frames]) * 1e3
    pad = 0.05 * (x.max(axis=0) - x.min(axis=0)).max()
    fig, ax = plt.subplots(figsize=(5.5, 5), layout="constrained")
    ax.set_xlim(x[:, 0].min() - pad, x[:, 0].max() + pad)
    ax.set_ylim(x[:, 1].min() - pad, x[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)" if run.dimension == 2 else "y (mm), projection")
    sc = ax.scatter(frames[0]["x"][:, 0] * 1e3, frames[0]["x"][:, 1] * 1e3, c=frames[0][colour],
                    s=3, cmap="viridis", vmin=lo, vmax=hi)
    fig.colorbar(sc, ax=ax, label=colour_label(colour))

    def draw(k):
        sc.set_offsets(frames[k]["x"][:, :2] * 1e3)
        sc.set_array(frames[k][colour])
        ax.set_title(title(run, f"t = {frames[k]['time'] * 1e3:.3f} ms"), fontsize=8)
        return (sc,)

    path = os.path.join(run.directory, "particles.gif")
    FuncAnimation(fig, draw, frames=len(frames), blit=False).save(path, writer=PillowWriter(fps=12))
    plt.close(fig)
    return path


def report(run, plots, movie=None):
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
    lines += ["", "## Time per stage", ""]
    if s["stage_seconds"]:
        lines += ["| stage | seconds | share |", "|---|---|---|"]
        total = sum(s["stage_seconds"].values()) or 1.0
        for name, seconds in sorted(s["stage_seconds"].items(), key=lambda kv: -kv[1]):
            lines.append(f"| {name} | {seconds:.4g} | {100 * seconds / total:.1f} % |")
    else:
        lines.append("Not timed: the run's stages were not fenced (`--set run.stage_timing=true` "
                     "times each).")
    lines += ["", "## Plots", ""]
    lines += [f"![{os.path.basename(p)}](plots/{os.path.basename(p)})" for p in plots if p]
    if movie:
        lines += ["", "## Movie", "", f"![particles over the run]({os.path.basename(movie)})"]
    path = os.path.join(run.directory, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--movie", action="store_true", help="also write RUN_DIR/particles.gif")
    args = parser.parse_args()
    run = Run(args.run_dir)
    out = os.path.join(args.run_dir, "plots")
    os.makedirs(out, exist_ok=True)
    d = run.diagnostics()
    plots = [plot_particles(run, out), plot_diagnostics(run, out), plot_deformation(run, d, out),
             plot_pressure(run, d, out), plot_curvature(run, out)]
    movie = plot_movie(run) if args.movie else None
    written = [p for p in plots + [movie] if p]
    print(f"plots: {', '.join(written)}\nreport: {report(run, plots, movie)}")


if __name__ == "__main__":
    main()
