#pragma once
// The surface delta and the CSF force (methods.md, step 5; the paper's eqs. 4 and 20).
//   gradient    delta_i = lambda |n_i|                        (eq. 20; lambda = 3 in method A)
//   inverse_dx  delta_i = lambda / dx on surface particles    (Ehigiamusoe; methods B and C)
//   kernel      delta_i = lambda sum_{s in surface} dx^(d-1) W_is (a surface density spread over
//               the support; lambda = 1 integrates to one across a flat interface)
// Force per volume on band particles: f_s,i = -sigma kappa_i nhat_i delta_i, pointing into the
// liquid on a convex drop; it enters the momentum equation as f_s,i / rho_i.
// The continuum surface stress (CSS, Lafaurie et al. 1994; in SPH, Hu & Adams 2006) is the
// momentum-conserving form: tau_i = sigma delta_i (I - nhat_i nhat_i) on band particles, zero
// elsewhere, whose divergence is -sigma kappa nhat delta, discretised like the pressure term of
// the momentum equation (kernels/momentum.hpp), with the arithmetic mean of the pair's stresses:
//   m_i a_i += sum_j (V_i^2 + V_j^2) (1 - eps f_ij^4) (tau_i + tau_j) / 2 . grad W_ij,
// with Monaghan's (2000) artificial stress f_ij = W(r_ij) / W(dx), eps = 0.3: tau is a tension
// along the surface, and without it the surface particles pair up within a few hundred steps
// (the tensile instability); with it a pair closer than about 0.8 dx repels (spiky3, 3 dx). Each
// pair term is antisymmetric in i and j, bit for bit, so the surface forces sum to zero. No
// curvature enters. At a free surface the missing outer neighbours add tau_i . sum_j (V_i^2 +
// V_j^2) / 2 grad W_ij to particle i: that sum is a colour gradient, along nhat_i, which tau_i
// projects out. What the truncated support does change is the tension the stress carries: lambda is
// set so that a flat surface pulls as hard as a pressure sigma per unit length pushes through the
// bulk (core/delta_normalisation.hpp).
#include "kernels/delta_table.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::surface_force {

// surface_tension.force: the body force on the band, the stress, or the body force balanced
// against the pressure operator
enum class Force { csf, css, balanced };

template <Delta D, int Dim, class Shape>
struct DeltaFunctor {
  NeighborList neighbors;
  PairKernel pairs; // W_ij of the kernel delta
  smoothing::Kernel<Shape, Dim> kernel;
  VectorField<Dim> x;
  VectorField<Dim> normal;
  IndexField surface;
  double lambda, dx;
  ScalarField delta;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if constexpr (D == Delta::gradient) {
      delta(i) = lambda * norm(load<Dim>(normal, i));
    } else if constexpr (D == Delta::inverse_dx) {
      delta(i) = surface(i) != 0 ? lambda / dx : 0.0;
    } else {
      double area = dx;
      if constexpr (Dim == 3)
        area *= dx;
      double sum = surface(i) != 0 ? kernel.value(0.0) : 0.0;
      const auto w_row = gather_row(pairs.w, i);
      for_each_flagged_neighbor(neighbors, x, surface, i, load<Dim>(x, i),
                                [&](const int k, int, const Vec<Dim>&) { sum += w_row(k); });
      delta(i) = lambda * area * sum;
    }
  }
};

template <Delta D, int Dim, class Shape>
void surface_delta(const NeighborList& neighbors, const PairKernel& pairs,
                   const smoothing::Kernel<Shape, Dim>& kernel, const VectorField<Dim>& x,
                   const VectorField<Dim>& normal, const IndexField& surface, double lambda,
                   double dx, const ScalarField& delta, int n) {
  const char* labels[] = {"tensio::surface_delta::gradient", "tensio::surface_delta::inverse_dx",
                          "tensio::surface_delta::kernel"};
  if (D == Delta::kernel)
    require_pairs(neighbors, pairs.w, labels[static_cast<int>(D)]);
  Kokkos::parallel_for(
      labels[static_cast<int>(D)], each_particle(n),
      DeltaFunctor<D, Dim, Shape>{neighbors, pairs, kernel, x, normal, surface, lambda, dx, delta});
}

// a_i += f_s,i / rho_i on band particles.
template <int Dim>
void add_csf_acceleration(double sigma, const ScalarField& kappa, const VectorField<Dim>& nhat,
                          const ScalarField& delta, const IndexField& in_band,
                          const ScalarField& rho, const VectorField<Dim>& a, int n) {
  Kokkos::parallel_for(
      "tensio::surface_force::csf", each_particle(n), KOKKOS_LAMBDA(const int i) {
        if (in_band(i) == 0)
          return;
        const double scale = -sigma * kappa(i) * delta(i) / rho(i);
        for (int d = 0; d < Dim; ++d)
          a(i, d) += scale * nhat(i, d);
      });
}

// The balanced CSF force: the free surface's pressure condition p = sigma kappa written with the
// momentum equation's own pressure operator (kernels/momentum.hpp), whose pressures are p - p_ref.
// The kernel support of a band particle i is cut by the free surface; the neighbours it misses
// would carry the interface's pressure, sigma kappa_i, and their share of the pressure term is
//   m_i a_i += (sigma kappa_i - p_ref) sum_j (V_i^2 + V_j^2) grad W_ij   (over i's neighbours j),
// since sum_j over a full support vanishes. kappa_i is a Shepard average of the curvature over the
// band particles j of the set S (i itself included when in S),
//   kappa_i = sum_{j in band and S} V_j W_ij kappa_j / sum_{j in band and S} V_j W_ij:
// S the band (surface_tension.balanced_curvature = "band"), or the surface particles ("surface":
// the interface's own curvature, without the band's inner layers, which eq. 18 reads 25 % low;
// a particle with no such j in its support keeps its own kappa_i). The curvature of eq. 18 alone
// lets a surface ripple about 4.5 dx long grow from round-off at R/dx = 68 (a static drop stops
// within 2 ms), the average holds it. A uniform pressure p = sigma kappa meets this term with its
// exact opposite, at every particle, for any particle arrangement, kernel and support: the static
// drop's discrete balance holds with no delta and no lambda (on a flat surface the sum integrates
// to one across the band, like the pressure jump it replaces).
// Elsewhere the missing neighbours carry p_ref.
template <int Dim, class Shape>
void add_balanced_csf_acceleration(const NeighborList& neighbors,
                                   const smoothing::Kernel<Shape, Dim>& kernel, double sigma,
                                   double reference_pressure, const VectorField<Dim>& x,
                                   const ScalarField& kappa, const IndexField& in_band,
                                   const IndexField& averaged, const ScalarField& m,
                                   const ScalarField& volume, const VectorField<Dim>& a, int n) {
  const double w_zero = kernel.value(0.0);
  Kokkos::parallel_for(
      "tensio::surface_force::balanced_csf", each_particle(n), KOKKOS_LAMBDA(const int i) {
        if (in_band(i) == 0)
          return;
        const double volume_i_squared = volume(i) * volume(i);
        Vec<Dim> sum = Vec<Dim>::zero();
        const double w0 = w_zero * volume(i);
        const bool own = averaged(i) != 0;
        double kappa_sum = own ? w0 * kappa(i) : 0.0, weight = own ? w0 : 0.0;
        for_each_neighbor(
            neighbors, x, i, load<Dim>(x, i),
            [&](const int j, const Vec<Dim>& rij, const double r) {
              const double volume_j = volume(j);
              sum += ((volume_i_squared + volume_j * volume_j) * kernel.derivative(r) / r) * rij;
              if (in_band(j) != 0 && averaged(j) != 0) {
                const double w = kernel.value(r) * volume_j;
                kappa_sum += w * kappa(j);
                weight += w;
              }
            });
        const double interface_pressure =
            weight > 0.0 ? sigma * kappa_sum / weight : sigma * kappa(i);
        const double scale = (interface_pressure - reference_pressure) / m(i);
        for (int d = 0; d < Dim; ++d)
          a(i, d) += scale * sum[d];
      });
}

// tau . g for tau = tension (I - nhat nhat)
template <int Dim>
KOKKOS_INLINE_FUNCTION Vec<Dim> stress_dot(double tension, const Vec<Dim>& nhat,
                                           const Vec<Dim>& g) {
  return tension * (g - dot(nhat, g) * nhat);
}

// The CSS pair force on i from j (above): tension = sigma delta on band particles, else 0.
template <int Dim>
KOKKOS_INLINE_FUNCTION Vec<Dim> css_pair(double volume_i, double tension_i, const Vec<Dim>& nhat_i,
                                         double volume_j, double tension_j, const Vec<Dim>& nhat_j,
                                         const Vec<Dim>& grad_w, double w_over_w_dx,
                                         double artificial_stress) {
  const double f2 = w_over_w_dx * w_over_w_dx;
  const double scale =
      0.5 * (volume_i * volume_i + volume_j * volume_j) * (1.0 - artificial_stress * f2 * f2);
  return scale * (stress_dot(tension_i, nhat_i, grad_w) + stress_dot(tension_j, nhat_j, grad_w));
}

// a_i += (1 / m_i) sum_j css_pair(i, j): the CSS above.
template <int Dim, class Shape>
void add_css_acceleration(const NeighborList& neighbors,
                          const smoothing::Kernel<Shape, Dim>& kernel, double sigma, double dx,
                          double artificial_stress, const VectorField<Dim>& x,
                          const VectorField<Dim>& nhat, const ScalarField& delta,
                          const IndexField& in_band, const ScalarField& m,
                          const ScalarField& volume, const VectorField<Dim>& a, int n) {
  const double inverse_w_dx = 1.0 / kernel.value(dx);
  Kokkos::parallel_for(
      "tensio::surface_force::css", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> nhat_i = load<Dim>(nhat, i);
        const double tension_i = in_band(i) != 0 ? sigma * delta(i) : 0.0;
        const double volume_i = volume(i);
        Vec<Dim> force = Vec<Dim>::zero();
        for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                          [&](const int j, const Vec<Dim>& rij, const double r) {
                            const double tension_j = in_band(j) != 0 ? sigma * delta(j) : 0.0;
                            if (tension_i == 0.0 && tension_j == 0.0)
                              return;
                            force += css_pair(volume_i, tension_i, nhat_i, volume(j), tension_j,
                                              load<Dim>(nhat, j), kernel.gradient(rij, r),
                                              kernel.value(r) * inverse_w_dx, artificial_stress);
                          });
        const double inverse_mass = 1.0 / m(i);
        for (int d = 0; d < Dim; ++d)
          a(i, d) += inverse_mass * force[d];
      });
}

} // namespace tensio::surface_force
