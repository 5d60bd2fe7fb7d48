#!/usr/bin/env python3
"""Figures 3, 4 and 5 of the paper from a static-disk run (case.reference = "static_disk"):
RUN_DIR/plots/{detection,normals,curvature,delta}.png.
Usage: /usr/bin/python3 tools/plot_static_disk.py RUN_DIR"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tensio_output import Run  # noqa: E402

DETECTION = ["kernel_summation", "cover_vector", "disk_sectors", "combined_cover_vector"]
NORMALS = ["color_gradient", "color_gradient_corrected", "russell", "ordoubadi", "cover_vector"]
FORMULAS = ["morris", "sirotkin", "adami", "sirotkin_band"]
DELTAS = ["gradient", "inverse_dx", "kernel"]


def load(run_dir):
    run = Run(run_dir)
    fields = run.snapshot(run.snapshot_files()[0])
    geometry = run.summary["geometry"]
    radius = geometry["radius"]
    x = fields["x"] - np.array(geometry["center"])
    r = np.linalg.norm(x, axis=1)
    return run, fields, x, r, radius


def title_suffix(run):
    s = run.summary
    k = s["kernel"]
    return (f"{s['case']}, R/dx = {s['geometry']['radius'] / s['dx']:.3g}, {k['name']}, "
            f"r_c = {k['support_over_dx']:g} dx")


def plot_detection(run, fields, x, out):
    fig, axes = plt.subplots(1, len(DETECTION), figsize=(4 * len(DETECTION), 4.2),
                             layout="constrained")
    for ax, name in zip(axes, DETECTION):
        flag = fields["surface_" + name] == 1
        ax.scatter(x[~flag, 0] * 1e3, x[~flag, 1] * 1e3, s=2, c="0.7")
        ax.scatter(x[flag, 0] * 1e3, x[flag, 1] * 1e3, s=4, c="tab:red")
        ax.set_title(f"{name.replace('_', ' ')}: {flag.sum()}")
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
    fig.suptitle(f"Surface particles (red), {title_suffix(run)}")
    path = os.path.join(out, "detection.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_normals(run, fields, x, r, radius, out):
    """Figure 3: the outward normals of each scheme on the particles that have one, in the
    upper-right quadrant near the surface."""
    fig, axes = plt.subplots(1, len(NORMALS), figsize=(3.6 * len(NORMALS), 3.8),
                             layout="constrained")
    window = (x[:, 0] > 0.45 * radius) & (x[:, 1] > 0.45 * radius)
    for ax, name in zip(axes, NORMALS):
        nhat = fields["nhat_" + name]
        kept = window & (np.linalg.norm(nhat, axis=1) > 0)
        ax.scatter(x[window, 0] * 1e3, x[window, 1] * 1e3, s=3, c="0.6")
        ax.quiver(x[kept, 0] * 1e3, x[kept, 1] * 1e3, nhat[kept, 0], nhat[kept, 1],
                  angles="xy", scale=18, width=0.006, color="tab:blue")
        ax.set_title(name.replace("_", " "), fontsize=10)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
    fig.suptitle(f"Outward normals, {title_suffix(run)}")
    path = os.path.join(out, "normals.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_curvature(run, fields, r, radius, out):
    """Figure 4: kappa R against r/R with prescribed normals (exact R/r), and with computed
    corrected normals on the surface particles."""
    d = run.dimension
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    order = np.argsort(r)
    rr = r[order] / radius
    axes[0].plot(rr, radius / r[order], "k-", lw=1, label="exact R/r")
    for name in FORMULAS:
        k = fields["curvature_prescribed_" + name][order] * radius / (d - 1)
        axes[0].plot(rr, k, ".", ms=3, label=name)
    axes[0].set_xlim(0.5, 1.02)
    axes[0].set_ylim(0.5, 2.2)
    axes[0].set_xlabel("r / R")
    axes[0].set_ylabel("kappa R / (d - 1)")
    axes[0].set_title("prescribed normals")
    axes[0].legend()
    band = fields["band"] == 1
    for name in FORMULAS:
        k = fields["curvature_" + name] * radius / (d - 1)
        axes[1].plot(r[band] / radius, k[band], ".", ms=3, label=name)
    axes[1].axhline(1.0, color="k", lw=1)
    axes[1].set_xlabel("r / R")
    axes[1].set_title("computed (corrected) normals, transition band")
    axes[1].legend()
    fig.suptitle(f"Curvature, {title_suffix(run)}")
    path = os.path.join(out, "curvature.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_delta(run, fields, r, radius, out):
    """Figure 5: each surface delta (lambda = 1) normalised by its maximum, against r/R."""
    fig, ax = plt.subplots(figsize=(6, 4.2), layout="constrained")
    for name in DELTAS:
        delta = fields["delta_" + name]
        peak = delta.max() if delta.max() > 0 else 1.0
        ax.plot(r / radius, delta / peak, ".", ms=3, label=name)
    ax.set_xlim(0.6, 1.02)
    ax.set_xlabel("r / R")
    ax.set_ylabel("delta / max delta")
    ax.legend()
    ax.set_title(f"Surface delta, {title_suffix(run)}")
    path = os.path.join(out, "delta.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(run_dir):
    run, fields, x, r, radius = load(run_dir)
    out = os.path.join(run_dir, "plots")
    os.makedirs(out, exist_ok=True)
    plots = [plot_detection(run, fields, x, out), plot_normals(run, fields, x, r, radius, out),
             plot_curvature(run, fields, r, radius, out), plot_delta(run, fields, r, radius, out)]
    print("\n".join(plots))


if __name__ == "__main__":
    main(sys.argv[1])
