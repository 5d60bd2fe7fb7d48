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

namespace tensio::pair_kernel {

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
        for (int k = 0; k < end; ++k) {
          Vec<Dim> rij;
          const double r2 = separation(xi, x_j, row(k), rij);
          const bool inside = r2 < cutoff_squared;
          const double r = compat::sqrt(r2);
          f_row(k) = inside ? kernel.derivative_over_r(r) : 0.0;
          if (WithW) // (not if constexpr: CUDA's lambdas capture nothing first named there)
            w_row(k) = inside ? kernel.value(r) : 0.0;
        }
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
