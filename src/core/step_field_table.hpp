#pragma once
// The derived fields of the step stages: the one list of their names, kinds and whether
// snapshots hold them. The plan's stages name the fields they read and write by StepField
// (plan.cpp), so that a misspelt field does not compile, and the stepper binds its typed Views
// from the same list (step_fields.hpp). Plain constants, no Kokkos.
namespace tensio {

enum class FieldKind { scalar, vector, matrix, index };

enum class StepField {
  p,
  volume,
  drho,
  colour,
  surface,
  candidate,
  near_surface,
  cover,
  correction,
  normal,
  nhat,
  band,
  curvature,
  delta,
  shift,
  wall_contact
};

struct StepFieldEntry {
  StepField field;
  const char* name;
  FieldKind kind;
  bool output; // written to snapshots (scratch fields are not)
};

inline constexpr StepFieldEntry step_field_table[] = {
    {StepField::p, "p", FieldKind::scalar, true},
    {StepField::volume, "volume", FieldKind::scalar, false},
    {StepField::drho, "drho", FieldKind::scalar, false},
    {StepField::colour, "colour", FieldKind::scalar, true},
    {StepField::surface, "surface", FieldKind::index, true},
    {StepField::candidate, "candidate", FieldKind::index, false},
    {StepField::near_surface, "near_surface", FieldKind::index, false},
    {StepField::cover, "cover", FieldKind::vector, true},
    {StepField::correction, "correction", FieldKind::matrix, false},
    {StepField::normal, "normal", FieldKind::vector, true},
    {StepField::nhat, "nhat", FieldKind::vector, true},
    {StepField::band, "band", FieldKind::index, true},
    {StepField::curvature, "curvature", FieldKind::scalar, true},
    {StepField::delta, "delta", FieldKind::scalar, true},
    {StepField::shift, "shift", FieldKind::vector, false},
    {StepField::wall_contact, "wall_contact", FieldKind::vector, true}};

// The entry of a field: the table is in the enum's order (checked below).
constexpr const StepFieldEntry& step_field_entry(StepField f) {
  return step_field_table[static_cast<int>(f)];
}

namespace detail {
constexpr bool step_field_table_in_order() {
  int k = 0;
  for (const auto& e : step_field_table)
    if (static_cast<int>(e.field) != k++)
      return false;
  return true;
}
} // namespace detail
static_assert(detail::step_field_table_in_order(), "step_field_table follows StepField's order");

} // namespace tensio
