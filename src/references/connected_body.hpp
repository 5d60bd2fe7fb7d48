#pragma once
// The particles of the largest body: the largest set connected by links shorter than `link`
// (union-find over a hash grid of cells of that size, on the host). A particle thrown off a drop,
// or a few left on a wall, is not of it, so a fit of the drop's shape can leave them out.
#include <vector>

namespace tensio {

// x: count * dimension positions, particle-major; id: the particles' ids (empty: their
// indices). Returns 1 for the particles of the largest body, 0 for the others; ties between
// bodies of one size go to the one holding the lowest id, so the answer does not depend on the
// particles' order in memory (which differs between one rank and several).
std::vector<char> largest_body(const std::vector<double>& x, int dimension, double link,
                               const std::vector<int>& id = {});

} // namespace tensio
