#include "core/budget.hpp"

#include "core/grid_size.hpp"
#include "kernels/constants.hpp"
#include "scene/initial_state.hpp"
#include "scene/parse.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tensio {
namespace {

// The most points of the Cartesian lattice's bounding box that filling a body may visit (a few
// seconds); a thin shell or slab can have few particles in a vast box.
constexpr double max_lattice_points = 1e9;

std::string number(double v, const char* format = "%.3g") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  return number(bytes) + " " + units[u];
}

// The liquid's volume (area in 2D): the shape's, less its hole.
double body_volume(const Scene& s) {
  const bool three = s.dimension == 3;
  if (s.shape == "disk" || s.shape == "sphere") {
    const auto ball = [three](double r) { return three ? 4.0 / 3.0 * pi * r * r * r : pi * r * r; };
    return ball(s.radius) - ball(s.hole_radius);
  }
  if (s.shape == "cylinder") {
    // a column of length L - D with hemispherical ends; the perturbation's mean of R^2 is
    // R^2 (1 + e^2 / 2)
    const double r = 0.5 * s.size[1];
    const double column = std::max(s.size[0] - s.size[1], 0.0);
    return pi * r * r * (1.0 + 0.5 * s.perturbation * s.perturbation) * column +
           4.0 / 3.0 * pi * r * r * r;
  }
  double v = 1.0;
  for (int d = 0; d < s.dimension; ++d)
    v *= s.size[d];
  return v;
}

// The liquid's particles: a rectangle's or box's exactly (the lattice points (k + offset) dx
// about the centre with |k + offset| dx < size / 2, as scene/initial_state.cpp keeps them), a
// round body's as its volume over dx^d.
double body_particles(const Scene& s) {
  if (s.shape != "rectangle" && s.shape != "box")
    return body_volume(s) / std::pow(s.dx, s.dimension);
  double count = 1.0;
  for (int d = 0; d < s.dimension; ++d) {
    const double half = 0.5 * s.size[d] / s.dx - 1e-9;
    count *= lattice_offset(s, d) == 0.0 ? 2.0 * std::ceil(half) - 1.0
                                         : 2.0 * std::max(0.0, std::ceil(half - 0.5));
  }
  return count;
}

// The wall particles of add_walls (scene/initial_state.cpp), counted: the layers about the
// inner box, without the lid of a tank.
double wall_particles(const Scene& s) {
  if (!s.has_walls())
    return 0.0;
  double outer = 1.0, inner = 1.0;
  for (int d = 0; d < s.dimension; ++d) {
    const double cells = std::round((s.walls_max[d] - s.walls_min[d]) / s.dx);
    const bool open_top = s.walls == "tank" && d == s.dimension - 1;
    outer *= cells + (open_top ? 1.0 : 2.0) * s.wall_layers;
    inner *= cells;
  }
  return outer - inner;
}

double field_bytes(FieldKind kind, int dim) {
  switch (kind) {
  case FieldKind::scalar:
    return 8.0;
  case FieldKind::vector:
    return 8.0 * dim;
  case FieldKind::matrix:
    return 8.0 * dim * dim;
  case FieldKind::index:
    return 4.0;
  }
  return 8.0;
}

} // namespace

Memory host_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  return {pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0,
          "host"};
}

Budget estimate_budget(const Scene& s, const Plan& plan, const Memory& memory, double particles) {
  const int dim = s.dimension;
  Budget b;
  b.memory = memory;
  b.particles = particles >= 0.0 ? particles : (s.dx > 0.0 ? body_particles(s) : 0.0);
  b.wall_particles = wall_particles(s);
  b.lattice_points = 1.0;
  if (s.lattice != "concentric")
    for (int d = 0; d < dim; ++d)
      b.lattice_points *= 2.0 * (std::ceil(s.half_extent(d) / s.dx) + 1.0);
  b.grid_cells = 1.0;
  for (int d = 0; d < dim; ++d)
    b.grid_cells *= grid_cells_along(s.domain_max[d] - s.domain_min[d], s.neighbour_reach());
  // the list's entries: the pairs within r_c + skin
  const double reach = s.support_over_dx + s.skin_over_dx;
  b.neighbours = dim == 3 ? 4.0 / 3.0 * pi * reach * reach * reach : pi * reach * reach;

  // a liquid particle: the state (id, x, v, a, rho, m), the plan's fields, the binning's keys,
  // permutation, list count and spare state (the permutation's target), its neighbour list's row
  // (as long as the longest and an eighth: a full support and a quarter, for the longer rows of
  // compressed regions), the host's copy of the initial state and of a snapshot's fields, and the
  // implicit solve's matrix row
  const double state = 4.0 + 8.0 * (3 * dim + 2);
  double per = state;
  double snapshot = 4.0 + 8.0 * (3 * 3 + 2);
  for (const auto& f : plan.fields) {
    per += 2.0 * field_bytes(f.kind, dim);
    if (f.output)
      snapshot += field_bytes(f.kind, f.kind == FieldKind::vector ? 3 : dim);
  }
  per += 12.0 + state + 4.0 * 1.25 * b.neighbours + 16.0 * dim + snapshot;
  // the pairs' F_ij, and W_ij where a step computes a colour, in rows as long as the list's; the
  // analyses take both for themselves (at the same time as the step's)
  double pairs = 0.0;
  if (plan.has_stage(StageId::pair_kernel))
    pairs += keeps_pair_values(plan) ? 16.0 : 8.0;
  if (plan.has_stage(StageId::detection_analysis) || plan.has_stage(StageId::interface_analysis))
    pairs += 16.0;
  per += pairs * 1.25 * b.neighbours;
  if (s.skin > 0.0) // the binned positions, with their spare and host copies
    per += 3.0 * 8.0 * dim;
  if (s.implicit_viscosity())
    per += 12.0 * (b.neighbours + 1.0) + 8.0 * 8.0 * dim;
  // a wall particle: x, normal, mirror velocity, v, p, rho, its binning and its host copy, and
  // the lists between the walls and the liquid, whose rows are as long as the longest (at most a
  // full support and a quarter, as above): a wall particle's count and row of liquid neighbours,
  // and a liquid particle's of wall neighbours
  double per_wall = 8.0 * 4 * dim + 16.0 + 12.0 + 16.0 * dim;
  if (s.has_walls()) {
    per_wall += 4.0 + 4.0 * 1.25 * b.neighbours;
    per += 4.0 + 4.0 * 1.25 * b.neighbours;
  }
  b.bytes_per_particle = per;
  const double grids = s.has_walls() ? 2.0 : 1.0;
  b.bytes = b.particles * per + b.wall_particles * per_wall + grids * 8.0 * b.grid_cells;
  b.snapshot_bytes = b.particles * snapshot;

  const double fitted = memory.bytes > 0.0 ? std::floor(0.5 * memory.bytes / per) : 2147483647.0;
  b.max_particles =
      s.max_particles > 0 ? static_cast<double>(s.max_particles) : std::min(fitted, 2147483647.0);
  return b;
}

void check_budget(const Scene& s, const Budget& b) {
  std::vector<std::string> errors;
  const auto fail = [&](const std::string& key, const std::string& message) {
    errors.push_back(s.where(key) + ": " + key + ": " + message);
  };
  const bool grid_too_large = b.grid_cells > max_grid_cells;
  if (grid_too_large) {
    const std::string key = s.locations.count("domain.min") ? "domain.min" : "geometry.dx";
    fail(key, "the domain holds " + number(b.grid_cells) +
                  " cells of size r_c + skin = " + number(s.neighbour_reach()) + " m (at most " +
                  number(max_grid_cells) + "): make the domain smaller" +
                  (s.locations.count("domain.min")
                       ? ""
                       : (s.has_walls() ? " (its default is the walls' box)"
                                        : " (its default is ten times the body)")));
  }
  if (b.lattice_points > max_lattice_points)
    fail(s.locations.count("geometry.hole_radius") ? "geometry.hole_radius" : "geometry.dx",
         "filling the body visits " + number(b.lattice_points) +
             " points of the lattice about it (at most " + number(max_lattice_points) +
             "), for about " + number(b.particles) + " particles: coarsen the resolution");
  const bool walls_dominate = b.wall_particles > b.particles;
  const std::string count_key = walls_dominate && s.locations.count("walls.layers")
                                    ? "walls.layers"
                                    : (walls_dominate ? "walls.max" : "geometry.dx");
  const std::string estimate = "the scene would hold about " + number(b.particles) +
                               " particles and " + number(b.wall_particles) + " wall particles, " +
                               bytes_text(b.bytes) + " of fields";
  if (b.total_particles() > b.max_particles) {
    const std::string limit = s.max_particles > 0
                                  ? "run.max_particles = " + number(b.max_particles, "%.0f") +
                                        " (at " + s.where("run.max_particles") + ")"
                                  : "run.max_particles, whose default " + number(b.max_particles) +
                                        " fills half of " + bytes_text(b.memory.bytes) + " of " +
                                        b.memory.where + " memory";
    fail(count_key,
         estimate + ": over " + limit + "; coarsen the resolution or raise " + "run.max_particles");
  } else if (!grid_too_large && b.memory.bytes > 0.0 && b.bytes > b.memory.bytes) {
    fail(count_key, estimate + ": over the " + bytes_text(b.memory.bytes) + " of " +
                        b.memory.where + " memory");
  }
  if (!errors.empty())
    throw SceneError(errors);
}

std::string describe(const Budget& b) {
  return "budget: about " + number(b.total_particles()) + " particles, " + bytes_text(b.bytes) +
         " of fields (" + number(b.bytes_per_particle, "%.0f") + " B a particle), " +
         bytes_text(b.snapshot_bytes) + " a snapshot, " + number(b.grid_cells) +
         " grid cells; limit " + number(b.max_particles) + " particles, " +
         bytes_text(b.memory.bytes) + " of " + b.memory.where + " memory\n";
}

} // namespace tensio
