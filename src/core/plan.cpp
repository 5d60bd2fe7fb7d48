#include "core/plan.hpp"

#include "kernels/curvature_table.hpp"
#include "kernels/delta_table.hpp"
#include "kernels/detection_table.hpp"
#include "kernels/normals_table.hpp"

#include <algorithm>
#include <sstream>

namespace tensio {

bool Plan::has_field(const std::string& name) const {
  return std::any_of(fields.begin(), fields.end(),
                     [&](const FieldSpec& f) { return f.name == name; });
}

bool Plan::has_stage(StageId id) const {
  const auto is = [id](const Stage& s) { return s.id == id; };
  return std::any_of(setup.begin(), setup.end(), is) || std::any_of(step.begin(), step.end(), is);
}

std::string Plan::describe() const {
  std::ostringstream out;
  const auto list = [&out](const char* title, const std::vector<Stage>& stages) {
    out << title << ":\n";
    if (stages.empty())
      out << "  (none)\n";
    for (std::size_t k = 0; k < stages.size(); ++k)
      out << "  " << k + 1 << ". " << stages[k].name
          << (stages[k].detail.empty() ? "" : " (" + stages[k].detail + ")") << "\n";
  };
  list("setup", setup);
  list("step", step);
  if (!output.empty())
    list("before each snapshot", output);
  out << "fields: id x v a rho m";
  for (const auto& f : fields)
    out << " " << f.name;
  out << "\n";
  return out.str();
}

std::vector<FieldSpec> detection_analysis_fields() {
  using K = FieldKind;
  std::vector<FieldSpec> f = {{"volume", K::scalar, false},
                              {"colour", K::scalar},
                              {"cover", K::vector},
                              {"candidate", K::index, false}};
  for (const auto& d : detection::analysed)
    f.push_back({std::string("surface_") + d.name, K::index});
  return f;
}

std::vector<FieldSpec> interface_analysis_fields() {
  using K = FieldKind;
  std::vector<FieldSpec> f = detection_analysis_fields();
  f.push_back({"correction", K::matrix, false});
  for (const auto& s : normals::schemes) {
    f.push_back({std::string("normal_") + s.name, K::vector});
    f.push_back({std::string("nhat_") + s.name, K::vector});
  }
  f.push_back({"nhat_prescribed", K::vector});
  f.push_back({"band_all", K::index, false});
  f.push_back({"band", K::index});
  for (const auto& c : curvature::formulas) {
    f.push_back({std::string("curvature_prescribed_") + c.name, K::scalar});
    f.push_back({std::string("curvature_") + c.name, K::scalar});
  }
  for (const auto& d : surface_force::deltas)
    f.push_back({std::string("delta_") + d.name, K::scalar});
  return f;
}

namespace {

void add_interface_stages(const Scene& s, Plan& plan, std::vector<Stage>& stages) {
  using K = FieldKind;
  const SurfaceTension& t = s.surface_tension;
  const bool cover_needed = t.detection == "cover_vector" || t.normals == "cover_vector" ||
                            (t.detection == "combined" && t.combined_with == "cover_vector");
  plan.fields.push_back({"colour", K::scalar});
  stages.push_back({StageId::colour, "colour", "c_i = sum_j V_j W_ij"});
  if (t.needs_surface_set()) {
    plan.fields.push_back({"surface", K::index});
    std::ostringstream d;
    if (t.detection == "kernel_summation")
      d << "kernel summation, c < " << t.threshold;
    else if (t.detection == "cover_vector")
      d << "cover vector, cone " << t.cone_angle << " deg";
    else if (t.detection == "disk_sectors")
      d << "disk sectors, " << (s.dimension == 2 ? std::to_string(t.sectors) : "26")
        << " sectors, radius " << t.sector_radius_over_rc << " r_c";
    else
      d << "combined: c < " << t.candidate_threshold << ", then " << t.combined_with;
    if (t.detection == "combined")
      plan.fields.push_back({"candidate", K::index, false});
    stages.push_back({StageId::detection, "detection", d.str()});
  }
  if (cover_needed)
    plan.fields.push_back({"cover", K::vector});
  if (t.needs_correction_matrix()) {
    plan.fields.push_back({"correction", K::matrix, false});
    stages.push_back({StageId::correction_matrix, "correction_matrix",
                      "L_i^-1, identity where |det L_i| is tiny"});
  }
  plan.fields.push_back({"normal", K::vector});
  plan.fields.push_back({"nhat", K::vector});
  plan.fields.push_back({"band", K::index});
  if (t.needs_curvature())
    plan.fields.push_back({"curvature", K::scalar});
  plan.fields.push_back({"delta", K::scalar});
  std::ostringstream eps;
  eps << t.normals << ", |n| > " << t.epsilon_dx << " / dx";
  stages.push_back({StageId::normals, "normals", eps.str()});
  stages.push_back({StageId::band, "band", t.band});
  if (t.needs_curvature())
    stages.push_back({StageId::curvature, "curvature", t.curvature});
  if (t.needs_curvature() && t.curvature_at == "interface")
    stages.push_back({StageId::curvature_at_interface, "curvature_at_interface",
                      "kappa / (1 + kappa s / (d - 1)), s the depth below the surface + dx / 2"});
  std::ostringstream delta;
  delta << t.delta << ", lambda ";
  if (t.normalise_delta)
    delta << "normalised on a flat surface";
  else
    delta << t.coefficient;
  stages.push_back({StageId::surface_delta, "surface_delta", delta.str()});
}

} // namespace

Plan make_plan(const Scene& s) {
  Plan plan;
  std::string terms = "pressure";
  if (s.mu > 0.0 && !s.implicit_viscosity())
    terms += ", viscous";
  bool gravity = false;
  for (double g : s.gravity)
    gravity = gravity || g != 0.0;
  if (gravity)
    terms += ", gravity";
  const Stage binning{StageId::binning, "binning", "cells of r_c, stable sort"};
  std::ostringstream tait;
  tait << "Tait, gamma " << s.gamma << (s.negative_pressure ? "" : ", p >= 0");
  const Stage eos{StageId::equation_of_state, "equation_of_state", tait.str()};
  const Stage momentum{StageId::momentum, "momentum", terms};
  plan.setup = {binning};
  if (!s.integrate) {
    if (s.reference == "static_disk") {
      plan.fields = interface_analysis_fields();
      plan.setup.push_back({StageId::interface_analysis, "interface_analysis",
                            "every detection, normal, curvature and delta"});
    }
    return plan;
  }
  plan.fields.push_back({"p", FieldKind::scalar});
  plan.fields.push_back({"volume", FieldKind::scalar, false});
  plan.fields.push_back({"drho", FieldKind::scalar, false});
  std::vector<Stage> forces = {eos};
  const Stage wall_boundary{StageId::wall_boundary, "wall_boundary",
                            "Adami 2012: wall p, rho, no-slip v from the liquid"};
  if (s.has_walls())
    forces.push_back(wall_boundary);
  const bool surface_tension = s.surface_tension.active();
  if (surface_tension)
    add_interface_stages(s, plan, forces);
  forces.push_back(momentum);
  if (s.has_walls())
    forces.push_back({StageId::wall_momentum, "wall_momentum",
                      "pressure and no-slip viscous terms of the walls"});
  if (surface_tension) {
    std::ostringstream force;
    if (s.surface_tension.force == "css")
      force
          << "CSS: tau = sigma delta (I - nhat nhat) on the band, a += sum_j (V_i^2 + V_j^2) (1 - "
          << s.surface_tension.artificial_stress
          << " f_ij^4) (tau_i + tau_j) / 2 . grad W_ij / m_i";
    else
      force << "CSF: a += -sigma kappa nhat delta / rho on the band";
    forces.push_back({StageId::surface_force, "surface_force", force.str()});
  }
  plan.setup.insert(plan.setup.end(), forces.begin(), forces.end());
  const Stage check{StageId::state_check, "state_check", "finite, inside the domain"};
  plan.step = {
      {StageId::time_step, "time_step",
       s.dt > 0.0               ? "fixed"
       : s.implicit_viscosity() ? "acoustic, capillary, body-force limits (viscosity implicit)"
                                : "acoustic, viscous, capillary, body-force limits"},
      {StageId::kick, "kick", "v += dt/2 a"},
      {StageId::continuity_density, "continuity_density",
       s.density_diffusion > 0.0 ? "d rho/dt from the velocity divergence, density diffusion"
                                 : "d rho/dt from the velocity divergence"},
  };
  if (s.has_walls())
    plan.step.push_back(
        {StageId::wall_continuity, "wall_continuity", "the walls' share of d rho/dt"});
  plan.step.push_back({StageId::drift, "drift", "x += dt v, rho += dt d rho/dt"});
  if (s.shifting != "none") {
    plan.fields.push_back({"shift", FieldKind::vector, false});
    plan.step.push_back({StageId::shifting, "shifting",
                         "Lind 2012 / Sun 2017: full in the bulk, tangential at the surface"});
  }
  plan.step.push_back(check);
  plan.step.push_back(binning);
  plan.step.insert(plan.step.end(), forces.begin(), forces.end());
  plan.step.push_back({StageId::kick, "kick", "v += dt/2 a"});
  if (s.implicit_viscosity())
    plan.step.push_back({StageId::implicit_viscosity, "implicit_viscosity",
                         "backward Euler (M + dt K) v = M v*, Jacobi-CG per component"});
  plan.step.push_back(check);
  if (s.reference == "dam_break") {
    for (const auto& f : detection_analysis_fields())
      if (!plan.has_field(f.name))
        plan.fields.push_back(f);
    plan.output.push_back({StageId::detection_analysis, "detection_analysis",
                           "every detection method, for the snapshot"});
  }
  return plan;
}

} // namespace tensio
