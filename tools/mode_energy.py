#!/usr/bin/env python3
"""Where a 2D drop's kinetic energy is: the mode-2 oscillation, or particle-scale motion.

For every snapshot of a run, the velocity about the centre of mass is fitted (mass-weighted least
squares) by the potential flows grad Re(c_n z^n), n = 2 .. N (the drop's surface modes; n = 2 is
the oscillating drop's), a uniform dilatation (the breathing mode) and a rigid rotation. It prints
the kinetic energy, that of mode 2, of the breathing mode, and of the residual: the motion no
smooth mode holds, which a consistent scheme would not make. Per unit depth, in J/m.
Usage: /usr/bin/python3 tools/mode_energy.py RUN_DIR [--modes N]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tensio_output  # noqa: E402


def decompose(x, v, m, radius, modes=6):
    """Kinetic energies {total, mode2, breathing, residual} of velocities v (n x 2) at positions
    x (n x 2) with masses m: mode 2's and the breathing mode's parts of the least-squares fit by
    the potential modes 2 .. `modes`, the dilatation and the rotation; the residual is what the
    fit leaves."""
    x = x - (m[:, None] * x).sum(0) / m.sum()
    v = v - (m[:, None] * v).sum(0) / m.sum()
    z = (x[:, 0] + 1j * x[:, 1]) / radius
    columns = []
    for n in range(2, modes + 1):
        g = n * z ** (n - 1)  # grad Re(z^n) = conj(g), grad Re(i z^n) = conj(i g)
        columns += [np.conj(g), np.conj(1j * g)]
    columns += [z, 1j * z]  # the dilatation and the rotation
    basis = np.array([np.concatenate([c.real, c.imag]) for c in columns]).T
    mass = np.concatenate([m, m])
    velocity = np.concatenate([v[:, 0], v[:, 1]])
    weight = np.sqrt(mass)
    coefficients, *_ = np.linalg.lstsq(basis * weight[:, None], velocity * weight, rcond=None)

    def energy(u):
        return 0.5 * float((mass * u * u).sum())

    breathing = len(columns) - 2
    return {"total": energy(velocity),
            "mode2": energy(basis[:, :2] @ coefficients[:2]),
            "breathing": energy(basis[:, breathing] * coefficients[breathing]),
            "residual": energy(velocity - basis @ coefficients)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("--modes", type=int, default=6, help="highest surface mode fitted")
    args = parser.parse_args()
    run = tensio_output.Run(args.run)
    if run.dimension != 2:
        print(f"mode_energy: {args.run} is a {run.dimension}D run; the modes are 2D",
              file=sys.stderr)
        return 2
    files = run.snapshot_files()
    if not files:
        print(f"mode_energy: {args.run} has no snapshots", file=sys.stderr)
        return 2
    radius = run.summary["geometry"].get("radius")
    if not radius:
        print(f"mode_energy: {args.run} is not a disk: the modes are fitted on a drop's radius",
              file=sys.stderr)
        return 2
    print("t (ms)  kinetic     mode 2      breathing   residual    (J/m)")
    for path in files:
        s = run.snapshot(path)
        e = decompose(s["x"], s["v"], s["m"], float(radius), args.modes)
        print(f"{1e3 * s['time']:7.3f} {e['total']:.4e}  {e['mode2']:.4e}  {e['breathing']:.4e}  "
              f"{e['residual']:.4e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
