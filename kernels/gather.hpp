#pragma once
// Reads of particle fields at the neighbours' indices inside a SIMD loop over a neighbour row
// (sum_over_pairs, kernels/neighbor_list.hpp). A View read through the kernel's closure keeps GCC
// from vectorising the loop: it reloads the View's pointer from the closure at every pair, and
// such loads cannot be gathered. A gather holds the pointer in a local, with the strides of the
// field's layout: compile-time where they are (a CPU's rows), so that the indices of the vector
// gathers stay 32-bit; the neighbour list's indices are ints.
#include "kernels/fields.hpp"

#include <cstddef>
#include <type_traits>

namespace tensio {

// The layouts whose strides the gathers know: a strided View is not one of the fields here.
template <class View>
constexpr bool known_layout = std::is_same_v<typename View::array_layout, Kokkos::LayoutRight> ||
                              std::is_same_v<typename View::array_layout, Kokkos::LayoutLeft>;

// A field of one value per particle (contiguous, as every rank-1 View of the layouts here is).
template <class T>
struct ScalarGather {
  const T* data;
  KOKKOS_INLINE_FUNCTION T operator()(int j) const { return data[j]; }
};

// A field of Dim values per particle: entry (j, d).
template <class T, int Dim, bool RowMajor>
struct RowGather {
  const T* data;
  int stride; // of the major index: used only for the column-major layout
  KOKKOS_INLINE_FUNCTION T operator()(int j, int d) const {
    if constexpr (RowMajor)
      return data[j * Dim + d];
    else
      return data[j + d * stride];
  }
};

template <class T, class... P>
KOKKOS_INLINE_FUNCTION ScalarGather<T> gather(const Kokkos::View<T*, P...>& view) {
  static_assert(known_layout<Kokkos::View<T*, P...>>, "a contiguous field");
  return {view.data()};
}
template <class T, int Dim, class... P>
KOKKOS_INLINE_FUNCTION auto gather(const Kokkos::View<T* [Dim], P...>& view) {
  static_assert(known_layout<Kokkos::View<T* [Dim], P...>>, "a field of rows or columns");
  constexpr bool row_major =
      std::is_same_v<typename Kokkos::View<T* [Dim], P...>::array_layout, Kokkos::LayoutRight>;
  return RowGather<T, Dim, row_major>{view.data(), static_cast<int>(view.stride_1())};
}

// The row of particle i of a neighbour list's index or of the pairs' kernel: its entry k is
// index(i, k). A row to read holds a const T.
template <class T, bool Contiguous>
struct ListRow {
  T* data;
  int stride;
  KOKKOS_INLINE_FUNCTION T& operator()(int k) const {
    // (a GPU's column-major rows: k n can pass 2^31 for large n)
    return data[Contiguous ? static_cast<std::ptrdiff_t>(k)
                           : static_cast<std::ptrdiff_t>(k) * stride];
  }
};
// Row i of a View of rows, to write (the pairs' kernel's stage).
template <class T, class... P>
KOKKOS_INLINE_FUNCTION auto row_of(const Kokkos::View<T**, P...>& view, int i) {
  static_assert(known_layout<Kokkos::View<T**, P...>>, "a list of rows or columns");
  constexpr bool contiguous =
      std::is_same_v<typename Kokkos::View<T**, P...>::array_layout, Kokkos::LayoutRight>;
  // (the row's start by its stride, not &view(i, 0), which a list of capacity 0 does not have;
  // on a GPU's layout the start is i itself)
  return ListRow<T, contiguous>{view.data() + static_cast<std::size_t>(i) * view.stride_0(),
                                static_cast<int>(view.stride_1())};
}
// Row i, to read.
template <class T, class... P>
KOKKOS_INLINE_FUNCTION auto gather_row(const Kokkos::View<T**, P...>& view, int i) {
  const auto row = row_of(view, i);
  constexpr bool contiguous =
      std::is_same_v<typename Kokkos::View<T**, P...>::array_layout, Kokkos::LayoutRight>;
  return ListRow<const T, contiguous>{row.data, row.stride};
}

} // namespace tensio
