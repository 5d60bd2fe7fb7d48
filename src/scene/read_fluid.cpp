// The [fluid], [kernel] and [walls] sections: the liquid, the smoothing kernel and its support, the
// walls on the lattice.
#include "scene/sections.hpp"

#include "kernels/kernel_table.hpp"

#include <cmath>
#include <stdexcept>

namespace tensio {

namespace {

double kernel_support(const std::string& kernel) {
  for (const auto& k : smoothing::kernel_table)
    if (kernel == k.name)
      return k.support;
  throw std::logic_error("no kernel " + kernel + " (the schema lists the choices)");
}

} // namespace

void read_fluid_and_kernel(Reader& r, Scene& s) {
  s.rho0 = r.number("fluid.rho0");
  s.mu = r.number("fluid.mu");
  s.sigma = r.number("fluid.sigma");
  s.c0_from_rule = !r.has("fluid.c0");
  s.c0 = r.number_or("fluid.c0", 0.0);
  s.gamma = r.number("fluid.gamma");
  s.negative_pressure = r.boolean("fluid.negative_pressure");
  s.density_diffusion = r.number("fluid.density_diffusion");
  s.u_ref = r.number_or("fluid.u_ref", 0.0);
  s.l_ref = r.number_or("fluid.l_ref", 0.0);
  if (!s.c0_from_rule && (r.has("fluid.u_ref") || r.has("fluid.l_ref")))
    r.fail_pair(r.has("fluid.u_ref") ? "fluid.u_ref" : "fluid.l_ref", "fluid.c0",
                "the reference speed and length only enter the c0 rule; c0 is given");

  s.kernel = r.string("kernel.name");
  const double support = kernel_support(s.kernel);
  if (r.has("kernel.support_over_dx") && r.has("kernel.h_over_dx"))
    r.fail_pair("kernel.support_over_dx", "kernel.h_over_dx", "give one of the two, not both");
  if (r.has("kernel.h_over_dx") && !r.has("kernel.support_over_dx")) {
    s.h = r.number_or("kernel.h_over_dx", 1.0) * s.dx;
    s.support_over_dx = support * r.number_or("kernel.h_over_dx", 1.0);
  } else {
    s.support_over_dx = r.number("kernel.support_over_dx");
    s.h = s.support_over_dx * s.dx / support;
  }
  s.support_radius = s.support_over_dx * s.dx;
  s.normalise_gradient = r.boolean("kernel.normalise_gradient");
  if (r.has("kernel.h_over_dx") && s.support_over_dx > max_support_over_dx)
    r.fail("kernel.h_over_dx", "gives r_c = " + format_number(s.support_over_dx) + " dx for " +
                                   s.kernel + ": at most " + format_number(max_support_over_dx) +
                                   " dx");
  if (s.dx > 0.0 && s.h < s.dx * (1.0 - 1e-12)) {
    const std::string used =
        r.has("kernel.h_over_dx") ? "kernel.h_over_dx" : "kernel.support_over_dx";
    r.fail(used, "gives h = " + format_number(s.h / s.dx) + " dx for " + s.kernel + " (support " +
                     format_number(support) + " h): h must be at least dx");
  }
}

// Walls on the lattice: their particles continue the liquid's cell-centred lattice, so the
// liquid's lower corner must lie a whole number of dx from the walls' inner corner.
void read_walls(Reader& r, Scene& s) {
  s.walls = r.string("walls.type");
  if (!s.has_walls()) {
    for (const char* k : {"walls.min", "walls.max", "walls.layers"})
      if (r.has(k))
        r.fail_pair(k, "walls.type", "has no effect without walls");
    return;
  }
  for (const char* k : {"walls.min", "walls.max"})
    if (!r.has(k))
      r.fail(k, "is required with walls.type = \"" + s.walls + "\"");
  s.walls_min = r.vector_or("walls.min", Vec3{});
  s.walls_max = r.vector_or("walls.max", Vec3{});
  const int needed = static_cast<int>(std::ceil(s.support_over_dx - 1e-9));
  s.wall_layers = static_cast<int>(r.integer_or("walls.layers", needed));
  if (s.wall_layers < needed)
    r.fail("walls.layers", std::to_string(s.wall_layers) +
                               " layers do not fill r_c = " + format_number(s.support_over_dx) +
                               " dx (at least " + std::to_string(needed) + ")");
  if (s.dx <= 0.0 || !r.has("walls.min") || !r.has("walls.max"))
    return;
  const bool round = s.shape == "disk" || s.shape == "sphere";
  for (int d = 0; d < s.dimension; ++d) {
    const double half = s.half_extent(d);
    const double cells = (s.walls_max[d] - s.walls_min[d]) / s.dx;
    const double offset = (s.center[d] - half - s.walls_min[d]) / s.dx;
    if (s.walls_max[d] <= s.walls_min[d] || std::fabs(cells - std::round(cells)) > 1e-6) {
      r.fail_pair("walls.max", "geometry.dx", "the walls must be a whole number of dx apart");
      break;
    }
    if (s.center[d] - half < s.walls_min[d] - 1e-9 * s.dx ||
        s.center[d] + half > s.walls_max[d] + 1e-9 * s.dx) {
      r.fail_pair("geometry.center", "walls.min", "the liquid must start inside the walls");
      break;
    }
    if (!round && std::fabs(offset - std::round(offset)) > 1e-6) {
      r.fail_pair("geometry.center", "walls.min",
                  "the liquid's lower corner must lie a whole number of dx from walls.min, so "
                  "that its lattice continues the walls'");
      break;
    }
  }
  // the default domain: the walls and their layers, and above an open tank as much again
  Vec3 lo{}, hi{};
  for (int d = 0; d < s.dimension; ++d) {
    lo[d] = s.walls_min[d] - (s.wall_layers + 1) * s.dx;
    hi[d] = s.walls_max[d] + (s.wall_layers + 1) * s.dx;
  }
  if (s.walls == "tank")
    hi[s.dimension - 1] += s.walls_max[s.dimension - 1] - s.walls_min[s.dimension - 1];
  s.domain_min = r.vector_or("domain.min", lo);
  s.domain_max = r.vector_or("domain.max", hi);
  for (int d = 0; d < s.dimension; ++d)
    if (s.domain_min[d] > s.walls_min[d] - s.wall_layers * s.dx ||
        s.domain_max[d] <
            s.walls_max[d] +
                (s.walls == "tank" && d == s.dimension - 1 ? 0.0 : s.wall_layers * s.dx)) {
      r.fail_pair("domain.min", "walls.min", "the domain must contain the walls and their layers");
      break;
    }
  if (s.surface_tension.active())
    r.fail_pair("walls.type", "surface_tension.method",
                "surface tension at walls (contact lines) is not modelled");
}

} // namespace tensio
