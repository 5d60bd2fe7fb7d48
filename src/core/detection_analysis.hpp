#pragma once
// Every detection method on the same particles, each into a field of its own
// (surface_<method>): the static-disk analysis and the dam break's snapshots use it to compare
// the methods (the paper's figures 1 and 3). The colour includes the walls where there are any.
#include "core/analysis_fields.hpp"
#include "core/interface_stages.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/walls.hpp"

namespace tensio {

template <int Dim, class Shape>
void analyse_detection(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                       const InterfaceModel& model, const walls::WallSet<Dim>& walls,
                       const Particles<Dim>& p, const DetectionAnalysisFields<Dim>& f) {
  // the volumes of the ghosts too (parallel/halo.hpp), whose m and rho are current: the colour
  // of an owned particle reads its neighbours'
  const int n = p.owned;
  equation_of_state::volumes(p.m, p.rho, f.volume, p.n);
  // the pairs' W_ij at the current positions, whatever the step has done since its force
  // evaluation (the snapshot of a run that stopped as unstable comes after its drift)
  PairKernel pairs;
  pair_kernel::values(neighbors, kernel, p.x, true, pairs, n);
  colour::smoothed_colour(neighbors, pairs, kernel, f.volume, f.colour, n);
  if (walls.n > 0)
    walls::colour(walls, kernel, p.x, f.colour, n);
  const auto detect = [&](std::size_t k) {
    InterfaceModel m = model;
    m.combined_with = detection::analysed[k].combined_with;
    detect_surface<Dim>(detection::analysed[k].method, m, neighbors, p.x, walls, f.colour,
                        f.candidate, f.surface[k], f.cover, n);
  };
  // the cover vector last, so that cover holds b_i of every particle for its normals
  for (std::size_t k = 0; k < std::size(detection::analysed); ++k)
    if (detection::analysed[k].method != DetectionMethod::cover_vector)
      detect(k);
  for (std::size_t k = 0; k < std::size(detection::analysed); ++k)
    if (detection::analysed[k].method == DetectionMethod::cover_vector)
      detect(k);
}

} // namespace tensio
