#!/usr/bin/env python3
"""tools/sweep.py as a user drives it: a grid runs, its csv carries each run's own metrics, a
second call resumes without running anything, and a bad sweep file is refused.
Usage: check_sweep.py TENSIO SWEEP.toml OUT_DIR (run from the repository root)"""
import csv
import json
import os
import shutil
import subprocess
import sys


def sweep(tensio, spec, out):
    return subprocess.run([sys.executable, "tools/sweep.py", spec, "--out", out, "--tensio", tensio],
                          capture_output=True, text=True)


def main(tensio, spec, out):
    shutil.rmtree(out, ignore_errors=True)
    first = sweep(tensio, spec, out)
    assert first.returncode == 0, first.stdout + first.stderr
    assert "4 runs, 0 already done, 4 to run" in first.stdout, first.stdout
    with open(os.path.join(out, "sweep.csv")) as f:
        rows = list(csv.DictReader(f))
    assert sorted(r["id"] for r in rows) == ["A_dx=0.0002", "A_dx=0.0004", "C_dx=0.0002",
                                             "C_dx=0.0004"], rows
    for r in rows:
        with open(os.path.join(out, "runs", r["id"], "summary.json")) as f:
            s = json.load(f)
        assert r["status"] == s["status"]
        assert int(r["particles"]) == s["particles"] and int(r["steps"]) == s["steps"]
        assert float(r["geometry.dx"]) == s["dx"], (r, s["dx"])
        if s["status"] == "completed":
            assert float(r["error"]) == abs(s["metrics"]["laplace_pressure_error"])
        assert float(r["stage_momentum_s"]) > 0.0
    for name in ["summary.md", "error_vs_time.png", "error_vs_dx.png"]:
        assert os.path.getsize(os.path.join(out, name)) > 0, name
    with open(os.path.join(out, "summary.md")) as f:
        text = f.read()
    assert "Cheapest run reaching each error" in text and "Convergence order" in text

    again = sweep(tensio, spec, out)
    assert again.returncode == 0 and "4 already done, 0 to run" in again.stdout, again.stdout

    bad = os.path.join(out, "bad.toml")
    with open(bad, "w") as f:
        f.write('[sweep]\ncase = "cases/static_drop.toml"\nerror = "x"\nthreds = 2\n'
                '[[grid]]\n"geometry.dx" = [1e-4]\n')
    refused = sweep(tensio, bad, os.path.join(out, "bad"))
    assert refused.returncode == 2 and "sweep.threds is not a key" in refused.stderr, refused.stderr
    print("sweep machinery: ok")


if __name__ == "__main__":
    main(*sys.argv[1:4])
