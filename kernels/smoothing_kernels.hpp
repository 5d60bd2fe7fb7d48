#pragma once
// Smoothing kernels W(r, h) = sigma_d / h^d * w(q), q = r / h, with compact support r_c = support *
// h. Shapes and normalisation constants are the table "Kernels" of methods.md.
#include "kernels/constants.hpp"
#include "kernels/kernel_table.hpp"
#include "kernels/vec.hpp"

namespace tensio::smoothing {

struct CubicSpline {
  static constexpr const char* name = kernel_table[0].name;
  static constexpr double support = kernel_table[0].support;
  static constexpr double sigma2 = 10.0 / (7.0 * pi);
  static constexpr double sigma3 = 1.0 / pi;
  KOKKOS_INLINE_FUNCTION static double w(double q) {
    if (q < 1.0)
      return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double s = 2.0 - q;
      return 0.25 * s * s * s;
    }
    return 0.0;
  }
  KOKKOS_INLINE_FUNCTION static double dw(double q) {
    if (q < 1.0)
      return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double s = 2.0 - q;
      return -0.75 * s * s;
    }
    return 0.0;
  }
};

struct WendlandC2 {
  static constexpr const char* name = kernel_table[1].name;
  static constexpr double support = kernel_table[1].support;
  static constexpr double sigma2 = 7.0 / (4.0 * pi);
  static constexpr double sigma3 = 21.0 / (16.0 * pi);
  KOKKOS_INLINE_FUNCTION static double w(double q) {
    if (q >= 2.0)
      return 0.0;
    const double s = 1.0 - 0.5 * q;
    return s * s * s * s * (2.0 * q + 1.0);
  }
  KOKKOS_INLINE_FUNCTION static double dw(double q) {
    if (q >= 2.0)
      return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * q * s * s * s;
  }
};

struct QuinticSpline {
  static constexpr const char* name = kernel_table[2].name;
  static constexpr double support = kernel_table[2].support;
  static constexpr double sigma2 = 7.0 / (478.0 * pi);
  static constexpr double sigma3 = 1.0 / (120.0 * pi);
  KOKKOS_INLINE_FUNCTION static double pow5(double s) { return s * s * s * s * s; }
  KOKKOS_INLINE_FUNCTION static double pow4(double s) { return s * s * s * s; }
  KOKKOS_INLINE_FUNCTION static double w(double q) {
    double r = 0.0;
    if (q < 3.0)
      r += pow5(3.0 - q);
    if (q < 2.0)
      r -= 6.0 * pow5(2.0 - q);
    if (q < 1.0)
      r += 15.0 * pow5(1.0 - q);
    return r;
  }
  KOKKOS_INLINE_FUNCTION static double dw(double q) {
    double r = 0.0;
    if (q < 3.0)
      r -= 5.0 * pow4(3.0 - q);
    if (q < 2.0)
      r += 30.0 * pow4(2.0 - q);
    if (q < 1.0)
      r -= 75.0 * pow4(1.0 - q);
    return r;
  }
};

// The paper's "Spike 3" kernel: its gradient stays finite as r -> 0, which resists pairing.
struct Spiky3 {
  static constexpr const char* name = kernel_table[3].name;
  static constexpr double support = kernel_table[3].support;
  static constexpr double sigma2 = 10.0 / (243.0 * pi);
  static constexpr double sigma3 = 5.0 / (243.0 * pi);
  KOKKOS_INLINE_FUNCTION static double w(double q) {
    if (q >= 3.0)
      return 0.0;
    const double s = 3.0 - q;
    return s * s * s;
  }
  KOKKOS_INLINE_FUNCTION static double dw(double q) {
    if (q >= 3.0)
      return 0.0;
    const double s = 3.0 - q;
    return -3.0 * s * s;
  }
};

// A kernel shape bound to a dimension and a smoothing length; trivially copyable into kernels.
template <class Shape, int Dim>
struct Kernel {
  static_assert(Dim == 2 || Dim == 3, "Tensio is 2D or 3D");
  double h = 1.0;
  double inv_h = 1.0;
  double norm = 1.0;          // sigma_d / h^d
  double gradient_norm = 1.0; // norm, times the lattice's gradient scale when one is set
  double support_radius = Shape::support;

  Kernel() = default;
  explicit Kernel(double smoothing_length)
      : h(smoothing_length), inv_h(1.0 / smoothing_length),
        norm((Dim == 2 ? Shape::sigma2 : Shape::sigma3) / (Dim == 2 ? h * h : h * h * h)),
        gradient_norm(norm), support_radius(Shape::support * smoothing_length) {}

  // The same kernel with its gradient scaled by g (core/gradient_normalisation.hpp).
  Kernel with_gradient_scale(double g) const {
    Kernel k = *this;
    k.gradient_norm = norm * g;
    return k;
  }

  // W(r, h)
  KOKKOS_INLINE_FUNCTION double value(double r) const { return norm * Shape::w(r * inv_h); }
  // dW/dr (negative inside the support)
  KOKKOS_INLINE_FUNCTION double derivative(double r) const {
    return gradient_norm * inv_h * Shape::dw(r * inv_h);
  }
  // F_ij = dW/dr / r (r > 0): grad_i W_ij = F_ij r_ij, the factor of r_ij in the pair terms
  KOKKOS_INLINE_FUNCTION double derivative_over_r(double r) const { return derivative(r) / r; }
  // grad_i W_ij = dW/dr * r_ij / r, with r_ij = r_i - r_j and r > 0.
  KOKKOS_INLINE_FUNCTION Vec<Dim> gradient(const Vec<Dim>& rij, double r) const {
    return derivative_over_r(r) * rij;
  }
};

} // namespace tensio::smoothing
