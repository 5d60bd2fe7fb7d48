#pragma once
// The static-disk analysis (the paper's figures 3 to 5): every detection method, every normal
// scheme, every curvature formula with prescribed and with computed normals, and every surface
// delta, evaluated on the same particles and written to fields of their own names
// (interface_analysis_fields() in plan.cpp). Geometry only: nothing moves.
#include "core/detection_analysis.hpp"
#include "core/interface_stages.hpp"
#include "core/particles.hpp"

namespace tensio {

// Returns the number of correction-matrix fallbacks.
template <int Dim, class Shape>
int analyse_interface(const CellGrid<Dim>& grid, const smoothing::Kernel<Shape, Dim>& kernel,
                      const InterfaceModel& model, const Vec<Dim>& centre, Particles<Dim>& p) {
  const int n = p.n;
  analyse_detection(grid, kernel, model, walls::WallSet<Dim>(), p);
  const auto& colour = p.scalar("colour");
  const auto& cover = p.vector("cover");
  const auto surface = [&](const char* name) { return p.index(std::string("surface_") + name); };

  const auto& volume = p.scalar("volume");
  const auto& inverse = p.matrix("correction");
  const int fallbacks =
      correction::inverse_correction_matrix(grid, kernel, p.x, volume, inverse, model.min_det, n);
  using S = normals::Scheme;
  for (const auto& entry : normals::schemes) {
    const S scheme = entry.scheme;
    const char* name = entry.name;
    const normals::Inputs<Dim> in{p.x,
                                  volume,
                                  colour,
                                  inverse,
                                  scheme == S::cover_vector ? surface("cover_vector")
                                                            : surface("kernel_summation"),
                                  cover};
    const normals::Outputs<Dim> out{p.vector(std::string("normal_") + name),
                                    p.vector(std::string("nhat_") + name)};
    compute_normals(scheme, grid, kernel, in, model.epsilon, out, n);
  }

  // prescribed outward normals nhat = (r - r_centre) / |r - r_centre| on every particle
  const auto& prescribed = p.vector("nhat_prescribed");
  const auto& all = p.index("band_all");
  const auto x = p.x;
  Kokkos::parallel_for(
      "tensio::interface_analysis::prescribed_normals", each_particle(n),
      KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> r = load<Dim>(x, i) - centre;
        store<Dim>(prescribed, i, (1.0 / norm(r)) * r);
        all(i) = 1;
      });
  const auto& corrected = p.vector("nhat_color_gradient_corrected");
  const auto& in_band = p.index("band");
  normals::band<Dim>(grid, p.x, corrected, surface("kernel_summation"), normals::Band::transition,
                     in_band, n);
  for (const auto& [formula, name] : curvature::formulas) {
    compute_curvature(formula, grid, kernel, p.x, volume, prescribed, all, inverse,
                      p.scalar(std::string("curvature_prescribed_") + name), model.min_det, n);
    compute_curvature(formula, grid, kernel, p.x, volume, corrected, in_band, inverse,
                      p.scalar(std::string("curvature_") + name), model.min_det, n);
  }
  using D = surface_force::Delta;
  const auto& normal = p.vector("normal_color_gradient_corrected");
  const std::pair<D, const char*> deltas[] = {
      {D::gradient, "gradient"}, {D::inverse_dx, "inverse_dx"}, {D::kernel, "kernel"}};
  for (const auto& [option, name] : deltas)
    compute_delta(option, grid, kernel, p.x, normal, surface("kernel_summation"), 1.0, model.dx,
                  p.scalar(std::string("delta_") + name), n);
  return fallbacks;
}

} // namespace tensio
