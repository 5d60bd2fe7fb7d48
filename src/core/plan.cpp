#include "core/plan.hpp"

#include "kernels/curvature_table.hpp"
#include "kernels/delta_table.hpp"
#include "kernels/detection_table.hpp"
#include "kernels/normals_table.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace tensio {

namespace {

// The derived fields of the step stages: kind, and whether snapshots hold them.
const FieldSpec& step_field(const std::string& name) {
  using K = FieldKind;
  static const FieldSpec fields[] = {{"p", K::scalar},           {"volume", K::scalar, false},
                                     {"drho", K::scalar, false}, {"colour", K::scalar},
                                     {"surface", K::index},      {"candidate", K::index, false},
                                     {"cover", K::vector},       {"correction", K::matrix, false},
                                     {"normal", K::vector},      {"nhat", K::vector},
                                     {"band", K::index},         {"curvature", K::scalar},
                                     {"delta", K::scalar},       {"shift", K::vector, false}};
  for (const FieldSpec& f : fields)
    if (f.name == name)
      return f;
  throw std::logic_error("no step field '" + name + "'");
}

// A stage with the step fields it reads and writes.
Stage stage(StageId id, std::string name, std::string detail, std::vector<std::string> reads = {},
            const std::vector<std::string>& writes = {}) {
  Stage s{id, std::move(name), std::move(detail), std::move(reads), {}};
  for (const auto& w : writes)
    s.writes.push_back(step_field(w));
  return s;
}

} // namespace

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

// The surface-tension stages (methods.md, steps 1 to 5) with the fields each needs of the others.
void add_interface_stages(const Scene& s, std::vector<Stage>& stages) {
  const SurfaceTension& t = s.surface_tension;
  stages.push_back(
      stage(StageId::colour, "colour", "c_i = sum_j V_j W_ij", {"volume"}, {"colour"}));
  if (t.needs_surface_set()) {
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
    std::vector<std::string> writes = {"surface"};
    if (t.detection == "combined")
      writes.push_back("candidate");
    if (t.computes_cover_vector())
      writes.push_back("cover");
    stages.push_back(stage(StageId::detection, "detection", d.str(), {"colour"}, writes));
  }
  if (t.needs_correction_matrix())
    stages.push_back(stage(StageId::correction_matrix, "correction_matrix",
                           "L_i^-1, identity where |det L_i| is tiny", {"volume"}, {"correction"}));
  std::vector<std::string> normal_inputs = {"volume", "colour"};
  if (t.normals == "color_gradient_corrected")
    normal_inputs.push_back("correction");
  if (t.normals == "ordoubadi" || t.normals == "cover_vector")
    normal_inputs.push_back("surface");
  if (t.normals == "cover_vector")
    normal_inputs.push_back("cover");
  std::ostringstream eps;
  eps << t.normals << ", |n| > " << t.epsilon_dx << " / dx";
  stages.push_back(
      stage(StageId::normals, "normals", eps.str(), normal_inputs, {"normal", "nhat"}));
  std::vector<std::string> band_inputs = {"nhat"};
  if (t.band != "filter")
    band_inputs.push_back("surface");
  stages.push_back(stage(StageId::band, "band", t.band, band_inputs, {"band"}));
  if (t.needs_curvature()) {
    std::vector<std::string> inputs = {"volume", "nhat", "band"};
    if (t.curvature == "sirotkin")
      inputs.push_back("correction");
    stages.push_back(stage(StageId::curvature, "curvature", t.curvature, inputs, {"curvature"}));
  }
  if (t.needs_curvature() && t.curvature_at == "interface")
    stages.push_back(
        stage(StageId::curvature_at_interface, "curvature_at_interface",
              "kappa / (1 + kappa s / (d - 1)), s the depth below the surface + dx / 2",
              {"nhat", "surface", "band", "curvature"}, {"curvature"}));
  std::ostringstream delta;
  delta << t.delta << ", lambda ";
  if (t.normalise_delta)
    delta << "normalised on a flat surface";
  else
    delta << t.coefficient;
  std::vector<std::string> delta_inputs = {"normal"};
  if (t.delta != "gradient")
    delta_inputs.push_back("surface");
  stages.push_back(
      stage(StageId::surface_delta, "surface_delta", delta.str(), delta_inputs, {"delta"}));
}

Stage surface_force_stage(const SurfaceTension& t) {
  std::ostringstream force;
  if (t.force == "css") {
    force << "CSS: tau = sigma delta (I - nhat nhat) on the band, a += sum_j (V_i^2 + V_j^2) (1 - "
          << t.artificial_stress << " f_ij^4) (tau_i + tau_j) / 2 . grad W_ij / m_i";
    return stage(StageId::surface_force, "surface_force", force.str(),
                 {"volume", "nhat", "delta", "band"});
  }
  force << "CSF: a += -sigma kappa nhat delta / rho on the band";
  return stage(StageId::surface_force, "surface_force", force.str(),
               {"curvature", "nhat", "delta", "band"});
}

void add_writes(const std::vector<Stage>& stages, std::vector<FieldSpec>& fields) {
  for (const Stage& s : stages)
    for (const FieldSpec& w : s.writes)
      if (std::none_of(fields.begin(), fields.end(),
                       [&](const FieldSpec& f) { return f.name == w.name; }))
        fields.push_back(w);
}

} // namespace

void derive_fields(Plan& plan) {
  plan.fields.clear();
  for (const auto* stages : {&plan.setup, &plan.step, &plan.output})
    add_writes(*stages, plan.fields);
  for (const auto* stages : {&plan.setup, &plan.step, &plan.output})
    for (const Stage& s : *stages)
      for (const std::string& r : s.reads)
        if (!plan.has_field(r))
          throw std::logic_error("the plan's stage " + s.name + " reads the field '" + r +
                                 "', which no stage of the plan writes");
}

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
  const Stage binning = stage(StageId::binning, "binning", "cells of r_c, stable sort");
  std::ostringstream tait;
  tait << "Tait, gamma " << s.gamma << (s.negative_pressure ? "" : ", p >= 0");
  const Stage eos =
      stage(StageId::equation_of_state, "equation_of_state", tait.str(), {}, {"p", "volume"});
  const Stage momentum = stage(StageId::momentum, "momentum", terms, {"volume", "p"});
  plan.setup = {binning};
  if (!s.integrate) {
    if (s.reference == "static_disk")
      plan.setup.push_back({StageId::interface_analysis,
                            "interface_analysis",
                            "every detection, normal, curvature and delta",
                            {},
                            interface_analysis_fields()});
    derive_fields(plan);
    return plan;
  }
  std::vector<Stage> forces = {eos};
  if (s.has_walls())
    forces.push_back(stage(StageId::wall_boundary, "wall_boundary",
                           "Adami 2012: wall p, rho, no-slip v from the liquid", {"p"}));
  const bool surface_tension = s.surface_tension.active();
  if (surface_tension)
    add_interface_stages(s, forces);
  forces.push_back(momentum);
  if (s.has_walls())
    forces.push_back(stage(StageId::wall_momentum, "wall_momentum",
                           "pressure and no-slip viscous terms of the walls", {"volume", "p"}));
  if (surface_tension)
    forces.push_back(surface_force_stage(s.surface_tension));
  plan.setup.insert(plan.setup.end(), forces.begin(), forces.end());
  const Stage check = stage(StageId::state_check, "state_check", "finite, inside the domain");
  const Stage kick = stage(StageId::kick, "kick", "v += dt/2 a");
  plan.step = {
      stage(StageId::time_step, "time_step",
            s.dt > 0.0               ? "fixed"
            : s.implicit_viscosity() ? "acoustic, capillary, body-force limits (viscosity implicit)"
                                     : "acoustic, viscous, capillary, body-force limits"),
      kick,
      stage(StageId::continuity_density, "continuity_density",
            s.density_diffusion > 0.0 ? "d rho/dt from the velocity divergence, density diffusion"
                                      : "d rho/dt from the velocity divergence",
            {"volume"}, {"drho"}),
  };
  if (s.has_walls())
    plan.step.push_back(stage(StageId::wall_continuity, "wall_continuity",
                              "the walls' share of d rho/dt", {"drho"}, {"drho"}));
  plan.step.push_back(stage(StageId::drift, "drift", "x += dt v, rho += dt d rho/dt", {"drho"}));
  if (s.shifting != "none")
    plan.step.push_back(stage(StageId::shifting, "shifting",
                              "Lind 2012 / Sun 2017: full in the bulk, tangential at the surface",
                              {"volume", "surface", "nhat"}, {"shift"}));
  plan.step.push_back(check);
  plan.step.push_back(binning);
  plan.step.insert(plan.step.end(), forces.begin(), forces.end());
  plan.step.push_back(kick);
  if (s.implicit_viscosity())
    plan.step.push_back(stage(StageId::implicit_viscosity, "implicit_viscosity",
                              "backward Euler (M + dt K) v = M v*, Jacobi-CG per component",
                              {"volume"}));
  plan.step.push_back(check);
  if (s.reference == "dam_break")
    plan.output.push_back({StageId::detection_analysis,
                           "detection_analysis",
                           "every detection method, for the snapshot",
                           {},
                           detection_analysis_fields()});
  derive_fields(plan);
  return plan;
}

} // namespace tensio
