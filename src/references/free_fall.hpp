#pragma once
#include "references/reference.hpp"

namespace tensio {

class FreeFall : public CaseReference {
public:
  using CaseReference::CaseReference;
  std::vector<std::string> columns() const override { return {"center_of_mass_error"}; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>& earlier,
                             const HostFields*) const override;
  nlohmann::json summary(const std::vector<Observation>& series, const HostFields*) const override;
};

} // namespace tensio
