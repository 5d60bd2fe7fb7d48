#pragma once
#include "references/reference.hpp"

namespace tensio {

// laplace: a drop relaxing to (or resting as) a circle of the initial shape's area, whose inside
// pressure is the Laplace pressure sigma (d-1) / R (methods.md, eq. 21).
class Laplace : public CaseReference {
public:
  using CaseReference::CaseReference;
  std::vector<std::string> columns() const override {
    return {"pressure_inside", "circularity", "reach"};
  }
  bool needs_fields() const override { return true; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>&,
                             const HostFields* fields) const override;
  nlohmann::json summary(const std::vector<Observation>& series,
                         const HostFields* fields) const override;

  double theory() const;
};

} // namespace tensio
