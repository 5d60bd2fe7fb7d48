#pragma once
// The static-disk analysis (the paper's figures 3 to 5): every detection method, every normal
// scheme, every curvature formula with prescribed and with computed normals, and every surface
// delta, evaluated on the same particles and written to fields of their own
// (interface_analysis_fields() in plan.cpp). Geometry only: nothing moves.
// On several ranks (issue 19) the loops over neighbours run over the owned particles, and
// refresh(names) copies what a group of kernels wrote into the ghosts before a later group reads
// it from the neighbours (a no-op on one rank).
#include "core/detection_analysis.hpp"

#include <functional>
#include <string>
#include <vector>

namespace tensio {

using Refresh = std::function<void(const std::vector<std::string>&)>;

// Returns this rank's number of correction-matrix fallbacks.
template <int Dim, class Shape>
int analyse_interface(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                      const InterfaceModel& model, const Vec<Dim>& centre, const Particles<Dim>& p,
                      const InterfaceAnalysisFields<Dim>& f, const Refresh& refresh) {
  const int n = p.owned;
  const auto& d = f.detection;
  analyse_detection(neighbors, kernel, model, walls::WallSet<Dim>(), p, d);
  PairKernel pairs; // of the correction matrix, the normals, the curvatures and the kernel delta
  pair_kernel::values(neighbors, kernel, p.x, true, pairs, n);
  std::vector<std::string> detected = {step_field_entry(StepField::colour).name,
                                       step_field_entry(StepField::cover).name,
                                       step_field_entry(StepField::candidate).name};
  for (const auto& method : detection::analysed)
    detected.push_back(surface_field(method.name));
  refresh(detected);
  const IndexField& summation = d.surface_of(DetectionMethod::kernel_summation);
  // every scheme and formula on every particle: the correction matrix and the normals everywhere
  const int fallbacks = correction::inverse_correction_matrix(
      neighbors, pairs, p.x, d.volume, f.correction, model.min_det, IndexField(), n);
  using S = normals::Scheme;
  for (std::size_t k = 0; k < std::size(normals::schemes); ++k) {
    const S scheme = normals::schemes[k].scheme;
    const normals::Inputs<Dim> in{
        p.x,
        d.volume,
        d.colour,
        f.correction,
        scheme == S::cover_vector ? d.surface_of(DetectionMethod::cover_vector) : summation,
        d.cover,
        IndexField()};
    compute_normals(scheme, neighbors, pairs, kernel, in, model.epsilon, {f.normal[k], f.nhat[k]},
                    n);
  }
  std::vector<std::string> normals = {step_field_entry(StepField::correction).name};
  for (const auto& scheme : normals::schemes) {
    normals.push_back(normal_field(scheme.name));
    normals.push_back(nhat_field(scheme.name));
  }
  refresh(normals);

  // prescribed outward normals nhat = (r - r_centre) / |r - r_centre| on every particle, the
  // ghosts too
  const auto prescribed = f.nhat_prescribed;
  const auto all = f.band_all;
  const auto x = p.x;
  Kokkos::parallel_for(
      "tensio::interface_analysis::prescribed_normals", each_particle(p.n),
      KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> r = load<Dim>(x, i) - centre;
        store<Dim>(prescribed, i, (1.0 / norm(r)) * r);
        all(i) = 1;
      });
  const auto corrected = static_cast<std::size_t>(S::color_gradient_corrected);
  normals::near_surface<Dim>(neighbors, p.x, summation, f.near_surface, n);
  normals::band<Dim>(f.nhat[corrected], f.near_surface, f.band, n);
  refresh({step_field_entry(StepField::band).name});
  for (std::size_t k = 0; k < std::size(curvature::formulas); ++k) {
    const auto formula = curvature::formulas[k].formula;
    compute_curvature(formula, neighbors, pairs, kernel, p.x, d.volume, prescribed, all,
                      f.correction, summation, model.dx, f.curvature_prescribed[k], model.min_det,
                      n);
    compute_curvature(formula, neighbors, pairs, kernel, p.x, d.volume, f.nhat[corrected], f.band,
                      f.correction, summation, model.dx, f.curvature[k], model.min_det, n);
  }
  for (std::size_t k = 0; k < std::size(surface_force::deltas); ++k)
    compute_delta(surface_force::deltas[k].value, neighbors, pairs, kernel, p.x,
                  f.normal[corrected], summation, 1.0, model.dx, f.delta[k], n);
  return fallbacks;
}

} // namespace tensio
