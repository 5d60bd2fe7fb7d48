#pragma once
// One entry of a run-time choice's table (kernels/*_table.hpp): the enum value, the name a scene
// gives it and the description the schema documents. Plain constants, no Kokkos.
namespace tensio {

template <class Value>
struct Choice {
  Value value;
  const char* name;
  const char* description;
};

} // namespace tensio
