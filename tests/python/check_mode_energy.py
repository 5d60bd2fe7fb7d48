#!/usr/bin/env python3
"""tools/mode_energy.py: on a lattice disk its fit puts a pure strain's energy in mode 2 and none in
the residual, a breathing flow in the breathing mode, a rigid rotation in neither, and a
particle-scale jitter in the residual; on a short run of the small oscillating drop the first
snapshot's energy is all mode 2 (the start is the strain u0 / r0 exp(-r / r0) (x, -y), r0 >> R).
Usage: check_mode_energy.py TENSIO WORK"""
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import mode_energy  # noqa: E402
from checks import check  # noqa: E402


def main():
    tensio, work = sys.argv[1], sys.argv[2]
    radius, dx = 1e-3, 1e-4
    grid = np.arange(-10, 11) * dx
    x = np.array([(a, b) for a in grid for b in grid if a * a + b * b <= radius * radius])
    m = np.full(len(x), 1e-5)
    strain = np.stack([x[:, 0], -x[:, 1]], 1) * 9.0
    e = mode_energy.decompose(x, strain, m, radius)
    check(abs(e["mode2"] / e["total"] - 1) < 1e-12 and e["residual"] < 1e-20 * e["total"],
          f"a strain is mode 2: {e}")
    e = mode_energy.decompose(x, 3.0 * x, m, radius)
    check(abs(e["breathing"] / e["total"] - 1) < 1e-12 and e["mode2"] < 1e-20 * e["total"],
          f"a dilatation is the breathing mode: {e}")
    e = mode_energy.decompose(x, np.stack([-x[:, 1], x[:, 0]], 1) * 5.0, m, radius)
    check(e["mode2"] + e["breathing"] + e["residual"] < 1e-20 * e["total"],
          f"a rotation is neither mode 2, breathing nor residual: {e}")
    jitter = np.where((np.arange(len(x)) % 2 == 0)[:, None], 1.0, -1.0) * np.array([0.01, 0.0])
    e = mode_energy.decompose(x, strain + jitter, m, radius)
    check(e["residual"] > 0.5 * 0.5 * (m * 1e-4).sum(), f"a checkerboard jitter is residual: {e}")
    out = os.path.join(work, "oscillating")
    subprocess.run([tensio, "run", os.path.join(HERE, "..", "..", "cases", "oscillating_small.toml"),
                    "--out", out, "-q", "--overwrite", "--threads", "1",
                    "--set", "run.t_end=2e-4", "--set", "run.output_interval=1e-4"], check=True)
    lines = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "tools",
                                                         "mode_energy.py"), out],
                           check=True, capture_output=True, text=True).stdout.splitlines()
    check(len(lines) >= 3, f"a line a snapshot: {lines}")
    t, total, mode2, breathing, residual = (float(v) for v in lines[1].split()[:5])
    check(t == 0.0 and abs(mode2 / total - 1) < 1e-3 and residual < 1e-3 * total,
          f"the start is mode 2: {lines[1]}")
    print("mode_energy: ok")


if __name__ == "__main__":
    main()
