// Configure-time probe (cmake/TensioKokkos.cmake): a default-constructed Kokkos::View that is
// then assigned. GCC 12.2 to 12.4 skip the constexpr default constructor of Kokkos'
// SharedAllocationTracker inside Kokkos 4's mdspan-based View (kokkos/kokkos#7464, #8187; fixed
// by #8223): the tracker's bits stay as the stack left them, and the assignment dereferences
// them. This program then crashes, as Tensio would at its first such View.
#include <Kokkos_Core.hpp>

#include <cstring>

namespace {

// Leaves zeros where the next call's frame will be: the state in which the bug crashes.
[[gnu::noinline]] void zero_the_stack() {
  volatile unsigned char frame[4096];
  std::memset(const_cast<unsigned char*>(frame), 0, sizeof frame);
}

[[gnu::noinline]] int assign_to_default_view() {
  Kokkos::View<double*, Kokkos::HostSpace> v;
  v = Kokkos::View<double*, Kokkos::HostSpace>("tensio_probe", 1);
  return v.extent(0) == 1 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  zero_the_stack();
  return assign_to_default_view();
}
