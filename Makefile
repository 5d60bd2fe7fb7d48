# Tensio's front door: `make run` runs the main case with its plots and report, `make test`
# builds and runs every test. Both do their own set-up (cmake/bootstrap.sh: Debian packages and
# a Kokkos 3.4.01 built into ~/.cache/tensio, or the user's Kokkos_ROOT) and are idempotent.
# `make sanitize` builds and runs the tests (not the validation runs) and the scene fuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer, at -O1 -g1 (half the compile time of -O2 -g;
# the stack traces keep their lines); of the shear-wave decay's three kernels it runs the cubic
# spline's (the other two are the same code on another kernel, a minute each there), and of the
# nine tests on several MPI ranks the oscillating drop's on two and three ranks, the balanced
# force's and the empty ranks' (seconds to a minute each there; the other five are minutes, on
# the same code paths).
# `make cuda` and `make hip` build every target for a GPU backend; GPU_TESTS=OFF leaves out the
# tests (CI: the library and the tensio program are the code a GPU runs), and with it
# KERNELS="wendland_c2;spiky3" instantiates the solver for those kernels only
# (cmake/TensioKernels.cmake: each instance is minutes of nvcc or hipcc).
SHELL := /bin/bash
PRESET ?= openmp
JOBS ?= $(shell nproc)
OUT ?= results
MAIN_CASE ?= cases/oscillating_droplet.toml
BACKEND = $(firstword $(subst -, ,$(1)))
ifdef Kokkos_ROOT
export Kokkos_ROOT
endif
ifdef KokkosKernels_ROOT
export KokkosKernels_ROOT
endif

.PHONY: build test run sanitize cuda hip clean
FUZZ_SECONDS ?= 120
FUZZ_SEED ?= 1
GPU_TESTS ?= ON
KERNELS ?=
GPU_KERNELS = $(if $(KERNELS),-DTENSIO_KERNELS="$(KERNELS)",-UTENSIO_KERNELS)

build:
	@prefix="$$(cmake/bootstrap.sh $(call BACKEND,$(PRESET)))" && \
	  cmake --preset $(PRESET) -DCMAKE_PREFIX_PATH="$$prefix" >/dev/null && \
	  cmake --build --preset $(PRESET) -j $(JOBS)

test: build
	ctest --preset $(PRESET) -j $(JOBS)

run: build
	build/$(PRESET)/src/tensio run $(MAIN_CASE) --out $(OUT)/main --overwrite --set run.stage_timing=true
	/usr/bin/python3 tools/plot_run.py $(OUT)/main --movie
	@echo "make run: summary, report, plots and movie of $(MAIN_CASE) are in $(OUT)/main:"
	@echo "  $(OUT)/main/summary.json  $(OUT)/main/report.md  $(OUT)/main/plots/"
	@echo "  $(OUT)/main/particles.gif  $(OUT)/main/particles.xdmf (open in ParaView)"

sanitize:
	@prefix="$$(cmake/bootstrap.sh openmp)" && \
	  cmake --preset sanitize -DCMAKE_PREFIX_PATH="$$prefix" >/dev/null && \
	  cmake --build --preset sanitize -j $(JOBS)
	ctest --preset sanitize -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  build/sanitize/tests/fuzz_scene --seeds cases --seeds cases/stiff --seeds tests/data \
	  --corpus tests/fuzz/corpus --work build/sanitize/fuzz --seconds $(FUZZ_SECONDS) --seed $(FUZZ_SEED)

cuda:
	@prefix="$$(cmake/bootstrap.sh cuda)" && \
	  cmake --preset cuda -DCMAKE_PREFIX_PATH="$$prefix" -DTENSIO_BUILD_TESTS=$(GPU_TESTS) \
	    $(GPU_KERNELS) -DCMAKE_CXX_COMPILER="$${prefix%%;*}/bin/nvcc_wrapper" >/dev/null && \
	  cmake --build --preset cuda -j $(JOBS)

hip:
	@prefix="$$(cmake/bootstrap.sh hip)" && \
	  cmake --preset hip -DCMAKE_PREFIX_PATH="$$prefix" -DTENSIO_BUILD_TESTS=$(GPU_TESTS) \
	    $(GPU_KERNELS) >/dev/null && \
	  cmake --build --preset hip -j $(JOBS)

clean:
	rm -rf build
