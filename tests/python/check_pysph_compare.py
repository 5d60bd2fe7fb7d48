#!/usr/bin/env python3
"""tools/pysph_compare.py without PySPH: the time read off a ladder (interpolated in log time
against log error between the bracketing levels, a level's own time where it is the first to
reach, "not reached" below every level; kept: only from a level after which every finer level
completes within it), the sign change it reports, and Tensio's side: every
model's generated scene runs to completion on a short coarse run and its summary gives the
signed error the report prints.
Usage: check_pysph_compare.py TENSIO WORK"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import pysph_compare as pc  # noqa: E402
from checks import check  # noqa: E402


def level(wall, error, status="completed", signed=None):
    # finer levels take longer: dx = 1 / wall
    return {"dx": 1.0 / wall, "wall_seconds": wall, "error": error, "status": status,
            "signed_error": error if signed is None else signed}


def main():
    tensio, work = sys.argv[1], sys.argv[2]
    ladder = [level(10.0, 0.08), level(100.0, 0.02), level(1000.0, 0.005)]
    t, how = pc.time_to(ladder, 0.04)
    # log t linear in log e between (10, 0.08) and (100, 0.02): e = 0.04 is half-way in log e
    check(how == "interpolated" and abs(t - math.sqrt(10.0 * 100.0)) < 1e-9, f"{t} {how}")
    t, how = pc.time_to(ladder, 0.02)
    check(abs(t - 100.0) < 1e-9, f"a level at the error gives its time: {t} {how}")
    t, how = pc.time_to(ladder, 0.1)
    check(t == 10.0 and how.startswith("at the coarsest"), f"{t} {how}")
    t, how = pc.time_to(ladder, 0.001)
    check(t is None and how == "not reached", f"{t} {how}")
    unstable = [level(10.0, 0.08), level(100.0, 0.01, "unstable"), level(1000.0, 0.03)]
    t, how = pc.time_to(unstable, 0.05)
    check(how == "interpolated" and 10.0 < t < 1000.0, f"an unstable level is skipped: {t} {how}")
    t, how = pc.time_to(unstable, 0.05, kept=True)
    check(t == 1000.0 and how == "finest level only",
          f"an unstable level leaves a kept error: {t} {how}")
    leaves = [level(10.0, 0.08), level(100.0, 0.01), level(1000.0, 0.03)]
    t, how = pc.time_to(leaves, 0.02)
    check(how == "interpolated" and 10.0 < t < 100.0, f"reached on the way down: {t} {how}")
    t, how = pc.time_to(leaves, 0.02, kept=True)
    check(t is None, f"not kept when a finer level leaves it: {t} {how}")
    t, how = pc.time_to(leaves, 0.05, kept=True)
    check(how == "interpolated" and 10.0 < t < 100.0, f"kept from the second level: {t} {how}")
    check(not pc.crosses_zero(ladder), "one sign")
    check(pc.crosses_zero([level(1.0, 0.05), level(2.0, 0.01, signed=-0.01)]), "a crossing")

    os.makedirs(work, exist_ok=True)
    for model in pc.MODELS:
        r = pc.run_tensio(tensio, work, 2, 0.004, 0.025, model)
        check(r["status"] == "completed", f"{model}: {r['status']}")
        check(r["particles"] == 144, f"{model}: {r['particles']} particles (12 x 12)")
        check(r["signed_error"] is not None and abs(abs(r["signed_error"]) - r["error"]) < 1e-12,
              f"{model}: signed error {r['signed_error']} against {r['error']}")
    print("pysph_compare: ladder reading and Tensio's scenes checked")


if __name__ == "__main__":
    main()
