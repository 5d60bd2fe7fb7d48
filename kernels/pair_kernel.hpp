#pragma once
// The pair_kernel stage: the smoothing kernel of every listed pair at the positions of a force
// evaluation, right after the binning,
//   W_ij (where the plan computes a colour) and F_ij = dW/dr / r (grad_i W_ij = F_ij r_ij),
// zero beyond r_c. The colour, the correction matrix, the normals, the curvature, the kernel delta
// and the momentum of that evaluation read them, and so does the continuity of the next step,
// which runs before the drift at the same positions and on the same list (src/core/plan.cpp). So
// a pair takes its square root and its division once a step, not once in each of those loops. The
// values are those the loops took themselves before, by the same expressions: their sums are
// bitwise the same.
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

#include <type_traits>

namespace tensio::pair_kernel {

// F_ij and (with WithW) W_ij of an entry at the squared distance r2: the kernel's expressions of
// r = sqrt(r2), selected to zero where r2 >= cutoff_squared. Both are taken for every entry, so
// that a loop of entries has no branch.
struct EntryValues {
  double f = 0.0;
  double w = 0.0;
};
template <bool WithW, int Dim, class Shape>
KOKKOS_INLINE_FUNCTION EntryValues entry_values(const smoothing::Kernel<Shape, Dim>& kernel,
                                                double r2, double cutoff_squared) {
  const double r = compat::sqrt(r2);
  const bool inside = r2 < cutoff_squared;
  EntryValues v;
  const double f_ij = kernel.derivative_over_r(r);
  v.f = inside ? f_ij : 0.0;
  if constexpr (WithW) {
    const double w_ij = kernel.value(r);
    v.w = inside ? w_ij : 0.0;
  }
  return v;
}

// The entries of a contiguous row whose r^2 f holds: f is overwritten with F_ij, and w (with
// WithW) gets W_ij. A loop of loads, square roots, divisions, selections and stores, which the
// compiler packs into vector instructions: SSE2's two lanes in the x86-64 baseline and, where the
// build clones it (TENSIO_HOST_CLONES, kernels/compat.hpp), AVX2's four on a processor that has
// them. Each value is the same expression of the same r^2, so the same bits in every lane.
template <bool WithW, int Dim, class Shape>
TENSIO_CLONED_FUNCTION void kernel_of_distances(const smoothing::Kernel<Shape, Dim>& kernel,
                                                double* f, double* w, int end,
                                                double cutoff_squared) {
  for (int k = 0; k < end; ++k) {
    const EntryValues v = entry_values<WithW>(kernel, f[k], cutoff_squared);
    if constexpr (WithW)
      w[k] = v.w;
    f[k] = v.f;
  }
}

// One row's pairs. A contiguous row (a CPU's) in two passes: the distances, gathered, into the
// row of F_ij, then kernel_of_distances, where one loop's gathers would keep it all scalar. A
// strided row (a GPU's thread per row, column-major) in one.
template <bool WithW, int Dim, class Shape, class Row, class Out, class X>
KOKKOS_INLINE_FUNCTION void row_values(const smoothing::Kernel<Shape, Dim>& kernel, const Row& row,
                                       const Out& f_row, const Out& w_row, const X& x_j,
                                       const Vec<Dim>& xi, int end, double cutoff_squared) {
  Vec<Dim> rij;
  if constexpr (std::is_same_v<PairValues::array_layout, Kokkos::LayoutRight>) {
    for (int k = 0; k < end; ++k)
      f_row(k) = separation(xi, x_j, row(k), rij);
    kernel_of_distances<WithW>(kernel, f_row.data, w_row.data, end, cutoff_squared);
  } else {
    for (int k = 0; k < end; ++k) {
      const EntryValues v =
          entry_values<WithW>(kernel, separation(xi, x_j, row(k), rij), cutoff_squared);
      f_row(k) = v.f;
      if constexpr (WithW)
        w_row(k) = v.w;
    }
  }
}

template <bool WithW, int Dim, class Shape>
void values_impl(const NeighborList& list, const smoothing::Kernel<Shape, Dim>& kernel,
                 const VectorField<Dim>& x, const PairKernel& pairs, int n) {
  const PairValues w = pairs.w, f = pairs.f;
  const double cutoff_squared = list.cutoff_squared;
  Kokkos::parallel_for(
      WithW ? "tensio::pair_kernel::values" : "tensio::pair_kernel::gradient", each_particle(n),
      KOKKOS_LAMBDA(const int i) {
        const auto x_j = gather(x);
        const auto row = gather_row(list.index, i);
        const auto f_row = row_of(f, i);
        const auto w_row = row_of(w, WithW ? i : 0); // (without w: an empty row, unwritten)
        const Vec<Dim> xi = load<Dim>(x, i);
        const int end = list.count(i);
        row_values<WithW>(kernel, row, f_row, w_row, x_j, xi, end, cutoff_squared);
      });
}

// Sizes the pairs' Views to hold the list's index (w only where with_w; empty otherwise) and
// fills them for the rows of the n particles. A View is reallocated only when the list has
// outgrown it, the old one released first: the rows are read by the View's own strides, so a
// larger one serves (the owned count of a rank changes at most rebuilds).
template <int Dim, class Shape>
void values(const NeighborList& list, const smoothing::Kernel<Shape, Dim>& kernel,
            const VectorField<Dim>& x, bool with_w, PairKernel& pairs, int n) {
  const auto sized = [&](PairValues& view, const char* label) {
    if (view.extent(0) >= list.index.extent(0) && view.extent(1) >= list.index.extent(1))
      return;
    view = PairValues();
    view = PairValues(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)),
                      list.index.extent(0), list.index.extent(1));
  };
  sized(pairs.f, "tensio::pair_kernel::f");
  if (with_w) {
    sized(pairs.w, "tensio::pair_kernel::w");
    values_impl<true>(list, kernel, x, pairs, n);
  } else {
    pairs.w = PairValues();
    values_impl<false>(list, kernel, x, pairs, n);
  }
}

} // namespace tensio::pair_kernel
