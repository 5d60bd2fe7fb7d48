#pragma once
#include "references/reference.hpp"

namespace tensio {

class StaticDisk : public CaseReference {
public:
  using CaseReference::CaseReference;
  bool needs_fields() const override { return true; }
  nlohmann::json summary(const std::vector<Observation>&, const HostFields* fields) const override;
};

} // namespace tensio
