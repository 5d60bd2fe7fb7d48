#pragma once
#include "references/reference.hpp"

namespace tensio {

// oscillating_drop: the period and decay of the drop's y-extent (methods.md, eq. 24).
class Oscillation : public CaseReference {
public:
  using CaseReference::CaseReference;
  std::vector<std::string> columns() const override { return {"y_extent"}; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>&,
                             const HostFields*) const override;
  nlohmann::json summary(const std::vector<Observation>& series, const HostFields*) const override;

  // eq. 24 (2D, mode s = 2), or Rayleigh's l = 2 in 3D
  double period_theory() const;
};

} // namespace tensio
