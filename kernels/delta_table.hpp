#pragma once
// The surface deltas a scene may name (surface_tension.delta), with the description the schema
// gives each: the one list read by the schema, the stages' dispatch and the plan's analysis fields
// (kernels/surface_force.hpp implements them). Plain constants, no Kokkos.
#include "kernels/choice_table.hpp"

namespace tensio::surface_force {

enum class Delta { gradient, inverse_dx, kernel };

inline constexpr Choice<Delta> deltas[] = {
    {Delta::gradient, "gradient", "lambda |n_i|, eq. 20"},
    {Delta::inverse_dx, "inverse_dx", "lambda / dx on the surface particles, after Ehigiamusoe"},
    {Delta::kernel, "kernel", "lambda sum_s dx^(d-1) W_is over the surface particles s"}};

} // namespace tensio::surface_force
