#pragma once
// The equilibrium of a drop on a flat floor under gravity toward the floor: the Young-Laplace
// profile of the area (2D) or volume (3D) `size` that meets the floor at theta (radians, through
// the liquid). From the apex, with psi the tangent's turn, d the depth below the apex and x the
// distance from the axis, the pressure grows with depth: the curvature is
//   2D:  dpsi/ds = b + d / l_c^2,
//   3D:  dpsi/ds + sin(psi) / x = 2 b + d / l_c^2   (axisymmetric, b each principal curvature
//        at the apex),
// dx/ds = cos psi, dd/ds = sin psi, l_c = sqrt(sigma / (rho g)) the capillary length (de Gennes,
// Brochard-Wyart & Quere, "Capillarity and Wetting Phenomena", 2004, ch. 2). The contact line is
// where psi reaches theta; b is shot until the size enclosed is `size` (2D: 2 int x dd; 3D:
// pi int x^2 dd). Without gravity (l_c infinite) the profile is the circular (spherical) cap of
// spherical_cap.hpp; as size / l_c^(d) grows the height tends to the puddle's 2 l_c sin(theta / 2).
namespace tensio {

struct SessileShape {
  double height = 0.0;         // apex above the floor
  double base_radius = 0.0;    // contact line's distance from the axis
  double half_width = 0.0;     // the profile's largest distance from the axis (> base above 90 deg)
  double size = 0.0;           // the area (volume) the profile encloses
  double apex_curvature = 0.0; // b
  bool valid = false;          // false where the shooting did not bracket the size, or the
                               // profile is too wide to trace (sessile_shape.cpp)
};

// capillary_length <= 0 or infinite: no gravity.
SessileShape sessile_shape(int dimension, double size, double theta, double capillary_length);

// The height of an infinitely wide puddle, 2 l_c sin(theta / 2).
double puddle_height(double theta, double capillary_length);

} // namespace tensio
