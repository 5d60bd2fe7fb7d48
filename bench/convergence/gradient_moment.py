"""How weak the SPH gradient is inside a 2D drop (FINDINGS.md, "The period's limit"): the first
moment of the kernel gradient, M_i = -sum_j V_j (r_i - r_j) (x) grad_i W_ij, is the identity for
the exact integral, and its half-trace says how much of a linear field's gradient the sum returns.
Taken at the first snapshot of each run given (spiky3, the run's support), over every seventh
particle more than r_c + dx inside the outermost one, with V_j = m_j / rho_j. Needs scipy.
  /usr/bin/python3 bench/convergence/gradient_moment.py RUN [RUN ...]"""
import os
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from tensio_output import Run  # noqa: E402


def spiky3_derivative_2d(r, support):
    """dW/dr of the 2D spiky kernel W = 10 / (pi r_c^5) (r_c - r)^3, normalised over the disk."""
    return -30.0 / (np.pi * support**5) * (support - r) ** 2


def interior_moments(fields, support, dx):
    x = fields["x"][:, :2]
    volume = fields["m"].ravel() / fields["rho"].ravel()
    r = np.hypot(*(x - x.mean(axis=0)).T)
    tree = cKDTree(x)
    moments = []
    for i in np.where(r < r.max() - support - dx)[0][::7]:
        j = np.array([k for k in tree.query_ball_point(x[i], support) if k != i])
        d = x[i] - x[j]
        distance = np.hypot(d[:, 0], d[:, 1])
        grad = (spiky3_derivative_2d(distance, support) / distance)[:, None] * d
        m = -(volume[j][:, None, None] * d[:, :, None] * grad[:, None, :]).sum(axis=0)
        moments.append(0.5 * np.trace(m))
    return np.array(moments)


def main(directories):
    for directory in directories:
        run = Run(directory)
        kernel = run.summary["kernel"]
        if kernel["name"] != "spiky3" or run.dimension != 2:
            sys.exit("%s: this script knows the 2D spiky3 kernel only" % directory)
        fields = run.snapshot(run.snapshot_files()[0])
        m = interior_moments(fields, kernel["support_radius"], run.summary["dx"])
        print("%s r_c/dx %.1f | half-trace of the gradient's moment over %d interior particles: "
              "mean %.4f, min %.4f, max %.4f" % (directory, kernel["support_over_dx"], m.size,
                                                 m.mean(), m.min(), m.max()))


if __name__ == "__main__":
    main(sys.argv[1:])
