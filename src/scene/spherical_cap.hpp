#pragma once
// The circular (2D) or spherical (3D) cap that meets a flat wall at angle theta through the
// liquid: its area (volume) for a radius, and the radius for an area (volume). With
// c = cos(theta), s = sin(theta): 2D, A = R^2 (theta - s c); 3D, V = pi R^3 (2 + c) (1 - c)^2 / 3.
// The height is R (1 - c) and the base radius R s. The scene reader sizes the sessile drop's
// equilibrium against the walls with it, and the sessile-drop reference measures against it.
#include "kernels/constants.hpp"

#include <cmath>

namespace tensio {

inline double cap_size(int dimension, double radius, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return dimension == 2 ? radius * radius * (theta - s * c)
                        : pi * radius * radius * radius * (2.0 + c) * (1.0 - c) * (1.0 - c) / 3.0;
}

inline double cap_radius(int dimension, double size, double theta) {
  return dimension == 2 ? std::sqrt(size / cap_size(2, 1.0, theta))
                        : std::cbrt(size / cap_size(3, 1.0, theta));
}

} // namespace tensio
