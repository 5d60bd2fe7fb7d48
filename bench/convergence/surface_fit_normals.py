"""Where balanced_fit's curvature of a relaxed 2D drop goes wrong (FINDINGS.md, "The squares with
balanced_interface and balanced_fit"). For each run directory given (a 2D drop run with
balanced_fit's keys, snapshots on), at its last snapshot:
- the mean kappa R of the band's surface particles, as the run's curvature stage wrote it, R the
  radius of the circle of the liquid's area (summary.json's metrics.equivalent_radius);
- the surface layer's mean depth below that circle, in dx, and R / (mean radius + dx / 2), the
  curvature the fit would read on the layer's mean circle;
- kernels/surface_fit.hpp's fit redone here (spiky3 weights, r_c = 3 dx): with the run's normals
  (it must reproduce the first number), and with the exact radial normals at the same positions;
- the slope of the normals' tangential component against a particle's tangential offset from
  the centroid of its surface neighbours within r_c, in 1 / dx, beside a radial normal's dx / R;
- the fit with each surface particle's coordinate taken at the centroid of all its neighbours
  within r_c, weighted by V_k W_jk or by V_k |F_jk| (the corrected normal's weights), as it is
  and moved along the particle's normal back to the particle's own depth.
Run with /usr/bin/python3 from the repository root:
  /usr/bin/python3 bench/convergence/surface_fit_normals.py RUN [RUN ...]"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from tensio_output import Run  # noqa: E402


def fitted_curvature(x, normals, surface, i, dx, coordinate=None):
    """kappa_i of the surface fit at particle i: n_j . t1 = a + b u_j over the surface particles
    j within r_c whose normal is within 60 degrees of n_i, weights (r_c - r)^3 (spiky3's W);
    u_j from the particles' positions, or from coordinate where given."""
    rc = 3.0 * dx
    n_i = normals[i]
    t1 = np.array([-n_i[1], n_i[0]])
    d = x[surface] - x[i]
    r = np.hypot(d[:, 0], d[:, 1])
    near = (r < rc) & (normals[surface] @ n_i > 0.5)
    w = (rc - r[near]) ** 3
    c = x if coordinate is None else coordinate
    u = (c[surface][near] - c[i]) @ t1 / dx
    basis = np.column_stack([np.ones(near.sum()), u])
    values = normals[surface][near] @ t1
    slope = np.linalg.solve(basis.T @ (w[:, None] * basis), basis.T @ (w * values))[1] / dx
    return slope / (1.0 + 0.5 * slope * dx)


def centroids(x, volume, normals, surface, dx, weight):
    """Each surface particle's neighbours' centroid within r_c (weights V_k W_jk or V_k |F_jk|,
    spiky3), and the same moved along the particle's normal to the particle's own depth."""
    rc = 3.0 * dx
    c = x.copy()
    for i in surface:
        d = x - x[i]
        r = np.hypot(d[:, 0], d[:, 1])
        k = (r < rc) & (r > 0)
        w = volume[k] * ((rc - r[k]) ** 3 if weight == "W" else (rc - r[k]) ** 2 / r[k])
        c[i] = (w[:, None] * x[k]).sum(axis=0) / w.sum()
    depth = ((x - c) * normals).sum(axis=1)
    return c, c + depth[:, None] * normals


def main(directories):
    for directory in directories:
        run = Run(directory)
        radius, dx = run.summary["metrics"]["equivalent_radius"], run.summary["dx"]
        fields = run.snapshot(run.snapshot_files()[-1])
        x = fields["x"][:, :2]
        nhat = fields["nhat"][:, :2]
        surface = np.where(fields["surface"].ravel() > 0)[0]
        band = fields["band"].ravel() > 0
        centre = x.mean(axis=0)
        offset = x - centre
        r = np.hypot(offset[:, 0], offset[:, 1])
        radial = offset / r[:, None]
        on = [i for i in surface if band[i]]
        stage = fields["curvature"].ravel()[on].mean() * radius
        computed = np.mean([fitted_curvature(x, nhat, surface, i, dx) for i in on]) * radius
        exact = np.mean([fitted_curvature(x, radial, surface, i, dx) for i in on]) * radius
        layer = r[surface].mean()
        shifts, deviations = [], []
        for i in surface:
            d = x[surface] - x[i]
            near = (np.hypot(d[:, 0], d[:, 1]) < 3.0 * dx) & (np.hypot(d[:, 0], d[:, 1]) > 0)
            t = np.array([-radial[i, 1], radial[i, 0]])
            shifts.append(-(d[near] @ t).mean() / dx)
            deviations.append(nhat[i] @ t)
        slope = np.polyfit(shifts, deviations, 1)[0]
        volume = fields["m"].ravel() / fields["rho"].ravel()
        at_centroid = []
        for weight in ("W", "F"):
            for c in centroids(x, volume, nhat, surface, dx, weight):
                at_centroid.append(np.mean([fitted_curvature(x, nhat, surface, i, dx, c)
                                            for i in on]) * radius)
        print("%s R/dx %.1f | stage kappa R %.5f | layer depth %.3f dx, R / (r + dx/2) %.5f | "
              "fit with the run's normals %.5f, with radial normals %.5f | normals' slope %.4f "
              "per dx (radial %.4f) | fit at the neighbours' centroids: W %.5f, moved %.5f; "
              "|F| %.5f, moved %.5f" % (directory, radius / dx, stage, (radius - layer) / dx,
                              radius / (layer + 0.5 * dx), computed, exact, slope, dx / radius,
                              *at_centroid))


if __name__ == "__main__":
    main(sys.argv[1:])
