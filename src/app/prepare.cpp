#include "app/prepare.hpp"

#include "scene/parse.hpp"

namespace tensio {

Prepared prepare(const std::string& file, const std::vector<std::string>& overrides,
                 const Memory& memory, Lattice lattice) {
  Prepared p;
  p.scene = load_scene(file, overrides);
  p.plan = make_plan(p.scene);
  p.budget = estimate_budget(p.scene, p.plan, memory);
  check_budget(p.scene, p.budget);
  double max_speed = 0.0;
  if (lattice == Lattice::make) {
    p.initial = make_initial_state(p.scene);
    p.particles = p.initial.count;
    max_speed = p.initial.max_speed;
  } else {
    const LatticeCount c = count_lattice(p.scene);
    p.particles = c.count;
    max_speed = c.max_speed;
  }
  if (static_cast<double>(p.particles) + p.budget.wall_particles > p.budget.max_particles)
    throw SceneError({p.scene.where("geometry.dx") + ": geometry.dx: the scene holds " +
                      std::to_string(p.particles) + " particles and " +
                      std::to_string(static_cast<long>(p.budget.wall_particles)) +
                      " wall particles: over run.max_particles = " +
                      std::to_string(static_cast<long>(p.budget.max_particles))});
  if (p.particles == 0)
    throw SceneError({p.scene.where("geometry.dx") +
                      ": geometry.dx: the shape holds no particle at this spacing"});
  if (p.scene.integrate)
    p.c0 = sound_speed(p.scene, max_speed);
  return p;
}

} // namespace tensio
