#pragma once
// The momentum equation of Hu & Adams / Adami et al. (methods.md, "Fluid model"; the paper's eq.
// 2):
//   dv_i/dt = 1/m_i sum_j (V_i^2 + V_j^2) [ -p~_ij grad W_ij + eta~_ij v_ij / r dW/dr ] + g
// with p~_ij = (rho_j p_i + rho_i p_j) / (rho_i + rho_j), eta~_ij = 2 eta_i eta_j / (eta_i + eta_j)
// (= eta for one liquid), v_ij = v_i - v_j; with viscosity.form = "central" the viscous pair term
// is Monaghan's central one, and with viscosity.artificial > 0 Monaghan's artificial viscosity is
// added (kernels/pair_terms.hpp). Each pair term is antisymmetric in i and j,
// so the internal forces sum to zero. The pressures enter as p - p_ref (Terms::reference_pressure):
// over a full support a constant drops out, and across a free surface the balanced surface force
// supplies the missing neighbours' pressure (kernels/surface_force.hpp).
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_terms.hpp"

#include <type_traits>

namespace tensio::momentum {

template <int Dim>
struct Terms {
  double eta = 0.0; // dynamic viscosity; 0 leaves the viscous term out
  pair_terms::ViscousForm form = pair_terms::ViscousForm::laplacian; // viscosity.form
  Vec<Dim> gravity = Vec<Dim>::zero();
  // p_ref, subtracted from every pressure of the pressure term (0 but with the balanced surface
  // force: src/core/reference_pressure.hpp)
  double reference_pressure = 0.0;
  // alpha c0 h of the artificial viscosity (viscosity.artificial); 0 leaves it out
  double artificial_viscosity = 0.0;
  double h = 0.0; // the smoothing length of the artificial viscosity
};

template <int Dim, pair_terms::ViscousForm Form, bool Artificial>
void acceleration_impl(const NeighborList& neighbors, const PairKernel& pairs,
                       const Terms<Dim>& terms, const VectorField<Dim>& x,
                       const VectorField<Dim>& v, const ScalarField& m, const ScalarField& rho,
                       const ScalarField& volume, const ScalarField& p, const VectorField<Dim>& a,
                       int n) {
  using pair_terms::ViscousForm;
  const char* labels[2][3] = {{"tensio::momentum::pressure", "tensio::momentum::pressure_viscous",
                               "tensio::momentum::pressure_viscous_central"},
                              {"tensio::momentum::pressure_artificial",
                               "tensio::momentum::pressure_viscous_artificial",
                               "tensio::momentum::pressure_viscous_central_artificial"}};
  const char* label = labels[Artificial][static_cast<int>(Form)];
  const double eta = terms.eta;
  const Vec<Dim> gravity = terms.gravity;
  const double p_ref = terms.reference_pressure;
  const double alpha_c0_h = terms.artificial_viscosity, h2 = terms.h * terms.h;
  Kokkos::parallel_for(
      label, each_particle(n), KOKKOS_LAMBDA(const int i) {
        // captured here, not inside if constexpr
        [[maybe_unused]] const double eta_ij = eta;
        [[maybe_unused]] const double artificial = alpha_c0_h, h_squared = h2;
        const auto x_j = gather(x);
        const auto v_j = gather(v);
        [[maybe_unused]] const auto m_j = gather(m);
        const auto rho_j = gather(rho);
        const auto volume_j = gather(volume);
        const auto p_j = gather(p);
        const Vec<Dim> xi = load<Dim>(x, i);
        const Vec<Dim> vi = load<Dim>(v, i);
        const double m_i = m(i);
        const double rho_i = rho(i);
        const double p_i = p(i) - p_ref;
        const double volume_i = volume(i);
        const Vec<Dim> force = sum_over_pairs<Dim>(
            neighbors, pairs, x_j, i, xi,
            [&](const int j, const Vec<Dim>& rij, const double r2, const double f_ij,
                Vec<Dim>& sums) {
              // F_ij = dW/dr / r, zero beyond r_c, where every term has the factor
              const double volumes = volume_i * volume_i + volume_j(j) * volume_j(j);
              Vec<Dim> vij;
              for (int d = 0; d < Dim; ++d)
                vij[d] = vi[d] - v_j(j, d);
              Vec<Dim> f =
                  pair_terms::pressure(volumes, rho_i, rho_j(j), p_i, p_j(j) - p_ref, f_ij) * rij;
              if constexpr (Form != ViscousForm::none)
                f += pair_terms::viscous_force<Form, Dim>(volumes, eta_ij, f_ij, r2, vij, rij);
              if constexpr (Artificial)
                f += pair_terms::artificial<Dim>(artificial, h_squared, m_i, m_j(j), rho_i,
                                                 rho_j(j), f_ij, r2, vij, rij) *
                     rij;
              sums = f;
            });
        store<Dim>(a, i, (1.0 / m_i) * force + gravity);
      });
}

template <int Dim>
void acceleration(const NeighborList& neighbors, const PairKernel& pairs, const Terms<Dim>& terms,
                  const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& m,
                  const ScalarField& rho, const ScalarField& volume, const ScalarField& p,
                  const VectorField<Dim>& a, int n) {
  using pair_terms::ViscousForm;
  require_pairs(neighbors, pairs.f, "tensio::momentum");
  // the instance of the scene's viscous form (none without viscosity) and artificial viscosity
  const auto with = [&](auto form, auto artificial) {
    acceleration_impl<Dim, decltype(form)::value, decltype(artificial)::value>(
        neighbors, pairs, terms, x, v, m, rho, volume, p, a, n);
  };
  const auto with_form = [&](auto artificial) {
    if (terms.eta <= 0.0)
      with(std::integral_constant<ViscousForm, ViscousForm::none>{}, artificial);
    else if (terms.form == ViscousForm::central)
      with(std::integral_constant<ViscousForm, ViscousForm::central>{}, artificial);
    else
      with(std::integral_constant<ViscousForm, ViscousForm::laplacian>{}, artificial);
  };
  if (terms.artificial_viscosity > 0.0)
    with_form(std::true_type{});
  else
    with_form(std::false_type{});
}

} // namespace tensio::momentum
