"""The curvature a 2D drop's band carries, layer by layer and in its mode 2 (FINDINGS.md, "The
period's limit"). For each run directory given (a disk, snapshots on):
- the mean kappa R of the band's particles in each layer below the surface, at the first
  snapshot: layer k holds the particles whose distance below the outermost one rounds to k dx;
- over the snapshots 10, 20, ..., 60, the medians of the mean kappa R of the surface particles
  and of the band, and of their mode-2 parts, kappa_2 R / e: the cos 2 theta part of kappa along
  the shape's own mode-2 phase, over e, the shape's mode-2 amplitude r_2 / R (fitted to the
  surface particles' radii). A circle deformed as R (1 + e cos 2 theta) has kappa R =
  1 + 3 e cos 2 theta, so the exact values are 1 and 3.
Run with /usr/bin/python3 from the repository root:
  /usr/bin/python3 bench/convergence/band_curvature.py RUN [RUN ...]"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from tensio_output import Run  # noqa: E402


def mode2(theta, values):
    """The least-squares c0 + c1 cos 2 theta + c2 sin 2 theta of values."""
    basis = np.column_stack([np.ones_like(theta), np.cos(2 * theta), np.sin(2 * theta)])
    return np.linalg.lstsq(basis, values, rcond=None)[0]


def polar(x):
    d = x - x.mean(axis=0)
    return np.hypot(d[:, 0], d[:, 1]), np.arctan2(d[:, 1], d[:, 0])


def layers(fields, radius, dx):
    r, _ = polar(fields["x"])
    band = fields["band"].ravel() > 0
    depth = np.rint((r.max() - r) / dx).astype(int)
    kappa = fields["curvature"].ravel() * radius
    return [(k, kappa[band & (depth == k)].mean()) for k in range(depth[band].max() + 1)
            if (band & (depth == k)).any()]


def mode2_response(fields, radius):
    r, theta = polar(fields["x"])
    surface = fields["surface"].ravel() > 0
    band = fields["band"].ravel() > 0
    kappa = fields["curvature"].ravel() * radius
    shape = mode2(theta[surface], r[surface])
    e = np.hypot(shape[1], shape[2]) / radius
    phase = np.arctan2(shape[2], shape[1])
    row = []
    for where in (surface, band):
        c = mode2(theta[where], kappa[where])
        row += [c[0], (c[1] * np.cos(phase) + c[2] * np.sin(phase)) / e]
    return row


def main(directories):
    for directory in directories:
        run = Run(directory)
        radius, dx = run.summary["geometry"]["radius"], run.summary["dx"]
        files = run.snapshot_files()
        first = run.snapshot(files[0])
        text = " ".join("%d:%.3f" % (k, v) for k, v in layers(first, radius, dx))
        rows = [mode2_response(run.snapshot(files[k]), radius)
                for k in range(10, 70, 10) if k < len(files)]
        if not rows:
            sys.exit("%s: the mode-2 medians need at least 11 snapshots, the run has %d"
                     % (directory, len(files)))
        s0, s2, b0, b2 = np.median(np.array(rows), axis=0)
        print("%s R/dx %.0f | kappa R by layer %s | surface %.4f, mode 2 %.3f | band %.4f, "
              "mode 2 %.3f" % (directory, radius / dx, text, s0, s2, b0, b2))


if __name__ == "__main__":
    main(sys.argv[1:])
