#pragma once
// Every detection method on the same particles, each into a field of its own name
// (surface_<method>): the static-disk analysis and the dam break's snapshots use it to compare
// the methods (the paper's figures 1 and 3). The colour includes the walls where there are any.
#include "core/interface_stages.hpp"
#include "core/particles.hpp"
#include "core/plan.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/walls.hpp"

namespace tensio {

template <int Dim, class Shape>
void analyse_detection(const CellGrid<Dim>& grid, const smoothing::Kernel<Shape, Dim>& kernel,
                       const InterfaceModel& model, const walls::WallSet<Dim>& walls,
                       Particles<Dim>& p) {
  const int n = p.n;
  const auto& colour = p.scalar("colour");
  const auto& volume = p.scalar("volume");
  equation_of_state::volumes(p.m, p.rho, volume, n);
  colour::smoothed_colour(grid, kernel, p.x, volume, colour, n);
  if (walls.n > 0)
    walls::colour(walls, kernel, p.x, colour, n);
  const auto& cover = p.vector("cover");
  const auto& candidate = p.index("candidate");
  const auto detect = [&](DetectionMethod method, DetectionMethod with, const char* name) {
    InterfaceModel m = model;
    m.combined_with = with;
    detect_surface<Dim>(method, m, grid, p.x, walls, colour, candidate,
                        p.index(std::string("surface_") + name), cover, n);
  };
  // the cover vector last, so that cover holds b_i of every particle for its normals
  for (const auto& d : detection::analysed)
    if (d.method != DetectionMethod::cover_vector)
      detect(d.method, d.combined_with, d.name);
  for (const auto& d : detection::analysed)
    if (d.method == DetectionMethod::cover_vector)
      detect(d.method, d.combined_with, d.name);
}

} // namespace tensio
