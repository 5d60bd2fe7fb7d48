#pragma once
// A small dense Dim x Dim matrix for device code, with the closed-form inverse of the
// correction matrix (methods.md, step 2).
#include "kernels/vec.hpp"

namespace tensio {

template <int Dim>
struct Mat {
  double a[Dim][Dim];

  KOKKOS_INLINE_FUNCTION static Mat zero() {
    Mat m;
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c)
        m.a[r][c] = 0.0;
    return m;
  }
  KOKKOS_INLINE_FUNCTION static Mat identity() {
    Mat m = zero();
    for (int r = 0; r < Dim; ++r)
      m.a[r][r] = 1.0;
    return m;
  }
  // m += u (x) w, (u (x) w)_rc = u_r w_c
  KOKKOS_INLINE_FUNCTION void add_outer(const Vec<Dim>& u, const Vec<Dim>& w) {
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c)
        a[r][c] += u[r] * w[c];
  }
  KOKKOS_INLINE_FUNCTION Vec<Dim> operator*(const Vec<Dim>& v) const {
    Vec<Dim> r = Vec<Dim>::zero();
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j)
        r[i] += a[i][j] * v[j];
    return r;
  }
  KOKKOS_INLINE_FUNCTION double determinant() const {
    if constexpr (Dim == 2)
      return a[0][0] * a[1][1] - a[0][1] * a[1][0];
    else
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
             a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  }
  // The inverse by the adjugate; the caller checks the determinant first.
  KOKKOS_INLINE_FUNCTION Mat inverse(double det) const {
    Mat m;
    const double s = 1.0 / det;
    if constexpr (Dim == 2) {
      m.a[0][0] = s * a[1][1];
      m.a[0][1] = -s * a[0][1];
      m.a[1][0] = -s * a[1][0];
      m.a[1][1] = s * a[0][0];
    } else {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
          m.a[r][c] = s * (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]);
        }
    }
    return m;
  }
};

// The entries (a, b) with a <= b of a symmetric Dim x Dim matrix, row by row: entry e of the
// Dim (Dim + 1) / 2 is (upper_row(e), upper_column(e)).
template <int Dim>
KOKKOS_INLINE_FUNCTION constexpr int upper_row(int e) {
  return e < Dim ? 0 : (e < 2 * Dim - 1 ? 1 : 2);
}
template <int Dim>
KOKKOS_INLINE_FUNCTION constexpr int upper_column(int e) {
  return e < Dim ? e : (e < 2 * Dim - 1 ? e - Dim + 1 : 2);
}

template <int Dim, class View>
KOKKOS_INLINE_FUNCTION Mat<Dim> load_matrix(const View& v, int i) {
  Mat<Dim> m;
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c)
      m.a[r][c] = v(i, r, c);
  return m;
}
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION void store_matrix(const View& v, int i, const Mat<Dim>& m) {
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c)
      v(i, r, c) = m.a[r][c];
}

} // namespace tensio
