#pragma once
// A small fixed-size vector and matrix for device code (no std:: containers in kernels).
#include "kernels/compat.hpp"

namespace tensio {

template <int Dim>
struct Vec {
  double c[Dim];

  KOKKOS_INLINE_FUNCTION static Vec zero() {
    Vec v;
    for (int d = 0; d < Dim; ++d)
      v.c[d] = 0.0;
    return v;
  }
  KOKKOS_INLINE_FUNCTION double& operator[](int d) { return c[d]; }
  KOKKOS_INLINE_FUNCTION double operator[](int d) const { return c[d]; }
  KOKKOS_INLINE_FUNCTION Vec& operator+=(const Vec& o) {
    for (int d = 0; d < Dim; ++d)
      c[d] += o.c[d];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Vec& operator-=(const Vec& o) {
    for (int d = 0; d < Dim; ++d)
      c[d] -= o.c[d];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION Vec& operator*=(double s) {
    for (int d = 0; d < Dim; ++d)
      c[d] *= s;
    return *this;
  }
};

template <int Dim>
KOKKOS_INLINE_FUNCTION Vec<Dim> operator+(Vec<Dim> a, const Vec<Dim>& b) {
  return a += b;
}
template <int Dim>
KOKKOS_INLINE_FUNCTION Vec<Dim> operator-(Vec<Dim> a, const Vec<Dim>& b) {
  return a -= b;
}
template <int Dim>
KOKKOS_INLINE_FUNCTION Vec<Dim> operator*(double s, Vec<Dim> a) {
  return a *= s;
}
template <int Dim>
KOKKOS_INLINE_FUNCTION double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s = 0.0;
  for (int d = 0; d < Dim; ++d)
    s += a.c[d] * b.c[d];
  return s;
}
template <int Dim>
KOKKOS_INLINE_FUNCTION double norm(const Vec<Dim>& a) {
  return compat::sqrt(dot(a, a));
}

// Reads row i of an (N, Dim) View into a Vec, and writes one back.
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION Vec<Dim> load(const View& v, int i) {
  Vec<Dim> r;
  for (int d = 0; d < Dim; ++d)
    r.c[d] = v(i, d);
  return r;
}
template <int Dim, class View>
KOKKOS_INLINE_FUNCTION void store(const View& v, int i, const Vec<Dim>& r) {
  for (int d = 0; d < Dim; ++d)
    v(i, d) = r.c[d];
}

} // namespace tensio
