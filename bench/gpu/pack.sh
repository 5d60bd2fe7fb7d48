#!/usr/bin/env bash
# Copies the shared libraries that the CUDA build's programs need and a GPU machine may lack
# (HDF5, toml++ and their dependencies; the CUDA runtime is linked statically and the driver comes
# with the machine) into build/cuda/runtime-libs, so that build/cuda travels to a GPU machine and
# runs there. Run after `make cuda` (a build with GPU_TESTS=OFF has no unit tests: only the
# program's libraries are copied).
set -euo pipefail
cd "$(dirname "$0")/../.."
dir=build/cuda/runtime-libs
mkdir -p "$dir"
if [ ! -x build/cuda/src/tensio ]; then
  echo "pack.sh: no build/cuda/src/tensio: run make cuda first" >&2
  exit 1
fi
programs=(build/cuda/src/tensio)
if [ -x build/cuda/tests/tensio_unit_tests ]; then
  programs+=(build/cuda/tests/tensio_unit_tests)
else
  echo "pack.sh: no unit tests in build/cuda (GPU_TESTS=OFF): packing the tensio program only"
fi
for program in "${programs[@]}"; do
  ldd "$program" | awk '/=> \// {print $3}' | while read -r lib; do
    case "$(basename "$lib")" in
    libc.so* | libm.so* | libdl.so* | libpthread.so* | librt.so* | ld-linux*) ;;
    libcuda.so*) ;;
    *) cp -L "$lib" "$dir/" ;;
    esac
  done
done
du -sh "$dir"
