// The [initial_velocity], [body_force], [run], [output], [shifting], [neighbours] and [viscosity]
// sections: the start, the schedule and the integration.
#include "scene/sections.hpp"

#include <string>

namespace tensio {

void read_motion_and_run(Reader& r, Scene& s) {
  s.velocity = r.string("initial_velocity.type");
  s.velocity_value = r.vector("initial_velocity.value");
  s.u0 = r.number("initial_velocity.u0");
  s.r0 = r.number("initial_velocity.r0");
  if (r.has("initial_velocity.value") && s.velocity != "uniform")
    r.fail_pair("initial_velocity.value", "initial_velocity.type",
                "a value is only used by type = \"uniform\"");
  for (const char* k : {"initial_velocity.u0", "initial_velocity.r0"})
    if (r.has(k) && s.velocity != "oscillating_drop")
      r.fail_pair(k, "initial_velocity.type", "only used by type = \"oscillating_drop\"");
  s.gravity = r.vector("body_force.gravity");

  s.integrate = r.boolean("run.integrate");
  if (s.integrate && !r.has("run.t_end"))
    r.fail("run.t_end", "is required (the end time, in s, > 0)");
  if (!s.integrate) {
    for (const char* k :
         {"run.t_end", "run.output_interval", "run.diagnostics_interval", "run.checkpoint_interval",
          "run.dt", "run.cfl", "run.max_steps", "run.max_density_ratio", "run.energy_check"})
      if (r.has(k))
        r.fail_pair(k, "run.integrate", "has no effect in a scene without time integration");
  }
  s.t_end = r.number_or("run.t_end", 0.0);
  s.output_interval = r.number_or("run.output_interval", s.t_end / 20.0);
  s.diagnostics_interval = r.number_or("run.diagnostics_interval", s.t_end / 1000.0);
  s.checkpoint_interval = r.number_or("run.checkpoint_interval", s.output_interval);
  s.dt = r.number_or("run.dt", 0.0);
  s.cfl = r.number("run.cfl");
  s.max_steps = r.integer("run.max_steps");
  s.max_particles = r.integer_or("run.max_particles", 0);
  // Every schedule advances (one output at most per step, the next time computed by index), and
  // no interval asks for more outputs over t_end than a run can sensibly write.
  const struct {
    const char* key;
    double interval;
    double most;
  } schedules[] = {{"run.output_interval", s.output_interval, max_snapshots},
                   {"run.diagnostics_interval", s.diagnostics_interval, max_diagnostics_rows},
                   {"run.checkpoint_interval", s.checkpoint_interval, max_snapshots}};
  // (a checkpoint interval left at its default is the output interval, checked already)
  for (const auto& schedule : schedules)
    if (s.integrate && s.t_end > 0.0 &&
        s.t_end / schedule.interval > schedule.most * (1.0 + 1e-9) &&
        (r.has(schedule.key) || std::string(schedule.key) != "run.checkpoint_interval"))
      r.fail(schedule.key, "asks for " + format_number(s.t_end / schedule.interval) +
                               " outputs over run.t_end = " + format_number(s.t_end) +
                               " s: at most " + format_number(schedule.most) + " (an interval >= " +
                               format_number(s.t_end / schedule.most) + " s)");
  s.max_density_ratio = r.number("run.max_density_ratio");
  s.energy_check = r.boolean("run.energy_check");
  s.stage_timing = r.boolean("run.stage_timing");
  if (r.has("run.dt") && r.has("run.cfl"))
    r.fail_pair("run.cfl", "run.dt", "a fixed time step leaves the acoustic factor unused");
  s.snapshots = r.boolean("output.snapshots");
  // every checkpoint writes the diagnostics series so far: rows x checkpoints bounds that output
  const double rows = s.t_end / s.diagnostics_interval, saves = s.t_end / s.checkpoint_interval;
  if (s.integrate && s.t_end > 0.0 && rows * saves > max_series_writes * (1.0 + 1e-9))
    r.fail(r.has("run.checkpoint_interval") ? "run.checkpoint_interval"
                                            : "run.diagnostics_interval",
           "with " + format_number(rows) + " diagnostics rows and " + format_number(saves) +
               " checkpoints over run.t_end, the checkpoints would write up to " +
               format_number(rows * saves) + " rows (at most " + format_number(max_series_writes) +
               "): lengthen run.checkpoint_interval or run.diagnostics_interval");

  if (s.reference == "free_fall" && !r.has("body_force.gravity"))
    r.fail_pair("case.reference", "body_force.gravity", "free fall needs a gravity");
  if (s.reference == "rayleigh_plateau" && (s.shape != "cylinder" || s.perturbation <= 0.0))
    r.fail_pair("case.reference", "geometry.perturbation",
                "the Rayleigh-Plateau reference needs a perturbed cylinder");
  if (s.reference == "static_disk") {
    if (s.integrate)
      r.fail_pair("case.reference", "run.integrate",
                  "the static disk is geometry only: set run.integrate = false");
    if (s.shape != "disk" && s.shape != "sphere")
      r.fail_pair("case.reference", "geometry.shape", "the static disk needs a disk or a sphere");
  }
}

void read_shifting(Reader& r, Scene& s) {
  s.shifting = r.string("shifting.method");
  s.shifting_max_over_dx = r.number("shifting.max_over_dx");
  s.shifting_coefficient = r.number("shifting.coefficient");
  if (s.shifting == "none") {
    for (const char* k : {"shifting.max_over_dx", "shifting.coefficient"})
      if (r.has(k))
        r.fail_pair(k, "shifting.method", "has no effect without shifting");
    return;
  }
  if (!s.integrate)
    r.fail_pair("shifting.method", "run.integrate", "shifting needs time integration");
  else if (!s.surface_tension.active() || s.surface_tension.detection == "none")
    r.fail_pair("shifting.method", "surface_tension.method",
                "shifting needs the surface flags and normals of a surface-tension method with "
                "a detection");
}

void read_neighbours(Reader& r, Scene& s) {
  s.skin_over_dx = r.number("neighbours.skin_over_dx");
  if (!s.integrate) {
    if (r.has("neighbours.skin_over_dx"))
      r.fail_pair("neighbours.skin_over_dx", "run.integrate",
                  "the skin keeps a neighbour list over steps; a scene without time integration "
                  "bins once");
    s.skin_over_dx = 0.0;
  }
  s.skin = s.skin_over_dx * s.dx;
}

void read_viscosity(Reader& r, Scene& s) {
  s.viscosity_integration = r.string("viscosity.integration");
  s.viscosity_form = r.string("viscosity.form");
  if (r.has("viscosity.form") && s.mu <= 0.0)
    r.fail_pair("viscosity.form", "fluid.mu", "has no effect without viscosity (mu = 0)");
  else if (s.central_viscosity() && s.has_walls())
    r.fail_pair("viscosity.form", "walls.type",
                "the central form is not implemented at walls (their no-slip term is the "
                "Laplacian form's)");
  s.artificial_viscosity = r.number("viscosity.artificial");
  if (s.artificial_viscosity > 0.0 && !s.integrate)
    r.fail_pair("viscosity.artificial", "run.integrate",
                "the artificial viscosity is a force; a scene without time integration has none");
  s.viscosity_tolerance = r.number("viscosity.tolerance");
  s.viscosity_max_iterations = r.integer("viscosity.max_iterations");
  if (!s.implicit_viscosity()) {
    for (const char* k : {"viscosity.tolerance", "viscosity.max_iterations"})
      if (r.has(k))
        r.fail_pair(k, "viscosity.integration", "has no effect with explicit viscosity");
    return;
  }
  if (!s.integrate)
    r.fail_pair("viscosity.integration", "run.integrate",
                "implicit viscosity needs time integration");
  else if (s.mu <= 0.0)
    r.fail_pair("viscosity.integration", "fluid.mu", "implicit viscosity needs mu > 0");
  else if (s.central_viscosity())
    r.fail_pair("viscosity.form", "viscosity.integration",
                "the central form is explicit only (its implicit system couples the components)");
  else if (s.has_walls())
    r.fail_pair("viscosity.integration", "walls.type",
                "implicit viscosity is not implemented with walls (their no-slip term is "
                "explicit)");
}

} // namespace tensio
