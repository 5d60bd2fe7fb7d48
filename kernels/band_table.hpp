#pragma once
// The bands a scene may name (surface_tension.band): the particles that carry curvature and
// force, with the description the schema gives each; read by the schema and the stages' dispatch
// (kernels/normals.hpp implements them). Plain constants, no Kokkos.
#include "kernels/choice_table.hpp"

namespace tensio::normals {

enum class Band { transition, surface, filter };

inline constexpr Choice<Band> bands[] = {
    {Band::transition, "transition", "a kept normal and a surface particle within r_c"},
    {Band::surface, "surface", "the surface particles with a kept normal"},
    {Band::filter, "filter", "every particle with a kept normal, eq. 13 alone"}};

} // namespace tensio::normals
