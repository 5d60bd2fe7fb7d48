#pragma once
// kernel.normalise_gradient: the kernel gradient scaled so that the SPH gradient of a linear field
// is exact on the Cartesian lattice of spacing dx, sum_j V_j (r_j - r_i) (x) grad W_ij = I, of
// which the trace is the scale: g = d / sum_j dx^d r_ij |dW/dr|(r_ij) over the lattice
// neighbours of a particle. A smooth kernel is consistent to 1 % at r_c = 3 dx (the quintic to
// 0.1 %); spiky3, whose gradient does not vanish at r = 0, gives 0.963 d at r_c = 3 dx in 2D
// (0.990 d in 3D) at every resolution, so that the pressure which balances a given force reads
// 3.9 % high in 2D and the viscous term is as much too weak. One scalar for the run: the pairwise
// terms stay antisymmetric, and momentum is conserved as before.
#include "kernels/smoothing_kernels.hpp"
#include "scene/scene.hpp"

#include <cmath>

namespace tensio {

template <int Dim, class Shape>
double lattice_gradient_scale(const smoothing::Kernel<Shape, Dim>& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support_radius / dx));
  const double volume = Dim == 2 ? dx * dx : dx * dx * dx;
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = Dim == 3 ? -reach : 0; c <= (Dim == 3 ? reach : 0); ++c) {
        const double r = dx * std::sqrt(double(a * a + b * b + c * c));
        if (r > 0.0 && r < kernel.support_radius)
          sum += volume * r * -kernel.derivative(r);
      }
  return Dim / sum;
}

// The run's kernel: h from the scene, its gradient normalised where the scene asks.
template <int Dim, class Shape>
smoothing::Kernel<Shape, Dim> scene_kernel(const Scene& scene) {
  const smoothing::Kernel<Shape, Dim> kernel(scene.h);
  if (!scene.normalise_gradient)
    return kernel;
  return kernel.with_gradient_scale(lattice_gradient_scale<Dim, Shape>(kernel, scene.dx));
}

} // namespace tensio
