"""A run's summary: without run.stage_timing no stage is timed (none is fenced); with it every
stage of the plan has its seconds. With a Verlet skin of 0.15 dx the run builds its neighbour
list on fewer steps than it takes (the default skin is 0.15); with skin 0, at the setup and at
every step.
Usage: check_stage_timing.py TENSIO SCENE OUT_DIR"""
import json
import os
import subprocess
import sys


def run(tensio, scene, out, *settings):
    command = [tensio, "run", scene, "--out", out, "--quiet", "--overwrite", "--threads", "2"]
    for s in settings:
        command += ["--set", s]
    subprocess.run(command, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main(tensio, scene, out):
    untimed = run(tensio, scene, os.path.join(out, "untimed"))
    assert untimed["stage_seconds"] == {}, untimed["stage_seconds"]
    builds = untimed["neighbours"]["list_builds"]
    assert 1 < builds < untimed["steps"] / 2, (builds, untimed["steps"])

    timed = run(tensio, scene, os.path.join(out, "timed"), "run.stage_timing=true",
                "neighbours.skin_over_dx=0")
    stages = {s["stage"] for phase in ("setup", "step") for s in timed["plan"][phase]}
    assert stages == set(timed["stage_seconds"]), (stages, timed["stage_seconds"])
    assert all(seconds >= 0.0 for seconds in timed["stage_seconds"].values())
    assert timed["neighbours"]["list_builds"] == timed["steps"] + 1, timed["neighbours"]
    print(f"check_stage_timing: {len(stages)} stages timed; {builds} list builds in "
          f"{untimed['steps']} steps with a skin of 0.15 dx")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
