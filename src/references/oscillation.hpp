#pragma once
#include "fits/normal_mode.hpp"
#include "references/reference.hpp"

namespace tensio {

// oscillating_drop: the period and the decay of the drop's mode-2 oscillation against linear
// theory (methods.md, eq. 24; Lamb 1932, section 355, for the decay), measured by a damped
// cosine fitted to the deformation signal.
class Oscillation : public CaseReference {
public:
  using CaseReference::CaseReference;
  std::vector<std::string> columns() const override { return {"y_extent", "deformation"}; }
  bool needs_fields() const override { return true; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>&,
                             const HostFields* fields) const override;
  nlohmann::json summary(const std::vector<Observation>& series, const HostFields*) const override;

  // omega0^2 = n (n^2 - 1) sigma / (rho R^3) in 2D (eq. 24 for n = 2), n (n - 1) (n + 2) sigma /
  // (rho R^3) in 3D (Rayleigh); n = 2
  double angular_frequency_theory() const;
  double period_theory() const;
  // the amplitude's decay rate of linear theory for a small viscosity: 2 n (n - 1) nu / R^2 in
  // 2D, (n - 1) (2 n + 1) nu / R^2 in 3D (Lamb)
  double decay_rate_theory() const;
  // the viscous normal mode of mode n = 2 at the scene's viscosity (fits/normal_mode.hpp), of
  // which the two above are the limits
  NormalMode normal_mode() const;
};

} // namespace tensio
