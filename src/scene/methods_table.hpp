#pragma once
// The surface-tension presets a scene may name (surface_tension.method), each with its
// ingredients, lambda, force and the description the schema gives it: the paper's Table 1
// (methods.md, step 5) and css. The one list read by the schema and the scene reader; `none` and
// `custom` are not presets.
//   A   corrected normals, Sirotkin curvature and the gradient delta (lambda 3) on the transition
//       band;
//   B   the same on the surface particles only with lambda / dx (the paper's lambda 6.5);
//   C   cover-vector normals and Morris curvature on the surface particles with lambda / dx, for
//       which the paper gives no lambda: 1, Ehigiamusoe's 1 / dx, the value that integrates to one
//       across the single layer;
//   css A's detection, normals and gradient delta with the momentum-conserving surface stress
//       instead of the CSF body force (no curvature), on the surface particles only (on A's
//       transition band the stress's tangential variations at the concentric lattice's seams grow
//       until the static drop stops, at R/dx = 34); its lambda is normalised on a flat surface;
//   balanced  A's detection, normals, Sirotkin curvature and transition band with the balanced
//       force (kernels/surface_force.hpp): the free surface's pressure condition in the momentum
//       equation's pressure operator, no delta and no lambda.
namespace tensio {

struct Preset {
  const char* name;
  const char* detection;
  const char* normals;
  const char* curvature; // empty: the force needs none
  const char* delta;
  const char* band;
  double coefficient;
  const char* force;
  const char* description;
};

inline constexpr Preset presets[] = {
    {"A", "kernel_summation", "color_gradient_corrected", "sirotkin", "gradient", "transition", 3.0,
     "csf",
     "corrected normals, Sirotkin curvature, gradient delta (lambda 3) on the transition band"},
    {"B", "kernel_summation", "color_gradient_corrected", "sirotkin", "inverse_dx", "surface", 6.5,
     "csf", "A's normals and curvature, lambda / dx (lambda 6.5) on the surface particles"},
    {"C", "cover_vector", "cover_vector", "morris", "inverse_dx", "surface", 1.0, "csf",
     "cover-vector detection and normals, Morris curvature, 1 / dx on the surface particles"},
    {"css", "kernel_summation", "color_gradient_corrected", "", "gradient", "surface", 1.0, "css",
     "A's detection, normals and gradient delta on the surface particles with the "
     "momentum-conserving surface stress (no curvature stage, lambda normalised)"},
    {"balanced", "kernel_summation", "color_gradient_corrected", "sirotkin", "", "transition", 1.0,
     "balanced",
     "A's detection, normals, Sirotkin curvature and band with the balanced force: the pressure "
     "condition p = sigma kappa in the pressure operator, which a uniform Laplace pressure "
     "balances at every particle (no delta, no lambda)"}};

} // namespace tensio
