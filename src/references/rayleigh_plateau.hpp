#pragma once
#include "references/reference.hpp"

namespace tensio {

// rayleigh_plateau: a liquid cylinder of radius R along x whose radius is perturbed by
// epsilon R cos(k (x - x_c)). For kR < 1 the perturbation grows; Rayleigh's inviscid dispersion
// relation gives the rate
//   omega^2 = sigma / (rho R^3) kR I1(kR) / I0(kR) (1 - (kR)^2),
// the rate at which a small perturbation grows exponentially. Measured on the cylinder's middle
// (one wavelength from each end left out, where the ends retract).
class RayleighPlateau : public CaseReference {
public:
  using CaseReference::CaseReference;
  std::vector<std::string> columns() const override {
    return {"perturbation_amplitude", "neck_radius", "pieces"};
  }
  bool needs_fields() const override { return true; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>&,
                             const HostFields* fields) const override;
  nlohmann::json summary(const std::vector<Observation>& series,
                         const HostFields* fields) const override;

  double growth_rate_theory() const;
};

} // namespace tensio
