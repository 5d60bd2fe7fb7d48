"""What the study scripts (tools/wetting.py, tools/puddle.py) share: a resumable tensio run of a
scene with --set overrides, and their tables as CSV."""
import csv
import os
import subprocess


def run_scene(tensio, scene, out, threads, sets, label):
    """Runs `scene` into `out` unless its summary.json exists; a run that stopped as unstable
    (exit 3) keeps its summary, any other failure raises RuntimeError."""
    if os.path.exists(os.path.join(out, "summary.json")):
        return
    command = [tensio, "run", scene, "--out", out, "--threads", str(threads), "--quiet",
               "--overwrite"]
    for s in sets:
        command += ["--set", s]
    print(label, flush=True)
    result = subprocess.run(command, stderr=subprocess.PIPE, text=True)
    if result.returncode not in (0, 3):
        raise RuntimeError(f"{label}: tensio exited {result.returncode}:\n{result.stderr}")


def write_rows(rows, columns, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        for row in rows:
            w.writerow({k: row[k] for k in columns})


def read_rows(path, columns, text=("run", "what", "status", "stop")):
    """The rows of write_rows, every column but those in `text` as a float."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for k in columns:
            if k not in text:
                row[k] = float(row[k])
    return rows
