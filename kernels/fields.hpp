#pragma once
// The View types that particle fields are stored in: structure of arrays in the default memory
// space.
#include <Kokkos_Core.hpp>

#include <string>

namespace tensio {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;

template <int Dim>
using VectorField = Kokkos::View<double* [Dim], MemSpace>;
template <int Dim>
using MatrixField = Kokkos::View<double* [Dim][Dim], MemSpace>;
using ScalarField = Kokkos::View<double*, MemSpace>;
using IndexField = Kokkos::View<int*, MemSpace>;

// Allocates without initialising: every stage writes each entry it later reads.
template <class View>
View allocate(const char* label, int n) {
  return View(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n);
}

inline Kokkos::RangePolicy<ExecSpace> each_particle(int n) {
  return Kokkos::RangePolicy<ExecSpace>(0, n);
}

// id(i) = i: the persistent numbers of a new set of particles.
inline void number_particles(const IndexField& id, int n) {
  Kokkos::parallel_for(
      "tensio::setup::number_particles", each_particle(n),
      KOKKOS_LAMBDA(const int i) { id(i) = i; });
}

} // namespace tensio
