#pragma once
// The curvature formulas and their scene names (kernels/curvature.hpp implements them, and
// kernels/surface_fit.hpp the last, from positions), read by
// the dispatch, the plan's analysis fields and the static-disk report; no Kokkos here.

namespace tensio::curvature {

enum class Formula { morris, sirotkin, adami, sirotkin_band, surface_fit };

struct FormulaName {
  Formula formula;
  const char* name;
};

inline constexpr FormulaName formulas[] = {{Formula::morris, "morris"},
                                           {Formula::sirotkin, "sirotkin"},
                                           {Formula::adami, "adami"},
                                           {Formula::sirotkin_band, "sirotkin_band"},
                                           {Formula::surface_fit, "surface_fit"}};

} // namespace tensio::curvature
