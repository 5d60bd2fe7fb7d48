#pragma once
// The fields of a run on several ranks, in one place for its outputs: every rank's particles,
// gathered on every rank and put in the order of their ids (the "id" field), so that a snapshot,
// a checkpoint and the metrics see the whole liquid whatever the decomposition.
#include "core/host_fields.hpp"

namespace tensio::parallel {

HostFields gather_by_id(const HostFields& mine);

} // namespace tensio::parallel
