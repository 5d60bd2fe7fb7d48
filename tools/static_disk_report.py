#!/usr/bin/env python3
"""The static-disk study of the paper's figures 3 to 5 at r_c/dx = 3, 4.5 and 9: runs tensio on
a static-disk scene for each support, draws the figures of each run and writes one Markdown
report with the metrics side by side.
Usage: /usr/bin/python3 tools/static_disk_report.py TENSIO SCENE OUT_DIR [SUPPORT ...]"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_static_disk  # noqa: E402


def run(tensio, scene, out, support):
    """Runs one support in a scratch directory; keeps its summary and plots (not the HDF5)."""
    directory = os.path.join(out, f"rc_{support:g}dx")
    with tempfile.TemporaryDirectory() as scratch:
        subprocess.run([tensio, "run", scene, "--out", scratch, "--quiet", "--set",
                        f"kernel.support_over_dx={support:g}"], check=True)
        plot_static_disk.main(scratch)
        os.makedirs(os.path.join(directory, "plots"), exist_ok=True)
        shutil.copy(os.path.join(scratch, "summary.json"), directory)
        for png in glob.glob(os.path.join(scratch, "plots", "*.png")):
            shutil.copy(png, os.path.join(directory, "plots"))
    with open(os.path.join(directory, "summary.json")) as f:
        return directory, json.load(f)


def table(title, header, rows):
    lines = [f"### {title}", "", "| " + " | ".join(header) + " |",
             "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines + [""]


def main(tensio, scene, out, supports):
    results = [(s,) + run(tensio, scene, out, s) for s in supports]
    first = results[0][2]
    lines = [f"# Static {'disk' if first['dimension'] == 2 else 'sphere'}: interface models",
             "", f"Scene `{first['scene_file']}`: {first['particles']} particles, "
             f"dx = {first['dx']:g} m, radius {first['geometry']['radius']:g} m, kernel "
             f"{first['kernel']['name']}. Regenerate with "
             f"`tools/static_disk_report.py {tensio} {scene} {out}`.", ""]
    head = ["scheme"] + [f"r_c = {s:g} dx" for s in supports]
    m = [r[2]["metrics"] for r in results]
    lines += table("Surface particles per detection method", ["method"] + head[1:],
                   [[k] + [str(x["detection"][k]["surface_count"]) for x in m]
                    for k in m[0]["detection"]])
    lines += table("Normals: angle to r_hat on the surface particles, mean / max (degrees)", head,
                   [[k] + [f"{x['normals'][k]['angle_mean_deg']:.2f} / "
                           f"{x['normals'][k]['angle_max_deg']:.1f}" for x in m]
                    for k in m[0]["normals"]])
    lines += table("Curvature with prescribed normals: relative error on r/R > 0.95, mean / max "
                   "(bulk 0.2 < r/R < 0.6: mean)", head,
                   [[k] + [f"{x['curvature_prescribed'][k]['rel_err_mean']:.3f} / "
                           f"{x['curvature_prescribed'][k]['rel_err_max']:.3f} "
                           f"({x['curvature_prescribed'][k]['bulk_rel_err_mean']:.3f})"
                           for x in m] for k in m[0]["curvature_prescribed"]])
    lines += table("Curvature with computed corrected normals: kappa R / (d-1) on the surface "
                   "particles, mean (std)", head,
                   [[k] + [f"{x['curvature_computed'][k]['kR_mean']:.3f} "
                           f"({x['curvature_computed'][k]['kR_std']:.3f})" for x in m]
                    for k in m[0]["curvature_computed"]])
    lines += ["### Figures", ""]
    for support, directory, _ in results:
        rel = os.path.relpath(directory, out)
        lines += [f"r_c = {support:g} dx:", ""]
        lines += [f"![{p}]({rel}/plots/{p}.png)" for p in
                  ("detection", "normals", "curvature", "delta")]
        lines.append("")
    path = os.path.join(out, "REPORT.md")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    print(path)


if __name__ == "__main__":
    supports = [float(s) for s in sys.argv[4:]] or [3.0, 4.5, 9.0]
    main(sys.argv[1], sys.argv[2], sys.argv[3], supports)
