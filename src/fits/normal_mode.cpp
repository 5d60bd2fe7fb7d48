// The characteristic equation of the viscous normal mode (normal_mode.hpp). Lengths in R, times
// in sqrt(rho R^3 / sigma), so that the viscosity is the Ohnesorge number Oh = mu / sqrt(rho
// sigma R). The mode e^(s t) of the deformation r = R + eta Y_n has the velocity
// u = grad phi + (the vortical part), phi = A r^n Y_n, the pressure p = -s phi, and the vortical
// part from psi = B f_n(q r) Y_n with q^2 = s / Oh: in 2D the stream function (u_r = psi_theta /
// r, u_theta = -psi_r) with f_n = I_n; in 3D the poloidal field curl curl (r psi) with f_n = i_n,
// the modified spherical Bessel function. With r_n = q f_n'(q) / f_n(q) and B scaled by f_n(q),
// the three conditions at r = 1 are, in 2D,
//   kinematic       n A + n B - s eta = 0
//   normal stress   (s + 2 Oh n (n - 1)) A + 2 Oh n (r_n - 1) B + (n^2 - 1) eta = 0
//   shear stress    2 n (n - 1) A + (q^2 + 2 n^2 - 2 r_n) B = 0
// and in 3D
//   kinematic       n A + n (n + 1) B - s eta = 0
//   normal stress   (s + 2 Oh n (n - 1)) A + 2 Oh n (n + 1) (r_n - 1) B + (n - 1)(n + 2) eta = 0
//   shear stress    2 (n - 1) A + (q^2 + 2 (n^2 + n - 1) - 2 r_n) B = 0;
// the mode is a root of their determinant. Without viscosity (B = 0) it gives s^2 = -n (n^2 - 1)
// (2D) and -n (n - 1)(n + 2) (3D), Rayleigh's omega0^2. The determinant is even in q, so the
// branch of the square root does not matter. r_n comes from the continued fraction of
// I_(v+1) / I_v (modified Lentz), with v = n in 2D and n + 1/2 in 3D:
// q I_v'(q) / I_v(q) = v + q I_(v+1) / I_v, and q i_n' / i_n = that - 1/2.
#include "fits/normal_mode.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <complex>

namespace tensio {
namespace {

using Complex = std::complex<double>;

// I_(v+1)(z) / I_v(z) = 1 / (2 (v + 1) / z + 1 / (2 (v + 2) / z + ...)), modified Lentz.
Complex bessel_i_ratio(double v, Complex z) {
  constexpr double tiny = 1e-300;
  Complex f = tiny, c = f, d = 0.0;
  for (int k = 1; k < 100000; ++k) {
    const Complex b = 2.0 * (v + k) / z;
    d = b + d;
    if (std::abs(d) < tiny)
      d = tiny;
    c = b + 1.0 / c;
    if (std::abs(c) < tiny)
      c = tiny;
    d = 1.0 / d;
    const Complex delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-15)
      break;
  }
  return f;
}

Complex characteristic(int dimension, int n, double oh, Complex s) {
  const Complex q = std::sqrt(s / oh);
  const double m = n;
  Eigen::Matrix3cd a;
  if (dimension == 2) {
    const Complex r = m + q * bessel_i_ratio(m, q);
    a << m, m, -s,                                                           //
        s + 2.0 * oh * m * (m - 1.0), 2.0 * oh * m * (r - 1.0), m * m - 1.0, //
        2.0 * m * (m - 1.0), q * q + 2.0 * m * m - 2.0 * r, 0.0;
  } else {
    const Complex r = m + q * bessel_i_ratio(m + 0.5, q);
    a << m, m * (m + 1.0), -s, //
        s + 2.0 * oh * m * (m - 1.0), 2.0 * oh * m * (m + 1.0) * (r - 1.0),
        (m - 1.0) * (m + 2.0), //
        2.0 * (m - 1.0), q * q + 2.0 * (m * m + m - 1.0) - 2.0 * r, 0.0;
  }
  return a.determinant();
}

} // namespace

NormalMode viscous_normal_mode(int dimension, int n, double radius, double rho, double sigma,
                               double mu) {
  const double m = n;
  const double shape = dimension == 2 ? m * (m * m - 1.0) : m * (m - 1.0) * (m + 2.0);
  const double lamb = dimension == 2 ? 2.0 * m * (m - 1.0) : (m - 1.0) * (2.0 * m + 1.0);
  const double time = std::sqrt(rho * radius * radius * radius / sigma);
  const double oh = mu / std::sqrt(rho * sigma * radius);
  NormalMode mode;
  if (oh <= 0.0) {
    mode.angular_frequency = std::sqrt(shape) / time;
    mode.converged = true;
    return mode;
  }
  Complex s(-lamb * oh, std::sqrt(shape));
  for (int k = 0; k < 100; ++k) {
    const Complex f = characteristic(dimension, n, oh, s);
    const Complex h = 1e-7 * std::abs(s);
    const Complex step = f * h / (characteristic(dimension, n, oh, s + h) - f);
    s -= step;
    if (!std::isfinite(s.real()) || !std::isfinite(s.imag()))
      return mode;
    if (std::abs(step) < 1e-13 * std::abs(s)) {
      // an overdamped mode's roots are real: their imaginary part is round-off
      mode.converged = s.imag() > 1e-8 * std::abs(s) && s.real() < 0.0;
      break;
    }
  }
  if (mode.converged) {
    mode.decay_rate = -s.real() / time;
    mode.angular_frequency = s.imag() / time;
  }
  return mode;
}

} // namespace tensio
