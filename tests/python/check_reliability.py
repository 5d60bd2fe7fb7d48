"""Command-line reliability checks of tensio, one scenario an invocation:

  check_reliability.py TENSIO H5COMPARE OUT SCENARIO

  outputs    a results folder is owned: another case's results, or any results when not
             restarting, are refused unless --overwrite, which clears the folder entirely and
             refuses one that holds other files; stale .part files go at a restart
  restart    a restart refuses a changed scene (exit 2, naming the key) and a corrupted
             checkpoint (exit 1): bytes inverted in a dataset, an attribute changed
  kill       a run killed (SIGKILL) at a random time after its first checkpoint and restarted
             ends with the summary's metrics, diagnostics.csv and every snapshot of the
             uninterrupted run, bitwise
  intervals  every case of cases/ finishes at the smallest and largest intervals the schema
             accepts, and the dam break at a t_end far below one step (the schedule itself is
             tested by the unit test Reliability.TheOutputScheduleAlwaysMovesPastTheStep)
"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import tomllib

TENSIO, H5COMPARE, OUT, SCENARIO = sys.argv[1:5]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")
BASE = os.path.join(DATA, "base.toml")


def tensio(*args, expect=0, timeout=300):
    r = subprocess.run([TENSIO, *args], capture_output=True, text=True, timeout=timeout)
    if expect is not None and r.returncode != expect:
        sys.exit(f"tensio {' '.join(args)}: exit {r.returncode}, expected {expect}\n{r.stderr}")
    return r


def expect_in(text, *parts):
    for p in parts:
        if p not in text:
            sys.exit(f"expected '{p}' in:\n{text}")


def listing(d):
    return sorted(os.listdir(d))


def contents(d):
    """Every file under d with a hash of its bytes: a refused run must change none."""
    import hashlib
    found = {}
    for root, _, files in os.walk(d):
        for n in files:
            path = os.path.join(root, n)
            found[os.path.relpath(path, d)] = hashlib.sha256(open(path, "rb").read()).hexdigest()
    return found


def fresh(name):
    d = os.path.join(OUT, name)
    shutil.rmtree(d, ignore_errors=True)
    return d


def outputs():
    d = fresh("owned")
    tensio("run", BASE, "--out", d, "--quiet")
    before = contents(d)
    # the same case again, and another case: refused, nothing touched
    r = tensio("run", BASE, "--out", d, "--quiet", expect=2)
    expect_in(r.stderr, f"{d} holds the results of case 'base'", "pass --overwrite")
    r = tensio("run", BASE, "--out", d, "--quiet", "--set", "case.name=other", expect=2)
    expect_in(r.stderr, "holds the results of case 'base'", "nothing was run or written")
    if contents(d) != before:
        sys.exit(f"a refused run changed {d}")
    # --overwrite clears the folder entirely: the plots of the earlier case go too
    os.makedirs(os.path.join(d, "plots"))
    open(os.path.join(d, "report.md"), "w").write("earlier case\n")
    tensio("run", BASE, "--out", d, "--quiet", "--overwrite", "--set", "case.name=other",
           "--set", "run.output_interval=0.002")
    if "report.md" in listing(d) or "plots" in listing(d):
        sys.exit(f"--overwrite left the earlier case's report: {listing(d)}")
    if json.load(open(os.path.join(d, "summary.json")))["case"] != "other":
        sys.exit("the overwritten folder's summary is not the new case's")
    # a folder with other files is not cleared
    open(os.path.join(d, "notes.txt"), "w").write("mine\n")
    r = tensio("run", BASE, "--out", d, "--quiet", "--overwrite", expect=2)
    expect_in(r.stderr, "holds files that are not results (notes.txt)")
    if not os.path.exists(os.path.join(d, "notes.txt")):
        sys.exit("--overwrite removed a file that is not a result")
    # a restart continues its own case's folder and removes what a kill left half written
    c = fresh("owned_restart")
    tensio("run", BASE, "--out", c, "--quiet", "--set", "run.t_end=0.002")
    open(os.path.join(c, "particles_000009.h5.part"), "w").write("cut short\n")
    tensio("run", BASE, "--out", c, "--quiet", "--restart", os.path.join(c, "checkpoint.h5"))
    if any(n.endswith(".part") for n in listing(c)):
        sys.exit(f"a restart kept a half-written file: {listing(c)}")
    r = tensio("run", BASE, "--out", d, "--quiet", "--set", "case.name=other", "--restart",
               os.path.join(c, "checkpoint.h5"), expect=2)
    expect_in(r.stderr, "the checkpoint is of case 'base'")
    # the default folder is results/<case.name>; a name that would leave it is refused
    r = tensio("run", BASE, "--quiet", "--set", "case.name=../../evil/x", expect=2)
    expect_in(r.stderr, "case.name: must be one path component")
    print("outputs: refused, overwritten, kept and restarted as documented")


def flip_dataset_bytes(path, name, count=64):
    import h5py
    with h5py.File(path, "r") as f:
        info = f[name].id.get_chunk_info(0)
        offset, size = info.byte_offset, info.size
    with open(path, "r+b") as f:
        f.seek(offset + size // 2 - count // 2)
        chunk = f.read(count)
        f.seek(offset + size // 2 - count // 2)
        f.write(bytes(b ^ 0xFF for b in chunk))


def restart():
    d = fresh("restart_checks")
    tensio("run", BASE, "--out", d, "--quiet", "--set", "run.t_end=0.002")
    checkpoint = os.path.join(d, "checkpoint.h5")
    r = tensio("run", BASE, "--out", d, "--quiet", "--restart", checkpoint, "--set",
               "geometry.dx=2e-4", expect=2)
    expect_in(r.stderr, "--set geometry.dx=2e-4: geometry.dx = 0.00020000000000000001, but 0.0001",
              "nothing was run or written")
    r = tensio("run", BASE, "--out", d, "--quiet", "--restart", checkpoint, "--set",
               "fluid.mu=0.01", "--set", "body_force.gravity=[0.0, -9.81]", expect=2)
    expect_in(r.stderr, "fluid.mu = 0.01", "body_force.gravity = [0, -9.8100000000000005]")
    # a restart from a checkpoint where the run ends takes no step and completes its outputs as
    # they were (a kill between the last checkpoint and the summary)
    done = fresh("restart_finished")
    shutil.copytree(d, done)
    os.remove(os.path.join(done, "summary.json"))
    r = tensio("run", BASE, "--out", done, "--quiet", "--set", "run.t_end=0.002", "--restart",
               os.path.join(done, "checkpoint.h5"))
    same_outputs(d, done)
    # run controls may change: a longer run continues
    tensio("run", BASE, "--out", d, "--quiet", "--restart", checkpoint, "--set", "run.t_end=0.003")
    # corruption: inverted bytes inside the position dataset, a changed attribute
    for what in ("x", "v"):
        bad = os.path.join(OUT, f"corrupt_{what}.h5")
        shutil.copy(checkpoint, bad)
        flip_dataset_bytes(bad, what)
        r = tensio("run", BASE, "--out", fresh(f"corrupt_{what}"), "--quiet", "--restart", bad,
                   expect=1)
        expect_in(r.stderr, f"dataset {what} fails its Fletcher32 checksum: the file is corrupted")
    import h5py
    bad = os.path.join(OUT, "corrupt_attribute.h5")
    shutil.copy(checkpoint, bad)
    with h5py.File(bad, "r+") as f:
        scene = f.attrs["scene"].decode() if isinstance(f.attrs["scene"], bytes) else f.attrs["scene"]
        f.attrs["scene"] = scene.replace("fluid.rho0 = 1000", "fluid.rho0 = 1001").encode()
    r = tensio("run", BASE, "--out", fresh("corrupt_attribute"), "--quiet", "--restart", bad,
               expect=1)
    expect_in(r.stderr, "the checkpoint's attributes fail their checksum")
    print("restart: changed scenes and corrupted checkpoints refused")


def same_outputs(a, b):
    sa, sb = (json.load(open(os.path.join(d, "summary.json"))) for d in (a, b))
    if sa["metrics"] != sb["metrics"]:
        diff = {k: (sa["metrics"].get(k), sb["metrics"].get(k))
                for k in set(sa["metrics"]) | set(sb["metrics"])
                if sa["metrics"].get(k) != sb["metrics"].get(k)}
        sys.exit(f"the restarted run's metrics differ: {diff}")
    for key in ("steps", "t_end", "particles", "status"):
        if sa[key] != sb[key]:
            sys.exit(f"{key}: {sa[key]} uninterrupted, {sb[key]} restarted")
    if open(os.path.join(a, "diagnostics.csv")).read() != open(os.path.join(b, "diagnostics.csv")).read():
        sys.exit("the restarted run's diagnostics.csv differs")
    snaps = [n for n in listing(a) if n.startswith("particles_") and n.endswith(".h5")]
    if snaps != [n for n in listing(b) if n.startswith("particles_") and n.endswith(".h5")]:
        sys.exit(f"snapshots differ: {snaps} against {listing(b)}")
    for n in snaps:
        r = subprocess.run([H5COMPARE, os.path.join(a, n), os.path.join(b, n)])
        if r.returncode != 0:
            sys.exit(f"snapshot {n} differs")
    return len(snaps)


def kill():
    seed = int(os.environ.get("TENSIO_KILL_SEED", time.time_ns() % 1000000))
    rng = random.Random(seed)
    scene = os.path.join(ROOT, "cases", "oscillating_droplet.toml")
    sets = ["--set", "run.t_end=0.012", "--set", "run.checkpoint_interval=0.002", "--threads", "1"]
    a = fresh("kill_straight")
    start = time.time()
    tensio("run", scene, "--out", a, "--quiet", *sets)
    wall = time.time() - start
    b = fresh("kill_restarted")
    for attempt in range(5):
        shutil.rmtree(b, ignore_errors=True)
        p = subprocess.Popen([TENSIO, "run", scene, "--out", b, "--quiet", *sets],
                             stderr=subprocess.DEVNULL)
        while p.poll() is None and not os.path.exists(os.path.join(b, "checkpoint.h5")):
            time.sleep(0.005)
        time.sleep(rng.uniform(0.0, 0.8 * wall) / (attempt + 1))
        if p.poll() is None:
            p.send_signal(signal.SIGKILL)
            if p.wait() == -signal.SIGKILL:
                break
        # the run ended before the signal: try again sooner
    else:
        sys.exit("the run always finished before the kill")
    with open(os.path.join(b, "diagnostics.csv")) as f:
        rows_at_kill = sum(1 for _ in f) - 1
    tensio("run", scene, "--out", b, "--quiet", *sets, "--restart", os.path.join(b, "checkpoint.h5"))
    snaps = same_outputs(a, b)
    print(f"kill: seed {seed}, killed with {rows_at_kill} diagnostics rows written; the restarted "
          f"run equals the uninterrupted one ({snaps} snapshots, metrics, diagnostics.csv)")


def intervals():
    cases = sorted(f for f in os.listdir(os.path.join(ROOT, "cases")) if f.endswith(".toml"))
    runs = 0
    for case in cases:
        path = os.path.join(ROOT, "cases", case)
        with open(path, "rb") as f:
            run = tomllib.load(f).get("run", {})
        if run.get("integrate", True) is False:
            continue
        t_end = run["t_end"]
        # (output, diagnostics, checkpoint): the smallest each may be, with the others as small
        # as rows x checkpoints <= 1e9 allows, and the largest
        for label, values in (("smallest_output", (t_end / 1e5, t_end / 1e4, t_end / 1e5)),
                              ("smallest_rows", (t_end / 100, t_end / 1e7, t_end / 100)),
                              ("largest", (1e300, 1e300, 1e300))):
            d = fresh(f"intervals_{case[:-5]}_{label}")
            tensio("run", path, "--out", d, "--quiet", "--set", "run.max_steps=3",
                   "--set", f"run.output_interval={values[0]!r}",
                   "--set", f"run.diagnostics_interval={values[1]!r}",
                   "--set", f"run.checkpoint_interval={values[2]!r}", timeout=120)
            steps = json.load(open(os.path.join(d, "summary.json")))["steps"]
            if steps != 3:
                sys.exit(f"{case} at the {label} intervals ran {steps} steps, not 3")
            runs += 1
    d = fresh("intervals_dam_break_short")
    tensio("run", os.path.join(ROOT, "cases", "dam_break.toml"), "--out", d, "--quiet",
           "--set", "run.t_end=1e-12", timeout=120)
    if json.load(open(os.path.join(d, "summary.json")))["steps"] != 1:
        sys.exit("the dam break to t_end = 1e-12 did not end after one step")
    print(f"intervals: {runs} runs of {len(cases)} cases at the extreme intervals, and the dam "
          "break to 1e-12 s, finished")


{"outputs": outputs, "restart": restart, "kill": kill, "intervals": intervals}[SCENARIO]()
