#!/usr/bin/env bash
# Set-up for one backend on a Debian 12 (bookworm) machine, idempotent:
#   1. installs the Debian packages the build needs and that are missing;
#   2. unless Kokkos_ROOT is set, builds Kokkos 3.4.01 and Kokkos Kernels 3.4.01 from Debian's
#      trilinos source package into a cache prefix outside the tree, reused on later runs.
# Usage: cmake/bootstrap.sh serial|openmp|cuda|hip
# The last line on stdout is the CMAKE_PREFIX_PATH to configure with; the log goes to stderr.
set -euo pipefail

backend=${1:?usage: bootstrap.sh serial|openmp|cuda|hip}
cache=${TENSIO_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/tensio}
jobs=${TENSIO_JOBS:-$(nproc)}
log() { printf 'tensio bootstrap: %s\n' "$*" >&2; }

common=(cmake ninja-build g++ make pkg-config dpkg-dev libeigen3-dev libhdf5-dev libgtest-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev libbenchmark-dev libopenmpi-dev
  openmpi-bin python3 python3-numpy python3-h5py python3-matplotlib)
case $backend in
serial | openmp) extra=(paraview python3-paraview xvfb xauth) ;; # the ParaView reader test
cuda) extra=(nvidia-cuda-toolkit g++-11) ;;
hip) extra=(hipcc libamdhip64-dev rocm-device-libs) ;;
*) log "unknown backend '$backend' (serial, openmp, cuda, hip)"; exit 2 ;;
esac

# A private apt configuration that adds deb-src (for trilinos) and non-free (for CUDA) to the
# machine's own bookworm sources, without touching the system's apt configuration.
apt_dir=$cache/apt
apt_opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
  -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache")
private_apt() {
  if [ ! -f "$apt_dir/updated" ]; then
    mkdir -p "$apt_dir/sources.list.d" "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
    local src=/etc/apt/sources.list.d/debian.sources
    if [ ! -f "$src" ]; then
      log "no $src: this script expects a Debian 12 machine"
      exit 1
    fi
    sed -e 's/^Types:.*/Types: deb deb-src/' \
      -e 's/^Components:.*/Components: main contrib non-free non-free-firmware/' \
      "$src" >"$apt_dir/sources.list.d/debian.sources"
    log "apt-get update (private configuration with deb-src and non-free)"
    apt-get "${apt_opts[@]}" update -q >&2
    touch "$apt_dir/updated"
  fi
}

missing=()
for p in "${common[@]}" "${extra[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" != 0 ]; then
    log "missing Debian packages: ${missing[*]}; run as root or install them"
    exit 1
  fi
  mkdir -p "$cache"
  private_apt
  log "installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get "${apt_opts[@]}" install -y -q --no-install-recommends \
    "${missing[@]}" >&2
fi

if [ -n "${Kokkos_ROOT:-}" ]; then
  log "using Kokkos_ROOT=$Kokkos_ROOT (nothing built)"
  echo "$Kokkos_ROOT"
  exit 0
fi

version=3.4.01
prefix=$cache/kokkos-$version-$backend
if [ -f "$prefix/.complete" ]; then
  log "Kokkos $version ($backend) cached in $prefix"
  echo "$prefix/kokkos;$prefix/kokkos-kernels"
  exit 0
fi

src=$cache/src/trilinos-13.2.0
if [ ! -d "$src/packages/kokkos-kernels" ]; then
  private_apt
  mkdir -p "$cache/src"
  log "downloading Debian's trilinos source package"
  (cd "$cache/src" && apt-get "${apt_opts[@]}" source --download-only -q trilinos >&2)
  orig=$(ls "$cache"/src/trilinos_13.2.0*.orig.tar.* | head -n 1)
  log "extracting packages/kokkos and packages/kokkos-kernels from $(basename "$orig")"
  mkdir -p "$src"
  tar -xf "$orig" -C "$src" --strip-components=1 --wildcards \
    '*/packages/kokkos/*' '*/packages/kokkos-kernels/*'
fi

kokkos_flags=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON)
kernels_flags=(-DKokkosKernels_ADD_DEFAULT_ETI=OFF -DKokkosKernels_ENABLE_TESTS=OFF)
case $backend in
serial) ;;
openmp) kokkos_flags+=(-DKokkos_ENABLE_OPENMP=ON) ;;
cuda)
  kokkos_flags+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_AMPERE80=ON
    "-DCMAKE_CXX_COMPILER=$src/packages/kokkos/bin/nvcc_wrapper" -DCMAKE_CXX_FLAGS=-arch=sm_80
    )
  kernels_flags+=("-DCMAKE_CXX_COMPILER=$prefix/kokkos/bin/nvcc_wrapper" -DCMAKE_CXX_FLAGS=-arch=sm_80
    -DKokkosKernels_ENABLE_TPL_CUSPARSE=OFF -DKokkosKernels_ENABLE_TPL_CUBLAS=OFF)
  # Debian's nvcc 11.8 in /usr/bin, never the machine's own /usr/local/cuda (nvcc 13 cannot build 3.4)
  kokkos_flags+=(-DCUDAToolkit_ROOT=/usr)
  export PATH=/usr/bin:$PATH CUDA_ROOT=/usr NVCC_WRAPPER_DEFAULT_COMPILER=g++-11
  unset CUDA_HOME CUDA_PATH LIBRARY_PATH
  ;;
hip)
  kokkos_flags+=(-DKokkos_ENABLE_HIP=ON -DKokkos_ARCH_VEGA908=ON -DCMAKE_CXX_COMPILER=hipcc)
  kernels_flags+=(-DCMAKE_CXX_COMPILER=hipcc)
  # Kokkos 3.4 knows gfx908 (MI100) but not gfx90a; naming the target also stops hipcc from
  # probing for a local GPU
  export HCC_AMDGPU_TARGET=gfx908
  ;;
esac

build=$cache/build-$version-$backend
rm -rf "$build" "$prefix"
log "building Kokkos $version ($backend) into $prefix"
cmake -S "$src/packages/kokkos" -B "$build/kokkos" -G Ninja "${kokkos_flags[@]}" \
  "-DCMAKE_INSTALL_PREFIX=$prefix/kokkos" >&2
cmake --build "$build/kokkos" -j "$jobs" >&2
cmake --install "$build/kokkos" >&2
log "building Kokkos Kernels $version ($backend)"
cmake -S "$src/packages/kokkos-kernels" -B "$build/kokkos-kernels" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_STANDARD=17 "-DKokkos_ROOT=$prefix/kokkos" "${kernels_flags[@]}" \
  "-DCMAKE_INSTALL_PREFIX=$prefix/kokkos-kernels" >&2
cmake --build "$build/kokkos-kernels" -j "$jobs" >&2
cmake --install "$build/kokkos-kernels" >&2
rm -rf "$build"
touch "$prefix/.complete"
echo "$prefix/kokkos;$prefix/kokkos-kernels"
