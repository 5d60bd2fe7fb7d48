#!/usr/bin/env python3
"""The stability map from a sweep over viscosity x resolution x method (bench/sweeps/
stability_map.toml): one panel per method, the Ohnesorge number Oh = mu / sqrt(rho sigma R)
against R / dx, colour = error where the run completed, a red cross where it stopped unstable.
Writes DIR/stability_map.png and DIR/stability_map.md (with each failure's reason).

Usage: /usr/bin/python3 tools/stability_map.py DIR [--rho 1000 --sigma 0.072 --radius 1.7e-3]"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir")
    parser.add_argument("--rho", type=float, default=1000.0)
    parser.add_argument("--sigma", type=float, default=0.072)
    parser.add_argument("--radius", type=float, default=1.7e-3)
    args = parser.parse_args()
    with open(os.path.join(args.dir, "sweep.csv")) as f:
        rows = list(csv.DictReader(f))
    scale = math.sqrt(args.rho * args.sigma * args.radius)
    methods = sorted({r["method"] for r in rows})
    fig, axes = plt.subplots(1, len(methods), figsize=(3.6 * len(methods), 3.8), sharey=True,
                             layout="constrained")
    axes = [axes] if len(methods) == 1 else axes
    errors = [float(r["error"]) for r in rows if r["error"] not in ("", None)]
    norm = LogNorm(vmin=max(min(errors), 1e-3), vmax=max(max(errors), 1e-2)) if errors else None
    mappable = None
    lines = ["# Stability map", "",
             f"Static drop, R = {args.radius * 1e3:g} mm, sigma = {args.sigma:g} N/m, "
             f"Oh = mu / sqrt(rho sigma R); {len(rows)} runs from `{args.dir}/sweep.csv`.", "",
             "![stability map](stability_map.png)", "",
             "| method | Oh | R/dx | status | Laplace error | steps | wall (s) |",
             "|---|---|---|---|---|---|---|"]
    for ax, method in zip(axes, methods):
        for r in (r for r in rows if r["method"] == method):
            oh = float(r["fluid.mu"]) / scale
            resolution = args.radius / float(r["geometry.dx"])
            if r["status"] == "completed" and r["error"] not in ("", None):
                mappable = ax.scatter([resolution], [oh], c=[float(r["error"])], cmap="viridis",
                                      norm=norm, s=90, edgecolors="k")
                status = "completed"
                error = f"{float(r['error']):.3g}"
            else:
                ax.plot([resolution], [oh], "x", color="red", ms=11, mew=2.5)
                status = f"**{r['status']}** ({r['reason']})"
                error = "-"
            lines.append(f"| {method} | {oh:.3g} | {resolution:.1f} | {status} | {error} | "
                         f"{r['steps']} | {float(r['wall_seconds']):.1f} |")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_title(method)
        ax.set_xlabel("R / dx")
    axes[0].set_ylabel("Ohnesorge number")
    if mappable is not None:
        fig.colorbar(mappable, ax=axes, label="Laplace pressure error")
    fig.suptitle("Stability map (red x: stopped unstable)")
    fig.savefig(os.path.join(args.dir, "stability_map.png"), dpi=100)
    with open(os.path.join(args.dir, "stability_map.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"stability_map: {args.dir}/stability_map.png and stability_map.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
