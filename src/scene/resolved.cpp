#include "scene/resolved.hpp"

#include <cstdio>
#include <sstream>

namespace tensio {
namespace {

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string exact(const Vec3& v, int dimension) {
  std::string s = "[";
  for (int d = 0; d < dimension; ++d)
    s += (d ? ", " : "") + exact(v[d]);
  return s + "]";
}

std::string boolean(bool b) {
  return b ? "true" : "false";
}

} // namespace

ResolvedKeys state_keys(const Scene& s) {
  const int dim = s.dimension;
  const SurfaceTension& t = s.surface_tension;
  return {
      {"case.dimension", std::to_string(dim)},
      {"case.reference", s.reference},
      {"geometry.shape", s.shape},
      {"geometry.dx", exact(s.dx)},
      {"geometry.lattice", s.lattice},
      {"geometry.initial_pressure", s.initial_pressure},
      {"geometry.center", exact(s.center, dim)},
      {"geometry.radius", exact(s.radius)},
      {"geometry.size", exact(s.size, dim)},
      {"geometry.hole_radius", exact(s.hole_radius)},
      {"geometry.corner_radius", exact(s.corner_radius)},
      {"geometry.perturbation", exact(s.perturbation)},
      {"geometry.wavelength", exact(s.wavelength)},
      {"domain.min", exact(s.domain_min, dim)},
      {"domain.max", exact(s.domain_max, dim)},
      {"fluid.rho0", exact(s.rho0)},
      {"fluid.mu", exact(s.mu)},
      {"fluid.sigma", exact(s.sigma)},
      {"fluid.c0", s.c0_from_rule ? "the rule" : exact(s.c0)},
      {"fluid.gamma", exact(s.gamma)},
      {"fluid.negative_pressure", boolean(s.negative_pressure)},
      {"fluid.density_diffusion", exact(s.density_diffusion)},
      {"fluid.u_ref", exact(s.u_ref)},
      {"fluid.l_ref", exact(s.l_ref)},
      {"kernel.name", s.kernel},
      {"kernel.support_over_dx", exact(s.support_over_dx)},
      {"kernel.normalise_gradient", boolean(s.normalise_gradient)},
      {"initial_velocity.type", s.velocity},
      {"initial_velocity.value", exact(s.velocity_value, dim)},
      {"initial_velocity.u0", exact(s.u0)},
      {"initial_velocity.r0", exact(s.r0)},
      {"body_force.gravity", exact(s.gravity, dim)},
      {"walls.type", s.walls},
      {"walls.min", exact(s.walls_min, dim)},
      {"walls.max", exact(s.walls_max, dim)},
      {"walls.layers", std::to_string(s.wall_layers)},
      {"walls.contact_angle", exact(s.contact_angle)},
      {"surface_tension.method", t.method},
      {"surface_tension.detection", t.detection},
      {"surface_tension.normals", t.normals},
      {"surface_tension.force", t.force},
      {"surface_tension.artificial_stress", exact(t.artificial_stress)},
      {"surface_tension.curvature", t.curvature},
      {"surface_tension.curvature_at", t.curvature_at},
      {"surface_tension.balanced_curvature", t.balanced_curvature},
      {"surface_tension.delta", t.needs_delta() ? t.delta : "none"},
      {"surface_tension.band", t.band},
      {"surface_tension.coefficient", !t.needs_delta()    ? "none"
                                      : t.normalise_delta ? "computed"
                                                          : exact(t.coefficient)},
      {"surface_tension.normalise_delta", boolean(t.normalise_delta)},
      {"surface_tension.allow_correction_matrix", boolean(t.allow_correction_matrix)},
      {"detection.threshold", exact(t.threshold)},
      {"detection.candidate_threshold", exact(t.candidate_threshold)},
      {"detection.cone_angle", exact(t.cone_angle)},
      {"detection.sector_radius_over_rc", exact(t.sector_radius_over_rc)},
      {"detection.sectors", std::to_string(t.sectors)},
      {"detection.combined_with", t.combined_with},
      {"normals.epsilon_dx", exact(t.epsilon_dx)},
      {"shifting.method", s.shifting},
      {"shifting.coefficient", exact(s.shifting_coefficient)},
      {"shifting.max_over_dx", exact(s.shifting_max_over_dx)},
      {"neighbours.skin_over_dx", exact(s.skin_over_dx)},
      {"viscosity.integration", s.viscosity_integration},
      {"viscosity.form", s.viscosity_form},
      {"viscosity.artificial", exact(s.artificial_viscosity)},
      {"viscosity.tolerance", exact(s.viscosity_tolerance)},
      {"viscosity.max_iterations", std::to_string(s.viscosity_max_iterations)},
  };
}

std::string to_text(const ResolvedKeys& keys) {
  std::string text;
  for (const auto& [key, value] : keys)
    text += key + " = " + value + "\n";
  return text;
}

ResolvedKeys from_text(const std::string& text) {
  ResolvedKeys keys;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(" = ");
    if (at != std::string::npos)
      keys.emplace_back(line.substr(0, at), line.substr(at + 3));
  }
  return keys;
}

std::vector<std::string> restart_mismatches(const Scene& scene, const std::string& checkpoint_keys,
                                            const std::string& checkpoint) {
  const ResolvedKeys saved = from_text(checkpoint_keys);
  std::vector<std::string> messages;
  for (const auto& [key, value] : state_keys(scene)) {
    std::string before = "(no value)";
    for (const auto& [k, v] : saved)
      if (k == key)
        before = v;
    // a key that the checkpoint does not list came after it was written; left at its default, it
    // keeps the behaviour from before it existed (each new key's default does)
    if (before == "(no value)" && scene.locations.count(key) == 0)
      continue;
    if (before != value)
      messages.push_back(scene.where(key) + ": " + key + " = " + value + ", but " + before +
                         " in the checkpoint " + checkpoint +
                         ": a restart continues the checkpoint's state, so every key but run.*, "
                         "output.* and case.description must be as it was");
  }
  return messages;
}

} // namespace tensio
