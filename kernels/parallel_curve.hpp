#pragma once
// The curvature of the curve (2D) or surface (3D) parallel to one of curvature kappa, at a
// distance s outward along its normal: kappa / (1 + kappa s / (d - 1)), exact on a circle or a
// sphere (kappa the sum of the principal curvatures in 3D). Moving the curvature from where a
// particle reads it to the interface is this move (curvature_at = "interface", and the surface
// fit's half spacing). Taken only where |kappa s| / (d - 1) < 1/2: beyond it the spacing does not
// resolve the feature, and each caller says what it keeps there.
#include "kernels/compat.hpp"

namespace tensio::curvature {

// moved = kappa / (1 + kappa s / (d - 1)) and true, or false (moved untouched) where
// |kappa s| / (d - 1) >= 1/2 or the product is not finite.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool parallel_curvature(double kappa, double s, double& moved) {
  const double shift = kappa * s / (Dim - 1);
  if (!(compat::fabs(shift) < 0.5))
    return false;
  moved = kappa / (1.0 + shift);
  return true;
}

} // namespace tensio::curvature
