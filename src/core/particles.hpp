#pragma once
// Particle state as Kokkos Views (structure of arrays). State fields persist from step to step:
// binning permutes them and checkpoints store them. Derived fields are recomputed from the state
// after every binning, so they are neither permuted nor checkpointed. A field is allocated only
// when the plan has a stage that reads or writes it (see plan.hpp).
#include "core/plan.hpp"
#include "kernels/binning.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tensio {

template <int Dim>
struct Particles {
  int n = 0;
  // The particles the stages compute, [0, owned); on a rank of a run on several, the ghosts
  // (copies of other ranks' particles, parallel/halo.hpp) follow them, [owned, n).
  int owned = 0;

  // state
  IndexField id; // persistent particle number, 0..n-1 at start: follows a particle through sorts
  VectorField<Dim> x, v, a;
  ScalarField rho, m;
  // With a Verlet skin (neighbours.skin_over_dx > 0): the positions at the last binning, which
  // the neighbour list holds and a checkpoint keeps, so that a restart rebuilds the same list.
  bool keeps_binned = false;
  VectorField<Dim> x_binned;

  // The positions the binning sorts by and builds the list from.
  const VectorField<Dim>& binned() const { return keeps_binned ? x_binned : x; }

  // derived fields, allocated per plan (FieldSpec), by name
  std::vector<FieldSpec> derived;
  std::map<std::string, ScalarField> scalars;
  std::map<std::string, VectorField<Dim>> vectors;
  std::map<std::string, MatrixField<Dim>> matrices;
  std::map<std::string, IndexField> indices;

  void allocate_derived(const std::vector<FieldSpec>& specs) {
    derived = specs;
    for (const auto& f : specs) {
      switch (f.kind) {
      case FieldKind::scalar:
        scalars[f.name] = allocate<ScalarField>(f.name.c_str(), n);
        break;
      case FieldKind::vector:
        vectors[f.name] = allocate<VectorField<Dim>>(f.name.c_str(), n);
        break;
      case FieldKind::matrix:
        matrices[f.name] = allocate<MatrixField<Dim>>(f.name.c_str(), n);
        break;
      case FieldKind::index:
        indices[f.name] = allocate<IndexField>(f.name.c_str(), n);
        break;
      }
    }
  }
  const ScalarField& scalar(const std::string& name) const { return find(scalars, name); }
  const VectorField<Dim>& vector(const std::string& name) const { return find(vectors, name); }
  const MatrixField<Dim>& matrix(const std::string& name) const { return find(matrices, name); }
  const IndexField& index(const std::string& name) const { return find(indices, name); }
  // The field of that name and View type, or an empty View when the plan has none.
  template <class View>
  View optional(const std::string& name) const {
    const auto& fields = fields_of(static_cast<const View*>(nullptr));
    const auto it = fields.find(name);
    return it == fields.end() ? View() : it->second;
  }

  // Applies f(name, view) to every state field.
  template <class F>
  void for_each_state_field(F&& f) {
    for_each_motion_field(f);
    if (keeps_binned)
      f("x_binned", x_binned);
  }
  // Applies f(name, view) to every field a snapshot holds: the particles' motion and the derived
  // fields marked for output (each is current after the setup and after every step).
  template <class F>
  void for_each_output_field(F&& f) {
    for_each_motion_field(f);
    for (const auto& spec : derived) {
      if (!spec.output)
        continue;
      const char* name = spec.name.c_str();
      if (spec.kind == FieldKind::scalar)
        f(name, scalars.at(spec.name));
      else if (spec.kind == FieldKind::vector)
        f(name, vectors.at(spec.name));
      else if (spec.kind == FieldKind::index)
        f(name, indices.at(spec.name));
    }
  }

  void allocate_state(int count) {
    n = count;
    owned = count;
    id = allocate<IndexField>("id", n);
    x = allocate<VectorField<Dim>>("x", n);
    v = allocate<VectorField<Dim>>("v", n);
    a = allocate<VectorField<Dim>>("a", n);
    rho = allocate<ScalarField>("rho", n);
    m = allocate<ScalarField>("m", n);
    if (keeps_binned)
      x_binned = allocate<VectorField<Dim>>("x_binned", n);
  }

  // Reorders every state field by perm, field(k) <- field(perm(k)), in one pass into a spare
  // state of the same extents, which then takes the state's place: nothing is allocated after the
  // first call.
  void permute_state(const IndexField& perm) {
    const binning::StateViews<Dim> state = state_views();
    if (spare_.id.extent(0) != id.extent(0) || spare_.x_binned.extent(0) != x_binned.extent(0)) {
      const auto like = [](const auto& view) {
        using View = std::decay_t<decltype(view)>;
        const int count = static_cast<int>(view.extent(0));
        return count > 0 ? allocate<View>("tensio::binning::spare", count) : View();
      };
      spare_ = {like(id), like(x), like(v), like(a), like(x_binned), like(rho), like(m)};
    }
    binning::permute_state(state, spare_, perm, n);
    id = spare_.id;
    x = spare_.x;
    v = spare_.v;
    a = spare_.a;
    x_binned = spare_.x_binned;
    rho = spare_.rho;
    m = spare_.m;
    spare_ = state;
  }

  // The state fields' Views, for the kernels that move whole particles.
  binning::StateViews<Dim> state_views() const { return {id, x, v, a, x_binned, rho, m}; }

private:
  template <class F>
  void for_each_motion_field(F&& f) {
    f("id", id);
    f("x", x);
    f("v", v);
    f("a", a);
    f("rho", rho);
    f("m", m);
  }

  template <class View>
  static const View& find(const std::map<std::string, View>& fields, const std::string& name) {
    const auto it = fields.find(name);
    if (it == fields.end())
      throw std::logic_error("the plan has no field '" + name + "'");
    return it->second;
  }

  const std::map<std::string, ScalarField>& fields_of(const ScalarField*) const { return scalars; }
  const std::map<std::string, VectorField<Dim>>& fields_of(const VectorField<Dim>*) const {
    return vectors;
  }
  const std::map<std::string, MatrixField<Dim>>& fields_of(const MatrixField<Dim>*) const {
    return matrices;
  }
  const std::map<std::string, IndexField>& fields_of(const IndexField*) const { return indices; }

  binning::StateViews<Dim> spare_; // the state's other buffers, which binning permutes into
};

} // namespace tensio
