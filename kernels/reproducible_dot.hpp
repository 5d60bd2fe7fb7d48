#pragma once
// The pre-rounding of sums whose value does not depend on the order of their terms: the same bits
// for any thread count and on any number of ranks (issue 19), where a floating-point sum's last
// bits depend on how the terms are grouped; kernels/reproducible_sum.hpp sums with it.
// Each term t_i (a_i b_i for a dot product) is cut into two fixed-point parts on a grid set by the
// largest |t_i| over all ranks and by the number of terms, and the parts are summed as 64-bit
// integers, whose sums are exact and so do not depend on the order (the pre-rounding of Demmel and
// Nguyen, "Fast reproducible floating-point summation", ARITH 2013, with integer accumulators). The
// two parts keep 2 (62 - L) bits of each term, L = log2 of the count plus one, so that the exact
// sum of the parts differs from that of the terms by less than 2^(3L - 124) of the largest term
// (below 1e-16 of it for up to 2^23 terms); the result is that sum rounded to a double at most
// three times. Where the terms cancel, the error is relative to the largest term, not to the sum.
#include "kernels/compat.hpp"
#include "kernels/fields.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace tensio::reproducible {

// The grid of one sum: part one counts units of 2^(E + L - 62), part two units 2^(62 - L)
// times finer, for terms |t| < 2^E and at most 2^(L - 1) of them, so that every part and every
// sum of parts lies below 2^62 in magnitude.
struct Grid {
  double to_first = 0.0;    // 2^(62 - L - E): a term in units of part one (0: none)
  double to_second = 0.0;   // 2^(62 - L): a remainder (below one unit) in units of part two
  double first_unit = 0.0;  // 2^(E + L - 62)
  double second_unit = 0.0; // first_unit / to_second
  bool zero = true;         // every term is zero
  bool finite = true;       // the largest term is finite
};

// largest: max |t_i| over every rank; count: the number of terms over every rank.
inline Grid grid(double largest, long count) {
  Grid g;
  g.finite = std::isfinite(largest);
  g.zero = largest == 0.0;
  if (g.zero || !g.finite)
    return g;
  int bits = 1; // L: count <= 2^(L - 1)
  while (bits < 62 && (1L << (bits - 1)) < count)
    ++bits;
  // terms below 2^-960 share the grid of 2^-960, so that 2^(62 - L - E) stays finite
  const int exponent = std::max(std::ilogb(largest) + 1, -960); // largest < 2^E
  g.to_first = std::ldexp(1.0, 62 - bits - exponent);
  g.to_second = std::ldexp(1.0, 62 - bits);
  g.first_unit = std::ldexp(1.0, exponent + bits - 62);
  g.second_unit = std::ldexp(1.0, exponent + 2 * bits - 124);
  return g;
}

// The two parts of a term t, in their units: t = first * first_unit + second * second_unit
// + a remainder below second_unit. A cast truncates; y - first is exact (|y - first| < 1 and
// both are close, or first = 0).
KOKKOS_INLINE_FUNCTION void split(double t, const Grid& g, std::int64_t& first,
                                  std::int64_t& second) {
  const double y = t * g.to_first; // exact: a power of two
  first = static_cast<std::int64_t>(y);
  second = static_cast<std::int64_t>((y - static_cast<double>(first)) * g.to_second);
}

inline double value(const Grid& g, std::int64_t first, std::int64_t second) {
  if (!g.finite)
    return std::numeric_limits<double>::quiet_NaN();
  if (g.zero)
    return 0.0;
  return static_cast<double>(first) * g.first_unit + static_cast<double>(second) * g.second_unit;
}

// The largest |a_i b_i| and |a_i c_i| (a max is exact in any order); a term that is not finite
// counts as infinite, so that the sum is NaN.
struct Largest {
  double ab, ac;
};

KOKKOS_INLINE_FUNCTION double magnitude(double t) {
  return compat::isfinite(t) ? compat::fabs(t) : __builtin_huge_val();
}

// A reduction to the Largest of a pair of terms: the kernels that write a, b or c take the first
// pass of a.b and a.c as they go (kernels/implicit_viscosity.hpp) by deriving from it and calling
// keep.
struct LargestReduction {
  KOKKOS_INLINE_FUNCTION static void keep(Largest& l, double ab, double ac) {
    const double mab = magnitude(ab), mac = magnitude(ac);
    if (mab > l.ab)
      l.ab = mab;
    if (mac > l.ac)
      l.ac = mac;
  }
  KOKKOS_INLINE_FUNCTION void init(Largest& l) const { l.ab = l.ac = 0.0; }
  KOKKOS_INLINE_FUNCTION void join(TENSIO_JOIN_VOLATILE Largest& dst,
                                   const TENSIO_JOIN_VOLATILE Largest& src) const {
    if (src.ab > dst.ab)
      dst.ab = src.ab;
    if (src.ac > dst.ac)
      dst.ac = src.ac;
  }
};

} // namespace tensio::reproducible
