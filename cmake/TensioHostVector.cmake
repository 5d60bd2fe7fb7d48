# TENSIO_NATIVE=ON makes the host backends' neighbour loops SIMD loops (TENSIO_SIMD_SUM,
# kernels/compat.hpp; sum_over_pairs, kernels/neighbor_list.hpp): each particle's row is summed in
# vector lanes. They pay only with this processor's own vectors and gathers (on the AMD EPYC of
# bench/results/cpu/simd.md, 1.4 times the step with AVX-512 gathers in 256-bit vectors; with
# SSE2's two lanes and emulated gathers they are slower than scalar code), so the build targets
# the building machine's processor. The flags keep every other result that of a generic x86-64
# build: no contraction into fused multiply-adds (-ffp-contract=off); -fopenmp-simd honours the
# loops' pragmas on the Serial backend too; 256-bit vectors measured faster than 512-bit ones (a
# shorter scalar remainder of a row). Off by default: the lanes sum a row in another order than
# the row's, and the entries of a Verlet skin's list beyond r_c (summed as zeros) shift the pairs
# between lanes, so results change in their last bits with the skin, and marginal runs can end
# otherwise (README.md, "Building by hand").
option(TENSIO_NATIVE "Vectorise the host backends' neighbour loops for this machine's processor" OFF)
#
# Every host build by GCC or Clang (TENSIO_NATIVE or not) takes -fno-math-errno and
# -fno-trapping-math: with them, a loop of element-wise square roots, divisions and selections
# (the pair_kernel stage's second pass, kernels/pair_kernel.hpp) is packed into SSE2's two lanes
# (without them GCC keeps sqrt's errno branch and will not divide for an entry that a selection
# then discards; bench/results/cpu/pair_kernel_simd.md). Neither changes a value: IEEE square
# roots and divisions round the same in a vector, nothing reads errno or the floating-point
# exception flags, and the sums keep their order (no -fassociative-math).
# On x86-64 (but with TENSIO_NATIVE, which targets this processor itself), where the compiler
# clones a function template, that loop is also cloned for AVX2 (TENSIO_HOST_CLONES,
# kernels/compat.hpp): AVX2 without FMA, the processor choosing when the program loads, so a
# build still runs on any x86-64, bitwise alike.
if(_tensio_backend MATCHES "^(SERIAL|OPENMP)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tensio_kernels INTERFACE -fno-math-errno -fno-trapping-math)
  if(NOT TENSIO_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    # a function template cloned, as the stage's is: GCC on glibc takes it; Clang (to 19 at
    # least) does not clone templates, and targets without ifuncs (Mach-O, musl) none
    include(CheckCXXSourceCompiles)
    check_cxx_source_compiles("
      template <int N> __attribute__((target_clones(\"avx2\", \"default\"))) int f(int x) {
        return N * x;
      }
      int main() { return f<2>(0); }" TENSIO_HAS_TEMPLATE_CLONES)
    if(TENSIO_HAS_TEMPLATE_CLONES)
      target_compile_definitions(tensio_kernels INTERFACE TENSIO_HOST_CLONES=1)
    endif()
  endif()
endif()
if(TENSIO_NATIVE AND _tensio_backend MATCHES "^(SERIAL|OPENMP)$" AND
   CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native TENSIO_HAS_MARCH_NATIVE)
  if(NOT TENSIO_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "TENSIO_NATIVE=ON: ${CMAKE_CXX_COMPILER} does not take -march=native")
  endif()
  target_compile_options(tensio_kernels INTERFACE -march=native -mprefer-vector-width=256
                         -ffp-contract=off -fopenmp-simd)
  # No peeling of a row's first pairs to align its loads: the peel would depend on where the
  # row starts in memory, so on the particle's index, and a sum would differ between ranks.
  check_cxx_compiler_flag(--param=vect-max-peeling-for-alignment=0 TENSIO_HAS_NO_PEELING)
  if(TENSIO_HAS_NO_PEELING)
    target_compile_options(tensio_kernels INTERFACE --param=vect-max-peeling-for-alignment=0)
  endif()
  target_compile_definitions(tensio_kernels INTERFACE TENSIO_SIMD_LOOPS=1)
  message(STATUS "Tensio: neighbour loops vectorised for this processor (TENSIO_NATIVE)")
elseif(TENSIO_NATIVE)
  message(STATUS "Tensio: TENSIO_NATIVE applies to the Serial and OpenMP backends, built by GCC "
                 "or Clang, only")
endif()
