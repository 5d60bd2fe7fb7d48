#pragma once
// Particle fields copied to the host, by name, for snapshots and checkpoints.
#include "kernels/fields.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace tensio {

struct HostField {
  std::string name;
  int components = 1;
  bool integral = false;    // integer holds the values, else real
  std::vector<double> real; // count * components, particle-major
  std::vector<int> integer;
  int count() const {
    return static_cast<int>((integral ? integer.size() : real.size()) / components);
  }
};

using HostFields = std::vector<HostField>;

const HostField* find_field(const HostFields& fields, const std::string& name);

template <class View>
HostField to_host(const std::string& name, const View& view) {
  HostField f;
  f.name = name;
  const int n = static_cast<int>(view.extent(0));
  f.components = View::rank == 1 ? 1 : static_cast<int>(view.extent(1));
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
  using Value = typename View::non_const_value_type;
  f.integral = std::is_same_v<Value, int>;
  auto& out = [&]() -> auto& {
    if constexpr (std::is_same_v<Value, int>)
      return f.integer;
    else
      return f.real;
  }
  ();
  out.resize(static_cast<std::size_t>(n) * f.components);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < f.components; ++c) {
      if constexpr (View::rank == 1)
        out[i] = host(i);
      else
        out[static_cast<std::size_t>(i) * f.components + c] = host(i, c);
    }
  return f;
}

// Copies a host field into an allocated View of the same shape.
template <class View>
void from_host(const HostField& f, const View& view) {
  auto host = Kokkos::create_mirror_view(Kokkos::HostSpace(), view);
  using Value = typename View::non_const_value_type;
  const int n = static_cast<int>(view.extent(0));
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < f.components; ++c) {
      const std::size_t k = static_cast<std::size_t>(i) * f.components + c;
      Value value;
      if constexpr (std::is_same_v<Value, int>)
        value = f.integer[k];
      else
        value = f.real[k];
      if constexpr (View::rank == 1)
        host(i) = value;
      else
        host(i, c) = value;
    }
  Kokkos::deep_copy(view, host);
}

} // namespace tensio
