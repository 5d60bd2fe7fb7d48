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

using F = StepField;

// A stage with the step fields it reads (of its neighbours too, or of its own particles only)
// and writes (step_field_table.hpp).
Stage stage(StageId id, std::string name, std::string detail, const std::vector<F>& reads = {},
            const std::vector<F>& writes = {}, const std::vector<F>& reads_own = {}) {
  Stage s{id, std::move(name), std::move(detail)};
  for (const F r : reads)
    s.reads.push_back(step_field_entry(r).name);
  for (const F w : writes) {
    const StepFieldEntry& e = step_field_entry(w);
    s.writes.push_back({e.name, e.kind, e.output});
  }
  for (const F r : reads_own)
    s.reads_own.push_back(step_field_entry(r).name);
  return s;
}

} // namespace

bool Plan::has_field(const std::string& name) const {
  return std::any_of(fields.begin(), fields.end(),
                     [&](const FieldSpec& f) { return f.name == name; });
}

bool Plan::has_stage(StageId id) const {
  const auto is = [id](const Stage& s) { return s.id == id; };
  return std::any_of(setup.begin(), setup.end(), is) || std::any_of(step.begin(), step.end(), is) ||
         std::any_of(output.begin(), output.end(), is);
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

std::string surface_field(const char* method) {
  return std::string("surface_") + method;
}
std::string normal_field(const char* scheme) {
  return std::string("normal_") + scheme;
}
std::string nhat_field(const char* scheme) {
  return std::string("nhat_") + scheme;
}
std::string curvature_field(const char* formula, bool prescribed_normals) {
  return std::string(prescribed_normals ? "curvature_prescribed_" : "curvature_") + formula;
}
std::string delta_field(const char* delta) {
  return std::string("delta_") + delta;
}

namespace {

FieldSpec spec(StepField f) {
  const StepFieldEntry& e = step_field_entry(f);
  return {e.name, e.kind, e.output};
}

} // namespace

std::vector<FieldSpec> detection_analysis_fields() {
  using K = FieldKind;
  std::vector<FieldSpec> f = {spec(F::volume), spec(F::colour), spec(F::cover), spec(F::candidate)};
  for (const auto& d : detection::analysed)
    f.push_back({surface_field(d.name), K::index});
  return f;
}

std::vector<FieldSpec> interface_analysis_fields() {
  using K = FieldKind;
  std::vector<FieldSpec> f = detection_analysis_fields();
  f.push_back(spec(F::correction));
  for (const auto& s : normals::schemes) {
    f.push_back({normal_field(s.name), K::vector});
    f.push_back({nhat_field(s.name), K::vector});
  }
  f.push_back({nhat_field("prescribed"), K::vector});
  f.push_back(spec(F::near_surface));
  f.push_back({band_all_field, K::index, false});
  f.push_back(spec(F::band));
  for (const auto& c : curvature::formulas) {
    f.push_back({curvature_field(c.name, true), K::scalar});
    f.push_back({curvature_field(c.name, false), K::scalar});
  }
  for (const auto& d : surface_force::deltas)
    f.push_back({delta_field(d.name), K::scalar});
  return f;
}

namespace {

// The surface-tension stages (methods.md, steps 1 to 5) with the fields each needs of the others.
void add_interface_stages(const Scene& s, std::vector<Stage>& stages) {
  const SurfaceTension& t = s.surface_tension;
  stages.push_back(
      stage(StageId::colour, "colour", "c_i = sum_j V_j W_ij", {F::volume}, {F::colour}));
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
    std::vector<F> writes = {F::surface};
    if (t.detection == "combined")
      writes.push_back(F::candidate);
    if (t.computes_cover_vector())
      writes.push_back(F::cover);
    stages.push_back(stage(StageId::detection, "detection", d.str(), {F::colour}, writes));
  }
  // The correction matrix and the normals are computed on the particles that read them: those
  // that may join the band (the rule's set: band_set) and, with shifting, those within r_c of a
  // surface particle, which the shifting moves along their normal (kernels/shifting.hpp).
  const bool near = t.band == "transition" || (t.band == "surface" && s.shifting != "none");
  if (near)
    stages.push_back(stage(StageId::near_surface, "near_surface",
                           "a surface particle within r_c: where the correction matrix and the "
                           "normals are computed",
                           {F::surface}, {F::near_surface}));
  std::vector<F> band_set, computed_on;
  if (t.band == "transition")
    band_set = {F::near_surface};
  else if (t.band == "surface")
    band_set = {F::surface};
  if (t.band != "filter")
    computed_on = {near ? F::near_surface : F::surface};
  const std::string where = t.band == "filter" ? ""
                            : near             ? ", within r_c of a surface particle"
                                               : ", on the surface particles";
  if (t.needs_correction_matrix())
    stages.push_back(stage(StageId::correction_matrix, "correction_matrix",
                           "L_i^-1 (identity where |det L_i| is tiny)" + where, {F::volume},
                           {F::correction}, computed_on));
  std::vector<F> normal_inputs = {F::volume, F::colour};
  if (t.normals == "color_gradient_corrected")
    normal_inputs.push_back(F::correction);
  if (t.normals == "ordoubadi" || t.normals == "cover_vector")
    normal_inputs.push_back(F::surface);
  if (t.normals == "cover_vector")
    normal_inputs.push_back(F::cover);
  std::ostringstream eps;
  eps << t.normals << ", |n| > " << t.epsilon_dx << " / dx" << where;
  stages.push_back(stage(StageId::normals, "normals", eps.str(), normal_inputs,
                         {F::normal, F::nhat}, computed_on));
  std::vector<F> band_inputs = band_set;
  band_inputs.push_back(F::nhat);
  stages.push_back(stage(StageId::band, "band", t.band, {}, {F::band}, band_inputs));
  if (s.has_walls()) {
    std::ostringstream adhesion;
    adhesion << "contact angle " << s.contact_angle
             << " deg: nhat -> n_w cos(theta) + t_w sin(theta) within r_c of a wall";
    stages.push_back(stage(StageId::wall_adhesion, "wall_adhesion", adhesion.str(),
                           {F::band, F::normal, F::nhat}, {F::normal, F::nhat, F::wall_contact}));
  }
  if (t.needs_curvature()) {
    std::vector<F> inputs = {F::volume, F::nhat, F::band};
    if (t.curvature == "sirotkin")
      inputs.push_back(F::correction);
    if (t.curvature == "surface_fit")
      inputs.push_back(F::surface);
    stages.push_back(stage(StageId::curvature, "curvature", t.curvature, inputs, {F::curvature}));
  }
  if (t.needs_curvature() && t.curvature_at == "interface")
    stages.push_back(
        stage(StageId::curvature_at_interface, "curvature_at_interface",
              "kappa / (1 + kappa s / (d - 1)), s the depth below the surface + dx / 2",
              {F::nhat, F::surface, F::band, F::curvature}, {F::curvature}));
  if (!t.needs_delta())
    return;
  std::ostringstream delta;
  delta << t.delta << ", lambda ";
  if (t.normalise_delta)
    delta << "normalised on a flat surface";
  else
    delta << t.coefficient;
  std::vector<F> delta_inputs = {F::normal};
  if (t.delta != "gradient")
    delta_inputs.push_back(F::surface);
  stages.push_back(
      stage(StageId::surface_delta, "surface_delta", delta.str(), delta_inputs, {F::delta}));
}

Stage surface_force_stage(const SurfaceTension& t) {
  std::ostringstream force;
  if (t.force == "css") {
    force << "CSS: tau = sigma delta (I - nhat nhat) on the band, a += sum_j (V_i^2 + V_j^2) (1 - "
          << t.artificial_stress << " f_ij^4) (tau_i + tau_j) / 2 . grad W_ij / m_i";
    return stage(StageId::surface_force, "surface_force", force.str(),
                 {F::volume, F::nhat, F::delta, F::band});
  }
  if (t.force == "balanced") {
    const bool surface = t.balanced_curvature == "surface";
    force << "balanced CSF: a += (sigma kappa_i - p_ref) sum_j (V_i^2 + V_j^2) grad W_ij / m_i on "
             "the band, kappa_i the "
          << (surface ? "surface particles'" : "band's")
          << " Shepard average; the pressure term's p_ref = (d - 1) sigma / R of the liquid's "
             "volume";
    std::vector<F> inputs = {F::curvature, F::volume, F::band};
    if (surface)
      inputs.push_back(F::surface);
    return stage(StageId::surface_force, "surface_force", force.str(), inputs);
  }
  force << "CSF: a += -sigma kappa nhat delta / rho on the band";
  return stage(StageId::surface_force, "surface_force", force.str(),
               {F::curvature, F::nhat, F::delta, F::band});
}

// The stages that add to the acceleration a, marked so (Stage::accelerates).
Stage accelerating(Stage s) {
  s.accelerates = true;
  return s;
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
      for (const auto* reads : {&s.reads, &s.reads_own})
        for (const std::string& r : *reads)
          if (!plan.has_field(r))
            throw std::logic_error("the plan's stage " + s.name + " reads the field '" + r +
                                   "', which no stage of the plan writes");
}

bool keeps_pair_values(const Plan& plan) {
  return plan.has_stage(StageId::colour);
}

namespace {

// The pair_kernel stage after each binning of an integrating plan, once its other stages are
// known (whether it keeps W_ij depends on them): the colour, the correction matrix, the normals,
// the curvature, the kernel delta, the momentum and the next step's continuity, which runs before
// the drift, read it
// (kernels/pair_kernel.hpp). The analyses, once a snapshot, take their own.
void add_pair_kernel(Plan& plan) {
  const Stage pairs =
      stage(StageId::pair_kernel, "pair_kernel",
            keeps_pair_values(plan) ? "W_ij and F_ij = dW/dr / r of every listed pair"
                                    : "F_ij = dW/dr / r of every listed pair");
  for (auto* stages : {&plan.setup, &plan.step})
    for (auto it = stages->begin(); it != stages->end(); ++it)
      if (it->id == StageId::binning)
        it = stages->insert(it + 1, pairs);
}

} // namespace

Plan make_plan(const Scene& s) {
  Plan plan;
  std::string terms = "pressure";
  if (s.mu > 0.0 && !s.implicit_viscosity())
    terms += ", viscous";
  if (s.artificial_viscosity > 0.0) {
    std::ostringstream alpha;
    alpha << ", artificial viscosity alpha " << s.artificial_viscosity;
    terms += alpha.str();
  }
  bool gravity = false;
  for (double g : s.gravity)
    gravity = gravity || g != 0.0;
  if (gravity)
    terms += ", gravity";
  const Stage binning = stage(StageId::binning, "binning", "cells of r_c, stable sort");
  std::ostringstream tait;
  const bool balanced = s.surface_tension.balanced();
  tait << "Tait, gamma " << s.gamma << (balanced ? ", background p_ref" : "")
       << (s.negative_pressure ? ""
           : balanced          ? ", p >= p_ref"
                               : ", p >= 0");
  const Stage eos =
      stage(StageId::equation_of_state, "equation_of_state", tait.str(), {}, {F::p, F::volume});
  const Stage momentum =
      accelerating(stage(StageId::momentum, "momentum", terms, {F::volume, F::p}));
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
                           "Adami 2012: wall p, rho, no-slip v from the liquid", {F::p}));
  const bool surface_tension = s.surface_tension.active();
  if (surface_tension)
    add_interface_stages(s, forces);
  forces.push_back(momentum);
  if (s.has_walls())
    forces.push_back(
        accelerating(stage(StageId::wall_momentum, "wall_momentum",
                           "pressure and no-slip viscous terms of the walls", {F::volume, F::p})));
  if (surface_tension)
    forces.push_back(accelerating(surface_force_stage(s.surface_tension)));
  if (surface_tension && s.has_walls())
    forces.push_back(
        accelerating(stage(StageId::contact_force, "contact_force",
                           "Young: the wall takes the CSF force's wall-normal part, "
                           "a -= w (f . n_w) n_w",
                           {F::wall_contact, F::curvature, F::nhat, F::delta, F::band})));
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
            {F::volume}, {F::drho}),
  };
  if (s.has_walls())
    plan.step.push_back(stage(StageId::wall_continuity, "wall_continuity",
                              "the walls' share of d rho/dt, with the mirrored velocity", {F::drho},
                              {F::drho}));
  plan.step.push_back(stage(StageId::drift, "drift", "x += dt v, rho += dt d rho/dt", {F::drho}));
  if (s.shifting != "none")
    plan.step.push_back(stage(StageId::shifting, "shifting",
                              "Lind 2012 / Sun 2017: full in the bulk, tangential at the surface",
                              {F::volume, F::surface, F::nhat}, {F::shift}));
  plan.step.push_back(check);
  plan.step.push_back(binning);
  plan.step.insert(plan.step.end(), forces.begin(), forces.end());
  plan.step.push_back(kick);
  if (s.implicit_viscosity())
    plan.step.push_back(stage(StageId::implicit_viscosity, "implicit_viscosity",
                              "backward Euler (M + dt K) v = M v*, Jacobi-CG per component",
                              {F::volume}));
  plan.step.push_back(check);
  if (s.reference == "dam_break")
    plan.output.push_back({StageId::detection_analysis,
                           "detection_analysis",
                           "every detection method, for the snapshot",
                           {},
                           detection_analysis_fields()});
  add_pair_kernel(plan);
  derive_fields(plan);
  return plan;
}

} // namespace tensio
