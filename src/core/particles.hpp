#pragma once
// Particle state as Kokkos Views (structure of arrays). State fields persist from step to step:
// binning permutes them and checkpoints store them. Derived fields are recomputed from the state
// after every binning, so they are neither permuted nor checkpointed. A field is allocated only
// when the plan has a stage that reads or writes it (see plan.hpp).
#include "kernels/binning.hpp"

#include <type_traits>
#include <utility>

namespace tensio {

template <int Dim>
struct Particles {
  int n = 0;

  // state
  IndexField id; // persistent particle number, 0..n-1 at start: follows a particle through sorts
  VectorField<Dim> x, v, a;
  ScalarField rho, m;

  // derived, allocated per plan and written to snapshots
  ScalarField p;
  // scratch of one stage, allocated per plan, never written out
  ScalarField drho;

  // Applies f(name, view) to every state field.
  template <class F>
  void for_each_state_field(F&& f) {
    f("id", id);
    f("x", x);
    f("v", v);
    f("a", a);
    f("rho", rho);
    f("m", m);
  }
  // Applies f(name, view) to every field a snapshot holds: the state and the allocated derived
  // fields (each is current after the setup and after every step).
  template <class F>
  void for_each_output_field(F&& f) {
    for_each_state_field(f);
    if (p.data())
      f("p", p);
  }

  void allocate_state(int count) {
    n = count;
    id = allocate<IndexField>("id", n);
    x = allocate<VectorField<Dim>>("x", n);
    v = allocate<VectorField<Dim>>("v", n);
    a = allocate<VectorField<Dim>>("a", n);
    rho = allocate<ScalarField>("rho", n);
    m = allocate<ScalarField>("m", n);
  }

  // Reorders every state field by perm: field(k) <- field(perm(k)). Each field is gathered into
  // the spare buffer of its type, and the two swap: nothing is allocated after the first call.
  void permute_state(const IndexField& perm) {
    for_each_state_field([&](const char*, auto& field) {
      auto& spare = spare_for(field);
      using View = std::decay_t<decltype(field)>;
      if (static_cast<int>(spare.extent(0)) != n)
        spare = allocate<View>("tensio::binning::spare", n);
      binning::gather(field, spare, perm, n);
      std::swap(field, spare);
    });
  }

private:
  IndexField spare_index;
  VectorField<Dim> spare_vector;
  ScalarField spare_scalar;
  IndexField& spare_for(const IndexField&) { return spare_index; }
  VectorField<Dim>& spare_for(const VectorField<Dim>&) { return spare_vector; }
  ScalarField& spare_for(const ScalarField&) { return spare_scalar; }
};

} // namespace tensio
