#pragma once
// The plan: from a validated scene, the ordered stages it needs and the fields they use.
// A scene without time integration has no step stages; a scene without surface tension has no
// colour, detection, normal, curvature or force stage; method C has no correction matrix.
#include "core/step_field_table.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace tensio {

enum class StageId {
  binning,
  pair_kernel,
  time_step,
  kick,
  continuity_density,
  drift,
  state_check,
  equation_of_state,
  colour,
  detection,
  near_surface,
  correction_matrix,
  normals,
  band,
  curvature,
  curvature_at_interface,
  surface_delta,
  momentum,
  surface_force,
  interface_analysis,
  wall_boundary,
  wall_continuity,
  wall_momentum,
  wall_adhesion,
  contact_force,
  detection_analysis,
  shifting,
  implicit_viscosity,
};

struct FieldSpec {
  std::string name;
  FieldKind kind;
  bool output = true; // written to snapshots (scratch fields are not)
};

// A stage and the derived fields it touches (the state, id x v a rho m, is always there): what
// it reads must be written by a stage of the plan, and what it writes is allocated.
struct Stage {
  StageId id;
  std::string name;                    // as in the stage timers and the summary
  std::string detail;                  // the model or the terms it evaluates
  std::vector<std::string> reads = {}; // of the neighbours too: a halo refreshes them first
  std::vector<FieldSpec> writes = {};
  std::vector<std::string> reads_own = {}; // of the stage's own particles only: no refresh
  // adds to the acceleration a: a restart, whose checkpoint holds a, leaves it out of the setup
  bool accelerates = false;
};

struct Plan {
  std::vector<Stage> setup;  // once, before the first step
  std::vector<Stage> step;   // every step, in this order
  std::vector<Stage> output; // before each snapshot
  // derived fields beyond the state: those the stages write, in the order of their first write
  std::vector<FieldSpec> fields;

  bool has_field(const std::string& name) const;
  bool has_stage(StageId id) const;
  // One line per stage, as printed at start and by --dry-run.
  std::string describe() const;
};

Plan make_plan(const Scene& scene);
// Whether the pair_kernel stage keeps W_ij as well as F_ij: where a step computes a colour.
bool keeps_pair_values(const Plan& plan);
// Sets plan.fields from the stages' writes; throws std::logic_error naming the stage and the
// field where a stage reads a derived field that no stage of the plan writes.
void derive_fields(Plan& plan);

// The fields that the static-disk analysis writes: every detection, normal, curvature and delta.
std::vector<FieldSpec> interface_analysis_fields();
// Their names, which the analysis binds its Views by (analysis_fields.hpp).
std::string surface_field(const char* method);
std::string normal_field(const char* scheme);
std::string nhat_field(const char* scheme);
std::string curvature_field(const char* formula, bool prescribed_normals);
std::string delta_field(const char* delta);
inline constexpr const char* band_all_field = "band_all"; // every particle in the band
// The fields of every detection method (surface_<method>), with the colour.
std::vector<FieldSpec> detection_analysis_fields();

} // namespace tensio
