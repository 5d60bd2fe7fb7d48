#!/usr/bin/env python3
"""Strong and weak scaling over MPI ranks on one machine (issue 19), and a communication model
that says where slabs stop scaling on a cluster of GPUs. One build, whole `tensio run`s:

- strong: the same liquid (the 2D square drop and the 3D cube drop at about 1e5 particles) on
  1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread;
- weak: half as many particles on 1 rank x 1 thread against the full count on 2 ranks x 1 thread
  (the same particles per rank).

Each run's particle-steps/s is its summary's (the step loop's wall time, outputs included), and
the ranks' halo statistics (values sent and exchanges per step, ghosts, seconds per step) come from
the summary's `ranks`. Every configuration runs --repeat times, interleaved, keeping the fastest
(the machine is shared). Writes OUT/scaling.json and OUT/scaling.md.

Usage: /usr/bin/python3 tools/mpi_scaling.py build/openmp/src/tensio --out bench/results/mpi
           [--repeat 2] [--mpiexec mpiexec] [--report-only]"""
import argparse
import json
import os
import subprocess
import sys
import time

# name: scene, dimension, full dx (about 1e5 particles), half dx (about 5e4), steps
CASES = {
    "square_droplet": ("cases/square_droplet.toml", 2, 1.58e-5, 2.236e-5, 200),
    "cube_droplet": ("cases/cube_droplet.toml", 3, 6.45e-5, 8.13e-5, 30),
}
# (label, ranks, threads per rank, full or half count)
STRONG = [("1 rank x 1 thread", 1, 1, "full"), ("1 rank x 2 threads", 1, 2, "full"),
          ("2 ranks x 1 thread", 2, 1, "full")]
WEAK = [("1 rank x 1 thread, half", 1, 1, "half"), ("2 ranks x 1 thread", 2, 1, "full")]

# The model's assumptions for a GPU cluster (none of them measured here: no GPU, one node).
LATENCY = 10e-6       # s per exchange: MPI latency plus the device-host copies' launch and sync
NETWORK = 25e9        # B/s per rank (HDR InfiniBand, 200 Gb/s)
PCIE = 25e9           # B/s each way between device and host (the staging of a non-CUDA-aware MPI)
GPU_RATES = (2e7, 1e8)  # particle-steps/s of one GPU, a range: the step is bandwidth-bound


def run(binary, mpiexec, case, ranks, threads, count, work):
    scene, _, full, half, steps = CASES[case]
    out = os.path.join(work, case, f"{ranks}x{threads}_{count}")
    command = [binary, "run", scene, "--out", out, "--threads", str(threads), "--quiet",
               "--overwrite", "--set", f"geometry.dx={full if count == 'full' else half}",
               "--set", f"run.max_steps={steps}", "--set", "run.t_end=1", "--set",
               "output.snapshots=false", "--set", "run.diagnostics_interval=0.01"]
    if ranks > 1:
        command = [mpiexec, "-np", str(ranks), "--oversubscribe", "--bind-to", "core", *command]
    env = dict(os.environ, OMP_PROC_BIND="false", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    print(" ".join(command), flush=True)
    done = subprocess.run(command, env=env)
    path = os.path.join(out, "summary.json")
    if done.returncode != 0 or not os.path.exists(path):
        sys.exit(f"{out}: exit {done.returncode}")
    with open(path) as f:
        return json.load(f)


def model(case, summary):
    """Per-step halo bytes of a slab, scaled to a cluster: where the exchange meets the step."""
    r = summary["ranks"]
    dim = CASES[case][1]
    n = summary["particles"]
    ghosts = r["ghosts"]
    values_per_ghost = r["halo_values_per_step"] / max(ghosts, 1)
    exchanges = r["halo_exchanges_per_step"]
    # a slab's ghosts are the particles of the columns beside it: of the cross-section, which
    # for a cube of N particles is N^((d-1)/d), times the columns' depth in particles
    depth = ghosts / (n ** ((dim - 1) / dim))
    rows = []
    for per_rank in (1e5, 1e6, 1e7):
        for ranks in (8, 64, 512):
            total = per_rank * ranks
            cross = total ** ((dim - 1) / dim)
            slab_particles = total / ranks / cross  # slab thickness, in particles
            # two sides: a slab thinner than its ghost columns is past the end of slabs
            halo = 2 * depth * cross if slab_particles > depth else float("nan")
            nbytes = 8 * values_per_ghost * halo
            t_comm = exchanges * LATENCY + nbytes / NETWORK + 2 * nbytes / PCIE
            compute = [per_rank / rate for rate in GPU_RATES]
            rows.append({"particles_per_rank": per_rank, "ranks": ranks,
                         "slab_thickness_particles": slab_particles,
                         "halo_particles": halo, "halo_bytes_per_step": nbytes,
                         "exchange_seconds_per_step": t_comm,
                         "step_seconds": compute,
                         "exchange_over_step": [t_comm / c for c in compute]})
    return {"ghost_depth_particles": depth, "values_per_ghost_per_step": values_per_ghost,
            "exchanges_per_step": exchanges, "rows": rows}


def table(results):
    lines = []
    for case, r in results.items():
        base = r["strong"]["1 rank x 1 thread"]["particle_steps_per_second"]
        lines += [f"**{case}** ({r['strong']['1 rank x 1 thread']['particles']} particles, "
                  f"{r['steps']} steps)", "",
                  "| strong scaling | particle-steps/s | speed-up over 1 x 1 | halo s/step | "
                  "migration s/step | ghosts | values sent/step |", "|---|---|---|---|---|---|---|"]
        for label, s in r["strong"].items():
            k = s["ranks"]
            lines.append(f"| {label} | {s['particle_steps_per_second']:.3g} | "
                         f"{s['particle_steps_per_second'] / base:.2f} | "
                         f"{k['halo_seconds_per_step']:.2e} | {k['migration_seconds_per_step']:.2e} "
                         f"| {k['ghosts']} | {k['halo_values_per_step']:.3g} |")
        one = r["weak"]["1 rank x 1 thread, half"]
        two = r["weak"]["2 ranks x 1 thread"]
        lines += ["", "| weak scaling | particles | particle-steps/s | step (ms) |", "|---|---|---|---|"]
        for label, s in r["weak"].items():
            step_ms = 1e3 * s["particles"] / s["particle_steps_per_second"]
            lines.append(f"| {label} | {s['particles']} | {s['particle_steps_per_second']:.3g} | "
                         f"{step_ms:.3g} |")
        eff = (two["particle_steps_per_second"] / two["particles"]) / (
            one["particle_steps_per_second"] / one["particles"])
        lines += ["", f"Weak-scaling efficiency (step time of 1 rank on half over 2 ranks on all): "
                      f"{eff:.2f}", ""]
        m = r["model"]
        lines += [f"Model (from the 2-rank run: {m['values_per_ghost_per_step']:.1f} values per "
                  f"ghost per step, {m['exchanges_per_step']:.1f} exchanges per step, ghost "
                  f"columns {m['ghost_depth_particles']:.1f} particles deep):", "",
                  "| particles/rank | ranks | slab (particles thick) | halo particles | halo MB/step "
                  "| exchange ms/step | step ms (GPU 2e7 / 1e8 p-steps/s) | exchange / step |",
                  "|---|---|---|---|---|---|---|---|"]
        for row in m["rows"]:
            s0, s1 = row["step_seconds"]
            e0, e1 = row["exchange_over_step"]
            lines.append(f"| {row['particles_per_rank']:.0e} | {row['ranks']} | "
                         f"{row['slab_thickness_particles']:.3g} | {row['halo_particles']:.3g} | "
                         f"{row['halo_bytes_per_step'] / 1e6:.3g} | "
                         f"{1e3 * row['exchange_seconds_per_step']:.3g} | {1e3 * s0:.3g} / "
                         f"{1e3 * s1:.3g} | {e0:.2f} / {e1:.2f} |")
        lines.append("")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("--out", required=True)
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--mpiexec", default="mpiexec")
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--work", default="/tmp/tensio_mpi_scaling")
    parser.add_argument("--report-only", action="store_true",
                        help="rewrite scaling.md from OUT/scaling.json")
    args = parser.parse_args()
    if args.report_only:
        write_report(args.out)
        return
    cases = args.cases.split(",")
    results = {c: {"strong": {}, "weak": {}, "steps": CASES[c][4]} for c in cases}
    for _ in range(args.repeat):
        for case in cases:
            for kind, configs in (("strong", STRONG), ("weak", WEAK)):
                for label, ranks, threads, count in configs:
                    s = run(args.binary, args.mpiexec, case, ranks, threads, count, args.work)
                    kept = results[case][kind].get(label)
                    if kept is None or s["particle_steps_per_second"] > kept[
                            "particle_steps_per_second"]:
                        results[case][kind][label] = s
    for case in cases:
        results[case]["model"] = model(case, results[case]["strong"]["2 ranks x 1 thread"])
    slim = {c: {"steps": r["steps"], "model": r["model"],
                **{k: {label: {key: s[key] for key in ("particles", "particle_steps_per_second",
                                                       "wall_seconds", "ranks", "threads")}
                       for label, s in r[k].items()} for k in ("strong", "weak")}}
            for c, r in results.items()}
    some = next(iter(results.values()))["strong"]["2 ranks x 1 thread"]
    record = {"measured": time.strftime("%Y-%m-%d %H:%M"), "backend": some["backend"],
              "kokkos_version": some["kokkos_version"], "mpi": some["ranks"]["mpi"],
              "cores": os.cpu_count(),
              "command": f"/usr/bin/python3 tools/mpi_scaling.py {args.binary} --out {args.out} "
                         f"--repeat {args.repeat}",
              "cases": slim}
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "scaling.json"), "w") as f:
        json.dump(record, f, indent=1)
    write_report(args.out)


def write_report(out):
    with open(os.path.join(out, "scaling.json")) as f:
        record = json.load(f)
    header = [
        "# Scaling over MPI ranks on one machine, and where slabs stop on a GPU cluster", "",
        f"Measured {record['measured']} with `{record['command']}`: {record['backend']}, Kokkos "
        f"{record['kokkos_version']}, {record['mpi']}, {record['cores']} cores; whole "
        "`tensio run`s (outputs off but for the diagnostics rows), the fastest of the repeats. "
        "Shared machine: compare ratios within one table. A rank's halo seconds include its "
        "wait for the slower rank at each exchange (each is collective), so they hold the load "
        "imbalance too; the migration seconds are the host's rebuild of the decomposition at "
        "each build of the lists.", "",
        "The model's assumptions (not measured: no GPU and one node here): "
        f"{LATENCY * 1e6:.0f} us per exchange (MPI latency with the device-host copies), "
        f"{NETWORK / 1e9:.0f} GB/s of network and {PCIE / 1e9:.0f} GB/s of PCIe per rank (a "
        "non-CUDA-aware MPI stages every halo through the host, both ways), and a GPU step of "
        f"{GPU_RATES[0]:.0e} to {GPU_RATES[1]:.0e} particle-steps/s. Exchange / step above about "
        "0.2 is where adding ranks stops paying; a slab thinner than its ghost columns (nan) is "
        "where slabs end and a 2D or 3D grid of sub-domains must take over.", "", ""]
    with open(os.path.join(out, "scaling.md"), "w") as f:
        f.write("\n".join(header) + table(record["cases"]))
    print(f"wrote {out}/scaling.md and scaling.json")


if __name__ == "__main__":
    main()
