// The viscous normal mode of a free drop (fits/normal_mode.hpp) against its limits: Rayleigh's
// frequency without viscosity, Lamb's decay rate at a small viscosity, the plane capillary wave's
// exact root at a high mode (Lamb 1932, section 349), the root of the same characteristic
// equations found with other numerics (mpmath, 30 digits) at the small oscillating drop's
// viscosity, and no oscillating root where the mode is overdamped.
#include "fits/normal_mode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace {

using tensio::NormalMode;
using tensio::viscous_normal_mode;

// omega0^2 of Rayleigh and Lamb's decay rate, in units of R = rho = sigma = 1
double rayleigh(int dimension, int n) {
  return dimension == 2 ? n * (n * n - 1.0) : n * (n - 1.0) * (n + 2.0);
}
double lamb(int dimension, int n) {
  return dimension == 2 ? 2.0 * n * (n - 1.0) : (n - 1.0) * (2.0 * n + 1.0);
}

// The plane capillary wave of wave number k on deep liquid of kinematic viscosity nu, omega0^2 =
// sigma k^3 / rho: (s + 2 nu k^2)^2 + omega0^2 = 4 nu^2 k^4 sqrt(1 + s / (nu k^2)) (Lamb 1932,
// section 349), by Newton's method from Lamb's s = -2 nu k^2 + i omega0.
std::complex<double> plane_wave(double k, double omega0, double nu) {
  using C = std::complex<double>;
  const auto f = [&](C s) {
    return (s + 2.0 * nu * k * k) * (s + 2.0 * nu * k * k) + omega0 * omega0 -
           4.0 * nu * nu * k * k * k * k * std::sqrt(1.0 + s / (nu * k * k));
  };
  C s(-2.0 * nu * k * k, omega0);
  for (int i = 0; i < 100; ++i) {
    const C h = 1e-7 * std::abs(s);
    const C step = f(s) * h / (f(s + h) - f(s));
    s -= step;
    if (std::abs(step) < 1e-14 * std::abs(s))
      break;
  }
  return s;
}

TEST(NormalMode, WithoutViscosityIsRayleighs) {
  for (int d : {2, 3}) {
    const NormalMode m = viscous_normal_mode(d, 2, 1.7e-3, 1000.0, 0.072, 0.0);
    ASSERT_TRUE(m.converged);
    EXPECT_EQ(m.decay_rate, 0.0);
    EXPECT_NEAR(m.angular_frequency, std::sqrt(rayleigh(d, 2) * 0.072 / (1000.0 * 4.913e-9)),
                1e-12 * m.angular_frequency);
  }
}

TEST(NormalMode, SmallViscosityGivesLambsDecay) {
  // Oh = 1e-6: the vortical surface layer's share, of order sqrt(Oh), is 0.05 %
  for (int d : {2, 3})
    for (int n : {2, 3, 4}) {
      const NormalMode m = viscous_normal_mode(d, n, 1.0, 1.0, 1.0, 1e-6);
      ASSERT_TRUE(m.converged) << d << "D, n = " << n;
      EXPECT_NEAR(m.decay_rate / (lamb(d, n) * 1e-6), 1.0, 2e-3) << d << "D, n = " << n;
      EXPECT_NEAR(m.angular_frequency / std::sqrt(rayleigh(d, n)), 1.0, 1e-5);
      EXPECT_LT(m.decay_rate, lamb(d, n) * 1e-6); // the layer takes from the damping
    }
}

TEST(NormalMode, HighModeIsThePlaneCapillaryWave) {
  // a high mode of a drop sees its surface as flat: k = n / R, omega0^2 = sigma k^3 / rho; the
  // surface layer's reduction of the damping, 1 - gamma / (2 nu k^2) (5 % here), agrees to the
  // curvature's order 1 / n
  const double nu = 1e-3;
  for (int d : {2, 3}) {
    const int n = 40;
    const NormalMode m = viscous_normal_mode(d, n, 1.0, 1.0, 1.0, nu);
    ASSERT_TRUE(m.converged);
    const std::complex<double> plane = plane_wave(n, std::pow(n, 1.5), nu);
    const double k2 = double(n) * n;
    const double drop_layer = 1.0 - m.decay_rate / (lamb(d, n) * nu);
    const double plane_layer = 1.0 + plane.real() / (2.0 * nu * k2);
    EXPECT_GT(plane_layer, 0.04);
    EXPECT_NEAR(drop_layer, plane_layer, 0.05 * plane_layer) << d << "D";
  }
}

TEST(NormalMode, SmallOscillatingDropsRoot) {
  // cases/oscillating_small.toml: R = 1.7 mm, rho 1000, sigma 0.072, mu 0.003 (Oh = 0.00857).
  // The same equations solved with mpmath give gamma = 0.957269 x Lamb's 4 nu / R^2 and omega =
  // 0.999353 omega0 in 2D, and 0.952281 x 5 nu / R^2, 0.999248 omega0 in 3D.
  const double R = 1.7e-3, rho = 1000.0, sigma = 0.072, mu = 0.003, nu = mu / rho;
  const double omega_scale = std::sqrt(sigma / (rho * R * R * R));
  const NormalMode disk = viscous_normal_mode(2, 2, R, rho, sigma, mu);
  const NormalMode ball = viscous_normal_mode(3, 2, R, rho, sigma, mu);
  ASSERT_TRUE(disk.converged);
  ASSERT_TRUE(ball.converged);
  EXPECT_NEAR(disk.decay_rate / (4.0 * nu / (R * R)), 0.957269, 2e-6);
  EXPECT_NEAR(disk.angular_frequency / (std::sqrt(6.0) * omega_scale), 0.999353, 2e-6);
  EXPECT_NEAR(ball.decay_rate / (5.0 * nu / (R * R)), 0.952281, 2e-6);
  EXPECT_NEAR(ball.angular_frequency / (std::sqrt(8.0) * omega_scale), 0.999248, 2e-6);
}

TEST(NormalMode, OverdampedModeHasNoOscillatingRoot) {
  // the critical Oh of mode 2 (found by continuation with mpmath): 0.8451 in 2D, 0.7665 in 3D;
  // above it the roots are real, and Newton's real limit is not an oscillation
  EXPECT_TRUE(viscous_normal_mode(2, 2, 1.0, 1.0, 1.0, 0.8).converged);
  EXPECT_TRUE(viscous_normal_mode(3, 2, 1.0, 1.0, 1.0, 0.7).converged);
  for (double oh : {0.9, 2.0, 100.0})
    EXPECT_FALSE(viscous_normal_mode(2, 2, 1.0, 1.0, 1.0, oh).converged) << "2D, Oh = " << oh;
  for (double oh : {0.8, 2.0, 100.0})
    EXPECT_FALSE(viscous_normal_mode(3, 2, 1.0, 1.0, 1.0, oh).converged) << "3D, Oh = " << oh;
}

} // namespace
