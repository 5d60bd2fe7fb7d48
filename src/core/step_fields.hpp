#pragma once
// The derived fields of the step stages as typed Views, bound once after the plan's fields are
// allocated: the stages take them from here, not by name. Each View is bound by its StepField,
// whose name and kind the plan allocated it under (step_field_table.hpp). A field the plan does
// not have is an empty View (make_plan has checked that no stage of the plan reads one).
#include "core/particles.hpp"

#include <type_traits>

namespace tensio {

template <int Dim>
struct StepFields {
  ScalarField p, volume, drho, colour, curvature, delta;
  IndexField surface, candidate, near_surface, band;
  VectorField<Dim> cover, normal, nhat, shift, wall_contact;
  MatrixField<Dim> correction;

  // Calls f(field, view) for each member: the binding, and the test that every field of the table
  // is bound once with a View of its kind.
  template <class F>
  void for_each(F&& f) {
    using S = StepField;
    f(S::p, p);
    f(S::volume, volume);
    f(S::drho, drho);
    f(S::colour, colour);
    f(S::surface, surface);
    f(S::candidate, candidate);
    f(S::near_surface, near_surface);
    f(S::cover, cover);
    f(S::correction, correction);
    f(S::normal, normal);
    f(S::nhat, nhat);
    f(S::band, band);
    f(S::curvature, curvature);
    f(S::delta, delta);
    f(S::shift, shift);
    f(S::wall_contact, wall_contact);
  }
};

// The kind of field a View holds.
template <class View>
constexpr FieldKind kind_of_view() {
  if constexpr (View::rank == 1)
    return std::is_same_v<typename View::value_type, int> ? FieldKind::index : FieldKind::scalar;
  else
    return View::rank == 2 ? FieldKind::vector : FieldKind::matrix;
}

template <int Dim>
StepFields<Dim> bind_step_fields(const Particles<Dim>& particles) {
  StepFields<Dim> f;
  f.for_each([&](StepField field, auto& view) {
    using View = std::decay_t<decltype(view)>;
    const StepFieldEntry& e = step_field_entry(field);
    if (e.kind != kind_of_view<View>())
      throw std::logic_error(std::string("the step field ") + e.name +
                             " is bound to a View of another kind");
    view = particles.template optional<View>(e.name);
  });
  return f;
}

} // namespace tensio
