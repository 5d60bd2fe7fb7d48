#pragma once
// The pair terms of the momentum and continuity equations (methods.md, "Fluid model"; the paper's
// eqs. 1 and 2), shared by the liquid-liquid loops (kernels/momentum.hpp, kernels/continuity.hpp)
// and the liquid-wall loops (kernels/walls.hpp), where j is a wall particle with its extrapolated
// p_w, rho_w and velocity. With V = m / rho, r_ij = r_i - r_j and F_ij = dW/dr / r (each loop
// divides once a pair):
//   pressure   -(V_i^2 + V_j^2) p~_ij F_ij,  p~_ij = (rho_j p_i + rho_i p_j) / (rho_i + rho_j)
//   viscous     (V_i^2 + V_j^2) eta F_ij
// are the factors of r_ij and of v_ij = v_i - v_j in m_i dv_i/dt, each antisymmetric in i and j;
//   central     (V_i^2 + V_j^2) eta (d + 2) F_ij (v_ij . r_ij) / r^2
// is the factor of r_ij of the viscous term in Monaghan's central form (Monaghan 2005, Rep. Prog.
// Phys. 68, 1703; Espanol & Revenga 2003; README.md, "The models"), which viscosity.form =
// "central" uses instead of the viscous factor of v_ij;
//   divergence  V_j (v_i - v_j) . grad W_ij
// is the pair's share of d rho_i / dt / rho_i;
//   artificial  -m_i m_j Pi_ij F_ij,  Pi_ij = -alpha c0 mu_ij / rho_ij,
//               mu_ij = h (v_ij . r_ij) / (r^2 + 0.01 h^2) where v_ij . r_ij < 0, else 0,
// with rho_ij = (rho_i + rho_j) / 2, is the factor of r_ij of Monaghan's artificial viscosity
// (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, 543, eq. 4.1), which viscosity.artificial
// adds: it acts on approaching pairs only and grows as 1 / r, so that two particles of a free jet
// at p = 0, where the pressure term has nothing to push them apart, do not pass through each
// other.
#include "kernels/vec.hpp"

#include <Kokkos_Core.hpp>

namespace tensio::pair_terms {

KOKKOS_INLINE_FUNCTION double pressure(double volumes, double rho_i, double rho_j, double p_i,
                                       double p_j, double f_ij) {
  const double p_ij = (rho_j * p_i + rho_i * p_j) / (rho_i + rho_j);
  return -volumes * p_ij * f_ij;
}

KOKKOS_INLINE_FUNCTION double viscous(double volumes, double eta, double f_ij) {
  return volumes * eta * f_ij;
}

// r2 = |r_ij|^2
template <int Dim>
KOKKOS_INLINE_FUNCTION double viscous_central(double volumes, double eta, double f_ij, double r2,
                                              const Vec<Dim>& v_ij, const Vec<Dim>& r_ij) {
  return volumes * eta * (Dim + 2) * f_ij / r2 * dot(v_ij, r_ij);
}

// The viscous term's form (viscosity.form); none where the liquid has no viscosity.
enum class ViscousForm { none, laplacian, central };

// The viscous pair force on i in the laplacian or the central form.
template <ViscousForm Form, int Dim>
KOKKOS_INLINE_FUNCTION Vec<Dim> viscous_force(double volumes, double eta, double f_ij, double r2,
                                              const Vec<Dim>& v_ij, const Vec<Dim>& r_ij) {
  static_assert(Form != ViscousForm::none, "no viscous force without viscosity");
  if constexpr (Form == ViscousForm::central)
    return viscous_central<Dim>(volumes, eta, f_ij, r2, v_ij, r_ij) * r_ij;
  else
    return viscous(volumes, eta, f_ij) * v_ij;
}

// alpha_c0_h = alpha c0 h, h2 = h^2, r2 = |r_ij|^2. Without a branch (zero for a receding pair),
// so that a SIMD loop over the pairs vectorises.
template <int Dim>
KOKKOS_INLINE_FUNCTION double artificial(double alpha_c0_h, double h2, double m_i, double m_j,
                                         double rho_i, double rho_j, double f_ij, double r2,
                                         const Vec<Dim>& v_ij, const Vec<Dim>& r_ij) {
  const double approach = dot(v_ij, r_ij);
  const double pi_ij = -alpha_c0_h * approach / ((r2 + 0.01 * h2) * 0.5 * (rho_i + rho_j));
  return approach < 0.0 ? -m_i * m_j * pi_ij * f_ij : 0.0;
}

template <int Dim>
KOKKOS_INLINE_FUNCTION double divergence(double volume_j, const Vec<Dim>& v_ij,
                                         const Vec<Dim>& grad) {
  return volume_j * dot(v_ij, grad);
}

} // namespace tensio::pair_terms
