#include "core/host_fields.hpp"

namespace tensio {

const HostField* find_field(const HostFields& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name)
      return &f;
  return nullptr;
}

} // namespace tensio
