// sessile_shape (sessile_shape.hpp): the Young-Laplace profile integrated from the apex in arc
// length by classical Runge-Kutta, the apex curvature found by bisection on its logarithm.
#include "scene/sessile_shape.hpp"

#include "kernels/constants.hpp"
#include "scene/spherical_cap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tensio {

namespace {

using State = std::array<double, 4>; // x, d, psi, size enclosed

// A profile is at most this many steps of a 250th of min(1 / b, l_c): 400 l_c long, so that
// the reader's shooting of a pathological puddle ends within seconds; one that needs more is
// not shot.
constexpr long max_steps = 100000;

struct Profile {
  int dimension;
  double apex_curvature;
  double gravity_term; // 1 / l_c^2, 0 without gravity

  State rate(const State& y) const {
    const double x = y[0], d = y[1], psi = y[2];
    const double bend = dimension == 2
                            ? apex_curvature + d * gravity_term
                            : 2.0 * apex_curvature + d * gravity_term - std::sin(psi) / x;
    const double enclosed = dimension == 2 ? 2.0 * x : pi * x * x;
    return {std::cos(psi), std::sin(psi), bend, enclosed * std::sin(psi)};
  }

  State step(const State& y, double h) const {
    auto at = [&](const State& k, double f) {
      State z;
      for (std::size_t i = 0; i < 4; ++i)
        z[i] = y[i] + f * h * k[i];
      return z;
    };
    const State k1 = rate(y), k2 = rate(at(k1, 0.5)), k3 = rate(at(k2, 0.5)),
                k4 = rate(at(k3, 1.0));
    State z;
    for (std::size_t i = 0; i < 4; ++i)
      z[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return z;
  }

  // The profile down to the contact line psi = theta; valid = false if psi turns back.
  SessileShape trace(double theta) const {
    const double b = apex_curvature;
    const double scale =
        gravity_term > 0.0 ? std::min(1.0 / b, 1.0 / std::sqrt(gravity_term)) : 1.0 / b;
    const double h = scale / 250.0;
    // 3D starts a small arc off the axis, where sin(psi) / x is 0 / 0, on the apex's sphere.
    const double s0 = dimension == 2 ? 0.0 : 1e-6 * scale;
    State y{s0, 0.5 * b * s0 * s0, b * s0, dimension == 2 ? 0.0 : 0.25 * pi * b * std::pow(s0, 4)};
    SessileShape shape;
    double widest = y[0];
    for (long n = 0; n < max_steps; ++n) {
      State next = step(y, h);
      if (next[2] >= theta) {
        // the last part step, sized by the secant on psi until it lands on theta
        double f = (theta - y[2]) / (next[2] - y[2]);
        for (int k = 0; k < 4; ++k) {
          next = step(y, f * h);
          const double slope = (next[2] - y[2]) / (f * h);
          f += (theta - next[2]) / (slope * h);
        }
        next = step(y, f * h);
        shape.height = next[1];
        shape.base_radius = next[0];
        shape.half_width = std::max(widest, next[0]);
        shape.size = next[3];
        shape.apex_curvature = b;
        shape.valid = true;
        return shape;
      }
      if (next[2] < y[2])
        return shape;
      y = next;
      widest = std::max(widest, y[0]);
    }
    return shape;
  }
};

} // namespace

SessileShape sessile_shape(int dimension, double size, double theta, double capillary_length) {
  const double gravity_term = capillary_length > 0.0 && std::isfinite(capillary_length)
                                  ? 1.0 / (capillary_length * capillary_length)
                                  : 0.0;
  // Gravity flattens the drop: at the gravity-free cap's apex curvature the profile closes
  // around less than `size`, so the root lies below it.
  double high = 1.0 / cap_radius(dimension, size, theta);
  Profile profile{dimension, high, gravity_term};
  SessileShape at_high = profile.trace(theta);
  if (!at_high.valid)
    return {};
  if (gravity_term == 0.0)
    return at_high;
  double low = high;
  SessileShape shape;
  // a 2D puddle's apex curvature falls as exp(-width / l_c): bracket it by factors of 1000
  for (int k = 0; k < 100 && !(shape.size > size); ++k) {
    high = low;
    low *= 1e-3;
    profile.apex_curvature = low;
    shape = profile.trace(theta);
    if (!shape.valid)
      return {};
  }
  if (!(shape.size > size))
    return {};
  for (int k = 0; k < 100 && high / low > 1.0 + 1e-11; ++k) {
    const double mid = std::sqrt(low * high);
    profile.apex_curvature = mid;
    shape = profile.trace(theta);
    if (!shape.valid)
      return {};
    (shape.size > size ? low : high) = mid;
  }
  return shape;
}

double puddle_height(double theta, double capillary_length) {
  return 2.0 * capillary_length * std::sin(0.5 * theta);
}

} // namespace tensio
