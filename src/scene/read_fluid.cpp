// The [fluid], [kernel] and [walls] sections: the liquid, the smoothing kernel and its support, the
// walls on the lattice.
#include "scene/sections.hpp"

#include "kernels/built_kernels.hpp"
#include "kernels/constants.hpp"
#include "kernels/kernel_table.hpp"
#include "scene/sessile_shape.hpp"
#include "scene/spherical_cap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tensio {

namespace {

double kernel_support(const std::string& kernel) {
  for (const auto& k : smoothing::kernel_table)
    if (kernel == k.name)
      return k.support;
  throw std::logic_error("no kernel " + kernel + " (the schema lists the choices)");
}

// A disk or sphere may start cut by the walls (a drop sitting on the floor): its centre inside
// them, a whole number of dx from walls.min along the cut axis so that its cell-centred lattice
// continues the walls', and not through a tank's open top.
bool wall_cut_allowed(Reader& r, const Scene& s, int d) {
  const double offset = (s.center[d] - s.walls_min[d]) / s.dx;
  if (s.center[d] < s.walls_min[d] || s.center[d] > s.walls_max[d]) {
    r.fail_pair("geometry.center", "walls.min",
                "the centre of a body cut by the walls must lie inside them");
    return false;
  }
  if (s.walls == "tank" && d == s.dimension - 1 && s.center[d] + s.radius > s.walls_max[d]) {
    r.fail_pair("geometry.center", "walls.max", "the body would reach through the tank's open top");
    return false;
  }
  if (s.lattice != "cartesian") {
    r.fail_pair("geometry.lattice", "walls.min",
                "a body cut by the walls needs the cartesian lattice, which continues the walls'");
    return false;
  }
  if (std::fabs(offset - std::round(offset)) > 1e-6) {
    r.fail_pair("geometry.center", "walls.min",
                "the centre of a body cut by the walls must lie a whole number of dx from "
                "walls.min, so that its lattice continues the walls'");
    return false;
  }
  return true;
}

// walls.contact_angle: required with surface tension at walls, which it is the condition of.
void read_contact_angle(Reader& r, Scene& s) {
  const SurfaceTension& t = s.surface_tension;
  if (!t.active()) {
    if (r.has("walls.contact_angle"))
      r.fail_pair("walls.contact_angle", "surface_tension.method",
                  "has no effect without surface tension");
    return;
  }
  if (!s.integrate) {
    r.fail_pair("walls.type", "run.integrate",
                "surface tension at walls (a contact angle) needs a run that integrates");
    return;
  }
  if (t.force != "csf") {
    r.fail_pair("walls.type", "surface_tension.force",
                "surface tension at walls needs the csf force: the wall adhesion acts on its "
                "delta, which the " +
                    t.force + " force does not use");
    return;
  }
  if (!r.has("walls.contact_angle")) {
    r.fail("walls.contact_angle",
           "is required with surface tension at walls (90 for a neutral wall)");
    return;
  }
  s.contact_angle = r.number_or("walls.contact_angle", 0.0);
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
  if (!smoothing::is_built(s.kernel))
    r.fail("kernel.name", s.kernel + " is not built into this tensio, which has " +
                              smoothing::built_kernel_list +
                              " (configure with -DTENSIO_KERNELS to build it)");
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
    for (const char* k : {"walls.min", "walls.max", "walls.layers", "walls.contact_angle"})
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
    const bool cut = s.center[d] - half < s.walls_min[d] - 1e-9 * s.dx ||
                     s.center[d] + half > s.walls_max[d] + 1e-9 * s.dx;
    if (cut && !round) {
      r.fail_pair("geometry.center", "walls.min", "the liquid must start inside the walls");
      break;
    }
    if (cut && !wall_cut_allowed(r, s, d))
      break;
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
  read_contact_angle(r, s);
}

namespace {

// The capillary length sqrt(sigma / (rho g)) of the gravity along the last axis; infinite
// without gravity.
double capillary_length(const Scene& s) {
  const double g = std::fabs(s.gravity[static_cast<std::size_t>(s.dimension - 1)]);
  return g > 0.0 ? std::sqrt(s.sigma / (s.rho0 * g)) : std::numeric_limits<double>::infinity();
}

// The area (volume) of the body above the floor: a disk or sphere cut by it, or a rectangle on
// it (its corners rounded by geometry.corner_radius).
double size_above_floor(const Scene& s) {
  if (s.shape == "rectangle")
    return s.size[0] * s.size[1] - (4.0 - pi) * s.corner_radius * s.corner_radius;
  const int up = s.dimension - 1;
  const double cut = std::acos(std::clamp((s.walls_min[up] - s.center[up]) / s.radius, -1.0, 1.0));
  return cap_size(s.dimension, s.radius, cut);
}

// The drop's equilibrium (sessile_shape.hpp), of the area (volume) of the body above the floor,
// must fit between the other walls with r_c to spare: one that reaches a side wall or a box's
// lid is not the reference's.
void check_equilibrium_fits(Reader& r, const Scene& s) {
  const int up = s.dimension - 1;
  const double theta = s.contact_angle * pi / 180.0;
  const SessileShape shape =
      sessile_shape(s.dimension, size_above_floor(s), theta, capillary_length(s));
  if (!shape.valid) {
    r.fail_pair("walls.contact_angle", "body_force.gravity",
                "no equilibrium of the drop's volume was found at this angle and gravity (the "
                "puddle is too wide for the Young-Laplace shooting): shrink the drop");
    return;
  }
  for (int d = 0; d < up; ++d)
    if (s.center[d] - shape.half_width - s.support_radius < s.walls_min[d] ||
        s.center[d] + shape.half_width + s.support_radius > s.walls_max[d]) {
      r.fail_pair("walls.contact_angle", "walls.min",
                  "the drop's equilibrium (half width " + format_number(shape.half_width) +
                      " m) would reach a side wall: widen the walls");
      return;
    }
  if (s.walls == "box" && s.walls_min[up] + shape.height + s.support_radius > s.walls_max[up])
    r.fail_pair("walls.contact_angle", "walls.max",
                "the drop's equilibrium (height " + format_number(shape.height) +
                    " m) would reach the box's lid: raise it");
}

// sessile_drop has no gravity; a puddle's is along the last axis, toward the floor.
void check_floor_gravity(Reader& r, const Scene& s) {
  const int up = s.dimension - 1;
  bool sideways = false;
  for (int d = 0; d < up; ++d)
    sideways = sideways || s.gravity[static_cast<std::size_t>(d)] != 0.0;
  const double down = s.gravity[static_cast<std::size_t>(up)];
  if (s.reference == "sessile_drop" && (sideways || down != 0.0))
    r.fail_pair("case.reference", "body_force.gravity",
                "the sessile drop's cap is the shape without gravity: a drop under gravity is "
                "case.reference = \"puddle\"");
  else if (s.reference == "puddle" && (sideways || !(down < 0.0)))
    r.fail_pair("case.reference", "body_force.gravity",
                "the puddle spreads under gravity toward the floor: gravity along the last axis "
                "alone, negative");
}

} // namespace

void check_drop_on_floor(Reader& r, const Scene& s) {
  if (s.reference != "sessile_drop" && s.reference != "puddle")
    return;
  const std::string drop = s.reference == "puddle" ? "the puddle" : "the sessile drop";
  if (!s.has_walls()) {
    r.fail_pair("case.reference", "walls.type", drop + " sits on the floor of walls");
    return;
  }
  if (!s.surface_tension.active())
    r.fail_pair("case.reference", "surface_tension.method",
                drop + "'s shape is set by surface tension");
  else if (s.reference == "sessile_drop" && !s.surface_tension.needs_surface_set())
    r.fail_pair("case.reference", "surface_tension.detection",
                "the sessile drop's cap is fitted to the surface particles, which a detection "
                "flags");
  const int up = s.dimension - 1;
  check_floor_gravity(r, s);
  // a 2D puddle may also start as a slab on the floor, near its equilibrium height
  if (s.reference == "puddle" && s.shape == "rectangle") {
    if (std::fabs(s.center[up] - 0.5 * s.size[up] - s.walls_min[up]) > 1e-9 * s.dx)
      r.fail_pair("case.reference", "geometry.center",
                  "the puddle's rectangle must start on the floor: its lower face at walls.min");
    else if (s.contact_angle > 0.0)
      check_equilibrium_fits(r, s);
    return;
  }
  if (s.shape != "disk" && s.shape != "sphere") {
    r.fail_pair("case.reference", "geometry.shape",
                drop + (s.reference == "puddle"
                            ? " starts as a disk or sphere on the floor, or in 2D a rectangle on it"
                            : " starts as a disk or sphere on the floor"));
    return;
  }
  for (int d = 0; d < up; ++d)
    if (s.center[d] - s.radius < s.walls_min[d] || s.center[d] + s.radius > s.walls_max[d]) {
      r.fail_pair("case.reference", "geometry.center",
                  drop + " is cut by the floor alone, not by a side wall");
      break;
    }
  if (s.center[up] - s.radius >= s.walls_min[up])
    r.fail_pair("case.reference", "geometry.center",
                drop + " must start on the floor: its centre less than its radius above walls.min");
  if (s.contact_angle > 0.0 && s.center[up] - s.radius < s.walls_min[up])
    check_equilibrium_fits(r, s);
}

} // namespace tensio
