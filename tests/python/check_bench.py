"""tensio bench writes its JSON and Markdown: the whole step, every stage of the plan, and the
device calls of one step (kernel launches, reductions, scans, deep copies) for each count.
Usage: check_bench.py TENSIO OUT_DIR (run from the source directory)"""
import json
import os
import subprocess
import sys


def main(tensio, out):
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "bench.json")
    subprocess.run([tensio, "bench", "cases/square_droplet.toml", "--particles", "400,1600",
                    "--steps", "2", "--threads", "2", "--out", path], check=True)
    with open(path) as f:
        report = json.load(f)
    assert report["results"], "no results"
    for r in report["results"]:
        assert r["particle_steps_per_second"] > 0, r
        for stage in ("binning", "momentum", "normals", "curvature", "surface_force"):
            assert stage in r["stages"], f"stage {stage} missing"
        calls = r["device_calls_per_step"]
        assert calls is not None, "no device calls counted"
        # method A: every stage of the plan launches at least one kernel, but for the time step
        # (the last state check's maxima) and the binning (a Verlet skin's list still holds)
        assert calls["kernel_launches"] >= len(r["stages"]) - 2, calls
        assert calls["kernel_launches"] == (calls["parallel_for"] + calls["parallel_reduce"] +
                                            calls["parallel_scan"]), calls
        assert calls["parallel_reduce"] >= 2, calls  # a pass for each of the two state checks
    with open(os.path.splitext(path)[0] + ".md") as f:
        md = f.read()
    assert "| particles | launches |" in md, "no device-call table in the Markdown"
    print(f"check_bench: {len(report['results'])} counts, "
          f"{report['results'][0]['device_calls_per_step']['kernel_launches']} launches a step")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
