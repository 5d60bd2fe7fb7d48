#include "core/plan.hpp"

#include <algorithm>
#include <sstream>

namespace tensio {

bool Plan::has_field(const std::string& name) const {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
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
  out << "fields:";
  for (const auto& f : fields)
    out << " " << f;
  out << "\n";
  return out.str();
}

Plan make_plan(const Scene& s) {
  Plan plan;
  plan.fields = {"id", "x", "v", "a", "rho", "m"};
  std::string terms = "pressure";
  if (s.mu > 0.0)
    terms += ", viscous";
  bool gravity = false;
  for (double g : s.gravity)
    gravity = gravity || g != 0.0;
  if (gravity)
    terms += ", gravity";
  const Stage binning{StageId::binning, "binning", "cells of r_c, stable sort"};
  std::ostringstream tait;
  tait << "Tait, gamma " << s.gamma;
  const Stage eos{StageId::equation_of_state, "equation_of_state", tait.str()};
  const Stage momentum{StageId::momentum, "momentum", terms};
  plan.setup = {binning};
  if (!s.integrate)
    return plan;
  plan.fields.push_back("p");
  plan.fields.push_back("drho");
  plan.setup.push_back(eos);
  plan.setup.push_back(momentum);
  const Stage check{StageId::state_check, "state_check", "finite, inside the domain"};
  plan.step = {
      {StageId::time_step, "time_step",
       s.dt > 0.0 ? "fixed"
                  : "acoustic, viscous, capillary, "
                    "body-force limits"},
      {StageId::kick, "kick", "v += dt/2 a"},
      {StageId::continuity_density, "continuity_density", "d rho/dt from the velocity divergence"},
      {StageId::drift, "drift", "x += dt v, rho += dt d rho/dt"},
      check,
      binning,
      eos,
      momentum,
      {StageId::kick, "kick", "v += dt/2 a"},
      check,
  };
  return plan;
}

} // namespace tensio
