#pragma once
// The derived fields of the step stages as typed Views, bound once after the plan's fields are
// allocated: the stages take them from here, not by name. A field the plan does not have is an
// empty View (make_plan has checked that no stage of the plan reads one).
#include "core/particles.hpp"

namespace tensio {

template <int Dim>
struct StepFields {
  ScalarField p, volume, drho, colour, curvature, delta;
  IndexField surface, candidate, band;
  VectorField<Dim> cover, normal, nhat, shift;
  MatrixField<Dim> correction;
};

template <int Dim>
StepFields<Dim> bind_step_fields(const Particles<Dim>& particles) {
  using P = Particles<Dim>;
  const auto scalar = [&](const char* name) { return P::optional(particles.scalars, name); };
  const auto index = [&](const char* name) { return P::optional(particles.indices, name); };
  const auto vector = [&](const char* name) { return P::optional(particles.vectors, name); };
  StepFields<Dim> f;
  f.p = scalar("p");
  f.volume = scalar("volume");
  f.drho = scalar("drho");
  f.colour = scalar("colour");
  f.curvature = scalar("curvature");
  f.delta = scalar("delta");
  f.surface = index("surface");
  f.candidate = index("candidate");
  f.band = index("band");
  f.cover = vector("cover");
  f.normal = vector("normal");
  f.nhat = vector("nhat");
  f.shift = vector("shift");
  f.correction = P::optional(particles.matrices, "correction");
  return f;
}

} // namespace tensio
