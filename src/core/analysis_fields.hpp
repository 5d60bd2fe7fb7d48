#pragma once
// The fields of the analysis stages as typed Views, bound once when the particles are loaded,
// by the names that the plan allocated them under (plan.cpp): one per detection method, normal
// scheme, curvature formula and delta, in the order of their tables.
#include "core/particles.hpp"
#include "kernels/curvature_table.hpp"
#include "kernels/delta_table.hpp"
#include "kernels/detection_table.hpp"
#include "kernels/normals_table.hpp"

#include <iterator>

namespace tensio {

// The dam break's snapshot analysis: every detection method on the same particles.
template <int Dim>
struct DetectionAnalysisFields {
  ScalarField volume, colour;
  VectorField<Dim> cover;
  IndexField candidate;
  IndexField surface[std::size(detection::analysed)]; // surface_<method>

  // The surface flags of a method that is not combined.
  const IndexField& surface_of(DetectionMethod method) const {
    for (std::size_t k = 0; k < std::size(detection::analysed); ++k)
      if (detection::analysed[k].method == method)
        return surface[k];
    throw std::logic_error("the detection analysis has no single method of that kind");
  }
};

// The static disk's analysis: the detection's fields and every normal, curvature and delta.
template <int Dim>
struct InterfaceAnalysisFields {
  DetectionAnalysisFields<Dim> detection;
  MatrixField<Dim> correction;
  VectorField<Dim> normal[std::size(normals::schemes)], nhat[std::size(normals::schemes)];
  VectorField<Dim> nhat_prescribed;
  IndexField near_surface, band_all, band;
  ScalarField curvature_prescribed[std::size(curvature::formulas)];
  ScalarField curvature[std::size(curvature::formulas)];
  ScalarField delta[std::size(surface_force::deltas)];
};

template <int Dim>
DetectionAnalysisFields<Dim> bind_detection_analysis(const Particles<Dim>& p) {
  DetectionAnalysisFields<Dim> f;
  f.volume = p.scalar(step_field_entry(StepField::volume).name);
  f.colour = p.scalar(step_field_entry(StepField::colour).name);
  f.cover = p.vector(step_field_entry(StepField::cover).name);
  f.candidate = p.index(step_field_entry(StepField::candidate).name);
  for (std::size_t k = 0; k < std::size(detection::analysed); ++k)
    f.surface[k] = p.index(surface_field(detection::analysed[k].name));
  return f;
}

template <int Dim>
InterfaceAnalysisFields<Dim> bind_interface_analysis(const Particles<Dim>& p) {
  InterfaceAnalysisFields<Dim> f;
  f.detection = bind_detection_analysis(p);
  f.correction = p.matrix(step_field_entry(StepField::correction).name);
  for (std::size_t k = 0; k < std::size(normals::schemes); ++k) {
    f.normal[k] = p.vector(normal_field(normals::schemes[k].name));
    f.nhat[k] = p.vector(nhat_field(normals::schemes[k].name));
  }
  f.nhat_prescribed = p.vector(nhat_field("prescribed"));
  f.near_surface = p.index(step_field_entry(StepField::near_surface).name);
  f.band_all = p.index(band_all_field);
  f.band = p.index(step_field_entry(StepField::band).name);
  for (std::size_t k = 0; k < std::size(curvature::formulas); ++k) {
    f.curvature_prescribed[k] = p.scalar(curvature_field(curvature::formulas[k].name, true));
    f.curvature[k] = p.scalar(curvature_field(curvature::formulas[k].name, false));
  }
  for (std::size_t k = 0; k < std::size(surface_force::deltas); ++k)
    f.delta[k] = p.scalar(delta_field(surface_force::deltas[k].name));
  return f;
}

} // namespace tensio
