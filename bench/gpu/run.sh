#!/usr/bin/env bash
# The prepared GPU run (see the README, "GPU runs"). On a machine with an NVIDIA GPU, from the
# CUDA build that `make cuda` made (build/cuda, carried over with its shared libraries in
# build/cuda/runtime-libs, see bench/gpu/pack.sh), it
#   1. runs the unit tests on the GPU,
#   2. runs the oscillating drop with method A and checks its period against theory,
#   3. runs `tensio bench` at 1e5 and 1e6 particles in 2D (square drop) and 1e5 in 3D (cube),
#   4. the same 2D bench at 1e6 with the Verlet skin of 0.15 dx (neighbours.skin_over_dx),
# and writes results.json, bench_2d.json/.md, bench_3d.json/.md, bench_2d_skin.json/.md and
# run.log under OUT (default bench/results/gpu). It takes under 5 minutes on an H100. BUILD
# (default build/cuda) runs it from another build, such as build/openmp, to check it here.
set -uo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-bench/results/gpu}
mkdir -p "$out"
build=${BUILD:-build/cuda}
export LD_LIBRARY_PATH="$PWD/$build/runtime-libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
log="$out/run.log"
: >"$log"
say() { printf '%s\n' "$*" | tee -a "$log"; }

say "== device"
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv 2>&1 | tee -a "$log"
"$build/src/tensio" info 2>&1 | tee -a "$log"

say "== unit tests on the GPU"
start=$SECONDS
if [ -x "$build/tests/tensio_unit_tests" ]; then
  "$build/tests/tensio_unit_tests" --gtest_brief=1 2>&1 | tail -n 30 | tee -a "$log"
  tests_rc=${PIPESTATUS[0]}
  say "unit tests: exit $tests_rc in $((SECONDS - start)) s"
else
  tests_rc=-1
  say "unit tests: not built in $build (configured with GPU_TESTS=OFF); exit recorded as -1"
fi

say "== oscillating drop, method A"
start=$SECONDS
"$build/src/tensio" run cases/oscillating_droplet.toml --out "$out/oscillating_droplet" --quiet --overwrite \
  2>&1 | tee -a "$log"
drop_rc=${PIPESTATUS[0]}
say "oscillating drop: exit $drop_rc in $((SECONDS - start)) s"

say "== bench"
start=$SECONDS
"$build/src/tensio" bench cases/square_droplet.toml --particles 1e5,1e6 --steps 20 \
  --out "$out/bench_2d.json" 2>&1 | tee -a "$log"
"$build/src/tensio" bench cases/cube_droplet.toml --particles 1e5 --steps 20 \
  --out "$out/bench_3d.json" 2>&1 | tee -a "$log"
"$build/src/tensio" bench cases/square_droplet.toml --particles 1e6 --steps 20 \
  --set neighbours.skin_over_dx=0.15 --out "$out/bench_2d_skin.json" 2>&1 | tee -a "$log"
say "bench: $((SECONDS - start)) s"

python3 - "$out" "$tests_rc" "$drop_rc" <<'PY'
import json, os, sys
out, tests_rc, drop_rc = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
result = {"unit_tests_exit": tests_rc, "oscillating_droplet_exit": drop_rc}
summary = os.path.join(out, "oscillating_droplet", "summary.json")
if os.path.exists(summary):
    s = json.load(open(summary))
    result["oscillating_droplet"] = {k: s["metrics"].get(k) for k in ("period", "period_theory", "period_error")}
    result["oscillating_droplet"].update(wall_seconds=s["wall_seconds"], backend=s["backend"])
for name in ("bench_2d", "bench_3d", "bench_2d_skin"):
    path = os.path.join(out, name + ".json")
    if os.path.exists(path):
        result[name] = json.load(open(path))
json.dump(result, open(os.path.join(out, "results.json"), "w"), indent=2)
print(json.dumps({k: v for k, v in result.items() if not k.startswith("bench")}, indent=2))
PY
