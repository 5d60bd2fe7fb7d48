// Kernel normalisation (the integral of W is 1), gradient = derivative, and the gradient scale
// that makes the lattice sum of a linear field's gradient exact (kernel.normalise_gradient), in 2D
// and 3D.
#include "core/gradient_normalisation.hpp"
#include "kernels/matrix.hpp"
#include "kernels/smoothing_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

namespace {

using namespace tensio;

// 8-point Gauss-Legendre on [a, b]: exact for polynomials of degree <= 15. Every kernel is a
// polynomial of degree <= 5 on each unit interval of q, so the integral is exact to round-off.
template <class F>
double gauss_legendre(F f, double a, double b) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                              0.1012285362903763};
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double s = 0.0;
  for (int k = 0; k < 4; ++k)
    s += w[k] * (f(mid - half * x[k]) + f(mid + half * x[k]));
  return s * half;
}

template <class Shape, int Dim>
struct Case {
  using shape = Shape;
  static constexpr int dim = Dim;
};

template <class C>
class SmoothingKernel : public ::testing::Test {};

using Cases = ::testing::Types<Case<smoothing::CubicSpline, 2>, Case<smoothing::CubicSpline, 3>,
                               Case<smoothing::WendlandC2, 2>, Case<smoothing::WendlandC2, 3>,
                               Case<smoothing::QuinticSpline, 2>, Case<smoothing::QuinticSpline, 3>,
                               Case<smoothing::Spiky3, 2>, Case<smoothing::Spiky3, 3>>;
TYPED_TEST_SUITE(SmoothingKernel, Cases);

TYPED_TEST(SmoothingKernel, IntegratesToOne) {
  constexpr int Dim = TypeParam::dim;
  const double h = 2.5e-4;
  const smoothing::Kernel<typename TypeParam::shape, Dim> kernel(h);
  const auto radial = [&](double r) {
    return kernel.value(r) * (Dim == 2 ? 2.0 * tensio::pi * r : 4.0 * tensio::pi * r * r);
  };
  double integral = 0.0;
  for (int piece = 0; piece < static_cast<int>(TypeParam::shape::support); ++piece)
    integral += gauss_legendre(radial, piece * h, (piece + 1) * h);
  EXPECT_NEAR(integral, 1.0, 1e-10);
}

TYPED_TEST(SmoothingKernel, CompactSupportAndPositive) {
  constexpr int Dim = TypeParam::dim;
  const double h = 1.0;
  const smoothing::Kernel<typename TypeParam::shape, Dim> kernel(h);
  EXPECT_DOUBLE_EQ(kernel.support_radius, TypeParam::shape::support * h);
  EXPECT_EQ(kernel.value(kernel.support_radius), 0.0);
  EXPECT_EQ(kernel.derivative(kernel.support_radius), 0.0);
  for (double q = 0.0; q < TypeParam::shape::support; q += 0.01) {
    EXPECT_GT(kernel.value(q * h), 0.0) << "q = " << q;
    EXPECT_LE(kernel.derivative(q * h), 0.0) << "q = " << q;
  }
}

TYPED_TEST(SmoothingKernel, DerivativeMatchesFiniteDifference) {
  constexpr int Dim = TypeParam::dim;
  const double h = 3.0e-4;
  const smoothing::Kernel<typename TypeParam::shape, Dim> kernel(h);
  const double scale = std::fabs(kernel.derivative(0.5 * h)) + std::fabs(kernel.derivative(h));
  for (double q = 0.013; q < TypeParam::shape::support - 0.01; q += 0.0371) {
    const double r = q * h, e = 1e-6 * h;
    const double difference = (kernel.value(r + e) - kernel.value(r - e)) / (2.0 * e);
    EXPECT_NEAR(kernel.derivative(r), difference, 1e-7 * scale) << "q = " << q;
  }
}

TYPED_TEST(SmoothingKernel, GradientIsDerivativeAlongSeparation) {
  constexpr int Dim = TypeParam::dim;
  const double h = 1.0e-3;
  const smoothing::Kernel<typename TypeParam::shape, Dim> kernel(h);
  Vec<Dim> rij;
  for (int d = 0; d < Dim; ++d)
    rij[d] = (0.3 + 0.2 * d) * h;
  const double r = norm(rij);
  const Vec<Dim> g = kernel.gradient(rij, r);
  for (int d = 0; d < Dim; ++d)
    EXPECT_NEAR(g[d], kernel.derivative(r) * rij[d] / r, 1e-12 * std::fabs(kernel.derivative(r)));
  // grad_i W_ij points from i towards j: against r_ij = r_i - r_j
  EXPECT_LT(dot(g, rij), 0.0);
}

// sum_j V_j (r_j - r_i) (x) grad W_ij over the Cartesian lattice of spacing dx about a particle:
// I for an SPH gradient exact on linear fields.
template <class Shape, int Dim>
Mat<Dim> lattice_moment(const smoothing::Kernel<Shape, Dim>& kernel, double dx) {
  Mat<Dim> m = Mat<Dim>::zero();
  for (int a = -6; a <= 6; ++a)
    for (int b = -6; b <= 6; ++b)
      for (int c = Dim == 3 ? -6 : 0; c <= (Dim == 3 ? 6 : 0); ++c) {
        Vec<Dim> rij; // r_i - r_j, with r_i at the origin
        const int k[3] = {a, b, c};
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          rij[d] = -k[d] * dx;
          r2 += rij[d] * rij[d];
        }
        const double r = std::sqrt(r2);
        if (r > 0.0 && r < kernel.support_radius)
          m.add_outer(-std::pow(dx, Dim) * rij, kernel.gradient(rij, r));
      }
  return m;
}

TYPED_TEST(SmoothingKernel, NormalisedGradientIsExactForALinearFieldOnTheLattice) {
  using Shape = typename TypeParam::shape;
  constexpr int Dim = TypeParam::dim;
  const double dx = 1e-4, support_over_dx = 3.0;
  const smoothing::Kernel<Shape, Dim> kernel(support_over_dx * dx / Shape::support);
  const double g = lattice_gradient_scale<Dim, Shape>(kernel, dx);
  const Mat<Dim> plain = lattice_moment(kernel, dx);
  const Mat<Dim> scaled = lattice_moment(kernel.with_gradient_scale(g), dx);
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) {
      EXPECT_NEAR(scaled.a[r][c], r == c ? 1.0 : 0.0, 1e-12) << r << ", " << c;
      EXPECT_NEAR(plain.a[r][c], r == c ? 1.0 / g : 0.0, 1e-12) << r << ", " << c;
    }
  EXPECT_DOUBLE_EQ(kernel.with_gradient_scale(g).value(0.5 * dx), kernel.value(0.5 * dx))
      << "W itself is not scaled";
  // spiky3's gradient does not vanish at r = 0: its lattice sum is short at every resolution
  // (an independent sum: 0.962751 in 2D and 0.989560 in 3D); the smooth kernels are within 1.1 %
  // (the cubic spline in 3D: 1.0 %; the quintic: 0.1 %).
  if (std::is_same_v<Shape, smoothing::Spiky3>)
    EXPECT_NEAR(1.0 / g, Dim == 2 ? 0.962751 : 0.989560, 1e-6);
  else
    EXPECT_NEAR(g, 1.0, 0.011);
}

} // namespace
