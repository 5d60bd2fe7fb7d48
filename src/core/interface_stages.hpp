#pragma once
// The interface model of a scene resolved to the kernels' enums once, and the host functions
// that pick the kernel instance for a runtime choice (the run's stages and the static-disk
// analysis both call them, with the fields to write).
#include "kernels/colour.hpp"
#include "kernels/correction_matrix.hpp"
#include "kernels/curvature.hpp"
#include "kernels/detection.hpp"
#include "kernels/detection_table.hpp"
#include "kernels/normals.hpp"
#include "kernels/surface_fit.hpp"
#include "kernels/surface_force.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tensio {

struct InterfaceModel {
  DetectionMethod detection = DetectionMethod::none;
  DetectionMethod combined_with = DetectionMethod::cover_vector;
  normals::Scheme normals = normals::Scheme::color_gradient;
  curvature::Formula curvature = curvature::Formula::morris;
  surface_force::Delta delta = surface_force::Delta::gradient;
  normals::Band band = normals::Band::filter;
  surface_force::Force force = surface_force::Force::csf;
  double artificial_stress = 0.3; // Monaghan's eps of the css force
  // the balanced force averages the surface particles' curvature, not the band's
  bool balanced_curvature_surface = false;
  double lambda = 1.0;
  double threshold = 0.9;
  double candidate_threshold = 0.97;
  double half_angle = 0.0; // radians
  double sector_radius = 0.0;
  int sectors = 8;
  double epsilon = 0.0; // 1/m
  double sigma = 0.0;
  double dx = 0.0;
  // the minimum |det L| below which the correction matrix falls back to the identity
  double min_det = 1e-3;
};

// The enum of a scene's choice, from its table (kernels/*_table.hpp); the scene reader has
// already refused any name the table does not hold.
template <class Entry, std::size_t N, class Member>
auto choice(const Entry (&table)[N], Member member, const std::string& name, const char* what) {
  for (const Entry& e : table)
    if (name == e.name)
      return e.*member;
  throw std::logic_error(std::string("unknown ") + what + " " + name);
}

inline DetectionMethod detection_method(const std::string& name) {
  return choice(detection::methods, &Choice<DetectionMethod>::value, name, "detection");
}

inline normals::Scheme normal_scheme(const std::string& name) {
  return choice(normals::schemes, &normals::SchemeEntry::scheme, name, "normal scheme");
}

inline curvature::Formula curvature_formula(const std::string& name) {
  return choice(curvature::formulas, &curvature::FormulaName::formula, name, "curvature formula");
}

inline surface_force::Delta delta_option(const std::string& name) {
  return choice(surface_force::deltas, &Choice<surface_force::Delta>::value, name, "surface delta");
}

inline normals::Band band_rule(const std::string& name) {
  return choice(normals::bands, &Choice<normals::Band>::value, name, "band");
}

// The detection parameters of a scene (used by every run, and by the static-disk analysis).
inline InterfaceModel interface_parameters(const Scene& s) {
  const SurfaceTension& t = s.surface_tension;
  InterfaceModel m;
  m.combined_with = detection_method(t.combined_with);
  m.lambda = t.coefficient;
  m.threshold = t.threshold;
  m.candidate_threshold = t.candidate_threshold;
  m.half_angle = 0.5 * t.cone_angle * tensio::pi / 180.0;
  m.sector_radius = t.sector_radius_over_rc * s.support_radius;
  m.sectors = t.sectors;
  m.epsilon = t.epsilon_dx / s.dx;
  m.sigma = s.sigma;
  m.dx = s.dx;
  return m;
}

// The scene's interface model, resolved.
inline InterfaceModel resolve_interface_model(const Scene& s) {
  InterfaceModel m = interface_parameters(s);
  const SurfaceTension& t = s.surface_tension;
  if (!t.active())
    return m;
  m.detection = detection_method(t.detection);
  m.normals = normal_scheme(t.normals);
  if (t.needs_curvature())
    m.curvature = curvature_formula(t.curvature);
  m.force = t.force == "css"        ? surface_force::Force::css
            : t.force == "balanced" ? surface_force::Force::balanced
                                    : surface_force::Force::csf;
  m.artificial_stress = t.artificial_stress;
  m.balanced_curvature_surface = t.balanced_curvature == "surface";
  if (t.needs_delta())
    m.delta = delta_option(t.delta);
  m.band = band_rule(t.band);
  return m;
}

// Surface flags by one method. cover receives b_i where the cover vector is computed.
template <int Dim>
void detect_surface(DetectionMethod method, const InterfaceModel& m, const NeighborList& neighbors,
                    const VectorField<Dim>& x, const walls::WallSet<Dim>& walls,
                    const ScalarField& colour, const IndexField& candidate,
                    const IndexField& surface, const VectorField<Dim>& cover, int n) {
  switch (method) {
  case DetectionMethod::kernel_summation:
    detection::kernel_summation(colour, m.threshold, surface, n);
    break;
  case DetectionMethod::cover_vector:
    detection::cover_vector<Dim>(neighbors, x, walls, m.half_angle, IndexField(), surface, cover,
                                 n);
    break;
  case DetectionMethod::disk_sectors:
    detection::disk_sectors<Dim>(neighbors, x, walls, m.sector_radius, m.sectors, IndexField(),
                                 surface, n);
    break;
  case DetectionMethod::combined:
    detection::kernel_summation(colour, m.candidate_threshold, candidate, n);
    if (m.combined_with == DetectionMethod::disk_sectors)
      detection::disk_sectors<Dim>(neighbors, x, walls, m.sector_radius, m.sectors, candidate,
                                   surface, n);
    else
      detection::cover_vector<Dim>(neighbors, x, walls, m.half_angle, candidate, surface, cover, n);
    break;
  case DetectionMethod::none:
    break;
  }
}

template <int Dim, class Shape>
void compute_normals(normals::Scheme scheme, const NeighborList& neighbors, const PairKernel& pairs,
                     const smoothing::Kernel<Shape, Dim>& kernel, const normals::Inputs<Dim>& in,
                     double epsilon, const normals::Outputs<Dim>& out, int n) {
  using S = normals::Scheme;
  switch (scheme) {
  case S::color_gradient:
    normals::interface_normals<S::color_gradient>(neighbors, pairs, kernel, in, epsilon, out, n);
    break;
  case S::color_gradient_corrected:
    normals::interface_normals<S::color_gradient_corrected>(neighbors, pairs, kernel, in, epsilon,
                                                            out, n);
    break;
  case S::russell:
    normals::interface_normals<S::russell>(neighbors, pairs, kernel, in, epsilon, out, n);
    break;
  case S::ordoubadi:
    normals::interface_normals<S::ordoubadi>(neighbors, pairs, kernel, in, epsilon, out, n);
    break;
  case S::cover_vector:
    normals::interface_normals<S::cover_vector>(neighbors, pairs, kernel, in, epsilon, out, n);
    break;
  }
}

template <int Dim, class Shape>
void compute_curvature(curvature::Formula formula, const NeighborList& neighbors,
                       const PairKernel& pairs, const smoothing::Kernel<Shape, Dim>& kernel,
                       const VectorField<Dim>& x, const ScalarField& volume,
                       const VectorField<Dim>& nhat, const IndexField& in_band,
                       const MatrixField<Dim>& inverse, const IndexField& surface, double dx,
                       const ScalarField& kappa, double min_det, int n) {
  using F = curvature::Formula;
  const auto run = [&](auto formula_constant) {
    curvature::curvature<decltype(formula_constant)::value>(
        neighbors, pairs, kernel, x, volume, nhat, in_band, inverse, kappa, min_det, n);
  };
  switch (formula) {
  case F::morris:
    return run(std::integral_constant<F, F::morris>{});
  case F::sirotkin:
    return run(std::integral_constant<F, F::sirotkin>{});
  case F::adami:
    return run(std::integral_constant<F, F::adami>{});
  case F::sirotkin_band:
    return run(std::integral_constant<F, F::sirotkin_band>{});
  case F::surface_fit:
    return curvature::surface_fit<Dim, Shape>(neighbors, pairs, kernel, x, nhat, surface, in_band,
                                              dx, kappa, n);
  }
}

template <int Dim, class Shape>
void compute_delta(surface_force::Delta option, const NeighborList& neighbors,
                   const PairKernel& pairs, const smoothing::Kernel<Shape, Dim>& kernel,
                   const VectorField<Dim>& x, const VectorField<Dim>& normal,
                   const IndexField& surface, double lambda, double dx, const ScalarField& delta,
                   int n) {
  using D = surface_force::Delta;
  switch (option) {
  case D::gradient:
    surface_force::surface_delta<D::gradient>(neighbors, pairs, kernel, x, normal, surface, lambda,
                                              dx, delta, n);
    break;
  case D::inverse_dx:
    surface_force::surface_delta<D::inverse_dx>(neighbors, pairs, kernel, x, normal, surface,
                                                lambda, dx, delta, n);
    break;
  case D::kernel:
    surface_force::surface_delta<D::kernel>(neighbors, pairs, kernel, x, normal, surface, lambda,
                                            dx, delta, n);
    break;
  }
}

} // namespace tensio
