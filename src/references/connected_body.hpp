#pragma once
// The particles of the largest body: the largest set connected by links shorter than `link`
// (union-find over a hash grid of cells of that size, on the host). A particle thrown off a drop,
// or a few left on a wall, is not of it, so a fit of the drop's shape can leave them out.
#include <vector>

namespace tensio {

// x: count * dimension positions, particle-major. Returns 1 for the particles of the largest
// body, 0 for the others; ties between bodies of one size go to the one holding the lowest index.
std::vector<char> largest_body(const std::vector<double>& x, int dimension, double link);

} // namespace tensio
