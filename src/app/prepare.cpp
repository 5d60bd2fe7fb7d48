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
  // the same limits on the counted particles, which the estimate may miss by a few per cent
  p.budget = estimate_budget(p.scene, p.plan, memory, static_cast<double>(p.particles));
  check_budget(p.scene, p.budget);
  if (p.particles == 0)
    throw SceneError({p.scene.where("geometry.dx") +
                      ": geometry.dx: the shape holds no particle at this spacing"});
  if (p.scene.integrate)
    p.c0 = sound_speed(p.scene, max_speed);
  return p;
}

} // namespace tensio
