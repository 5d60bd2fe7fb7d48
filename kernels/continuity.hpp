#pragma once
// Density by integration (methods.md, "Fluid model"; the paper's eq. 1):
//   d rho_i / dt = rho_i sum_j V_j (v_i - v_j) . grad W_ij,   V_j = m_j / rho_j,
// with, where the scene asks for it, the density diffusion of Molteni & Colagrossi (2009)
// (delta-SPH):
//   + delta h c0 sum_j psi_ij . grad W_ij V_j,   psi_ij = 2 (rho_j - rho_i) (r_j - r_i) / |r_ij|^2,
// a Laplacian of the density that damps the acoustic noise of weakly compressible SPH. Its pair
// terms are antisymmetric, so it moves mass between particles and creates none.
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_terms.hpp"

namespace tensio::continuity {

template <int Dim, bool Diffusion>
void density_rate_impl(const NeighborList& neighbors, const PairKernel& pairs, double diffusion,
                       const VectorField<Dim>& x, const VectorField<Dim>& v,
                       const ScalarField& volume, const ScalarField& rho, const ScalarField& drho,
                       int n) {
  const char* label =
      Diffusion ? "tensio::continuity::density_rate_diffusive" : "tensio::continuity::density_rate";
  Kokkos::parallel_for(
      label, each_particle(n), KOKKOS_LAMBDA(const int i) {
        constexpr int terms =
            Diffusion ? 2 : 1; // here: CUDA's lambdas capture none in if constexpr
        const auto v_j = gather(v);
        const auto volume_j = gather(volume);
        [[maybe_unused]] const auto rho_j = gather(rho);
        const Vec<Dim> vi = load<Dim>(v, i);
        const double rho_i = rho(i);
        [[maybe_unused]] const double coefficient = diffusion; // captured outside if constexpr
        // the divergence's sum, then (with diffusion) the density's Laplacian
        // grad W_ij = F_ij r_ij, F_ij zero beyond r_c
        const Vec<terms> sums = sum_over_pairs<terms>(
            neighbors, pairs, gather(x), i, load<Dim>(x, i),
            [&](const int j, const Vec<Dim>& rij, double, const double f_ij, Vec<terms>& t) {
              Vec<Dim> vij;
              for (int d = 0; d < Dim; ++d)
                vij[d] = vi[d] - v_j(j, d);
              t[0] = pair_terms::divergence(volume_j(j), vij, f_ij * rij);
              if constexpr (Diffusion) // psi_ij . grad W_ij = -2 (rho_j - rho_i) F_ij
                t[terms - 1] = -volume_j(j) * 2.0 * (rho_j(j) - rho_i) * f_ij;
            });
        const double divergence = sums[0];
        double laplacian = 0.0;
        if constexpr (Diffusion)
          laplacian = sums[terms - 1];
        drho(i) = rho_i * divergence + coefficient * laplacian;
      });
}

// diffusion = delta h c0 (0: none)
template <int Dim>
void density_rate(const NeighborList& neighbors, const PairKernel& pairs, double diffusion,
                  const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& volume,
                  const ScalarField& rho, const ScalarField& drho, int n) {
  require_pairs(neighbors, pairs.f, "tensio::continuity::density_rate");
  if (diffusion > 0.0)
    density_rate_impl<Dim, true>(neighbors, pairs, diffusion, x, v, volume, rho, drho, n);
  else
    density_rate_impl<Dim, false>(neighbors, pairs, 0.0, x, v, volume, rho, drho, n);
}

} // namespace tensio::continuity
