#include "scene/initial_state.hpp"

#include "kernels/constants.hpp"
#include "scene/parse.hpp"

#include <algorithm>
#include <cmath>

namespace tensio {
namespace {

bool inside_shape(const Scene& s, const Vec3& p) {
  if (s.shape == "disk" || s.shape == "sphere") {
    double r2 = 0.0;
    for (int d = 0; d < s.dimension; ++d)
      r2 += (p[d] - s.center[d]) * (p[d] - s.center[d]);
    return r2 < s.radius * s.radius && r2 >= s.hole_radius * s.hole_radius;
  }
  if (s.shape == "cylinder") {
    const double x = p[0] - s.center[0], y = p[1] - s.center[1], z = p[2] - s.center[2];
    const double radius =
        0.5 * s.size[1] *
        (1.0 +
         (s.perturbation > 0.0 ? s.perturbation * std::cos(2.0 * pi * x / s.wavelength) : 0.0));
    // hemispherical ends of the unperturbed radius: a flat end's rim would be a corner
    const double cap = std::fabs(x) - (0.5 * s.size[0] - 0.5 * s.size[1]);
    if (cap > 0.0)
      return cap * cap + y * y + z * z < 0.25 * s.size[1] * s.size[1];
    return y * y + z * z < radius * radius;
  }
  // a rectangle or box, its corners rounded: within corner_radius of the box shrunk by it
  double outside2 = 0.0;
  for (int d = 0; d < s.dimension; ++d) {
    const double u = std::fabs(p[d] - s.center[d]);
    if (u >= 0.5 * s.size[d] - 1e-9 * s.dx)
      return false;
    const double beyond = u - (0.5 * s.size[d] - s.corner_radius);
    outside2 += beyond > 0.0 ? beyond * beyond : 0.0;
  }
  return s.corner_radius == 0.0 || outside2 < s.corner_radius * s.corner_radius;
}

// Inside the shape and, with walls, inside their inner box (a drop on the floor is cut by it).
bool inside(const Scene& s, const Vec3& p) {
  if (s.has_walls())
    for (int d = 0; d < s.dimension; ++d)
      if (p[d] < s.walls_min[d] || p[d] > s.walls_max[d])
        return false;
  return inside_shape(s, p);
}

// Eqs. 22-23 of the paper in 2D, with x, y measured from the drop's centre. Within the drop
// (r << r0) they are the strain u0 / r0 (x, -y), mode 2's potential flow; in 3D the field is its
// axisymmetric counterpart about x, u0 / r0 exp(-r / r0) (x, -y / 2, -z / 2), the l = 2 mode's
// potential flow to within r / r0 (cases/oscillating_sphere.toml).
Vec3 oscillating_drop_velocity(const Scene& s, const Vec3& p) {
  const double x = p[0] - s.center[0];
  const double y = p[1] - s.center[1];
  if (s.dimension == 3) {
    const double z = p[2] - s.center[2];
    const double rate = s.u0 / s.r0 * std::exp(-std::sqrt(x * x + y * y + z * z) / s.r0);
    return Vec3{rate * x, -0.5 * rate * y, -0.5 * rate * z};
  }
  const double r = std::hypot(x, y);
  if (r == 0.0)
    return Vec3{};
  const double decay = std::exp(-r / s.r0);
  return Vec3{s.u0 * (x / s.r0) * (1.0 - y * y / (s.r0 * r)) * decay,
              -s.u0 * (y / s.r0) * (1.0 - x * x / (s.r0 * r)) * decay, 0.0};
}

// Wall particles at walls_min + (i + 1/2) dx for the layers outside the inner box: below, beside
// and (for a closed box) above it.
void add_walls(const Scene& s, InitialState& state) {
  const int layers = s.wall_layers;
  int cells[3] = {1, 1, 1};
  for (int d = 0; d < s.dimension; ++d)
    cells[d] = static_cast<int>(std::lround((s.walls_max[d] - s.walls_min[d]) / s.dx));
  int lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  for (int d = 0; d < s.dimension; ++d) {
    lo[d] = -layers;
    hi[d] = cells[d] + layers;
  }
  if (s.walls == "tank")
    hi[s.dimension - 1] = cells[s.dimension - 1];
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) {
        const int index[3] = {i, j, k};
        bool outside = false;
        for (int d = 0; d < s.dimension; ++d)
          outside = outside || index[d] < 0 || index[d] >= cells[d];
        if (!outside)
          continue;
        // the normal points from the particle to the nearest point of the inner box
        double offset[3] = {0.0, 0.0, 0.0}, length = 0.0;
        for (int d = 0; d < s.dimension; ++d) {
          const double x = s.walls_min[d] + (index[d] + 0.5) * s.dx;
          state.wall_x.push_back(x);
          offset[d] = std::clamp(x, s.walls_min[d], s.walls_max[d]) - x;
          length += offset[d] * offset[d];
        }
        for (int d = 0; d < s.dimension; ++d)
          state.wall_normal.push_back(offset[d] / std::sqrt(length));
        ++state.wall_count;
      }
}

Vec3 initial_velocity(const Scene& s, const Vec3& p) {
  if (s.velocity == "uniform")
    return s.velocity_value;
  if (s.velocity == "oscillating_drop")
    return oscillating_drop_velocity(s, p);
  return Vec3{};
}

// The cell-centred lattice: f(p, volume) for every point p = c + (i + offset_d) dx inside the
// shape (lattice_offset, initial_state.hpp).
template <class F>
void for_each_cartesian_point(const Scene& s, F&& f) {
  long half_count[3] = {0, 0, 0};
  double offset[3] = {0.5, 0.5, 0.5};
  for (int d = 0; d < s.dimension; ++d) {
    half_count[d] = static_cast<long>(std::ceil(s.half_extent(d) / s.dx)) + 1;
    offset[d] = lattice_offset(s, d);
  }
  const long kz = s.dimension == 3 ? half_count[2] : 0;
  const double volume = std::pow(s.dx, s.dimension);
  for (long k = -kz; k < std::max(kz, 1L); ++k)
    for (long j = -half_count[1]; j < half_count[1]; ++j)
      for (long i = -half_count[0]; i < half_count[0]; ++i) {
        Vec3 p{s.center[0] + (i + offset[0]) * s.dx, s.center[1] + (j + offset[1]) * s.dx, 0.0};
        if (s.dimension == 3)
          p[2] = s.center[2] + (k + offset[2]) * s.dx;
        if (inside(s, p))
          f(p, volume);
      }
}

// The concentric lattice of a disk or sphere: K = round((R - R_hole) / dx) rings (shells) of
// width dr = (R - R_hole) / K at r_k = R_hole + (k + 1/2) dr, with n_k = round(2 pi r_k / dx)
// particles evenly spaced on a ring (every other ring turned by half a spacing), or
// n_k = round(4 pi r_k^2 / dx^2) on a golden spiral over a shell (each shell turned by the golden
// angle). A particle's volume is its ring's (shell's) exact share, so the masses sum to rho0
// times the body's volume.
template <class F>
void for_each_concentric_point(const Scene& s, F&& f) {
  const double golden = pi * (3.0 - std::sqrt(5.0));
  const long rings = std::max(1L, std::lround((s.radius - s.hole_radius) / s.dx));
  const double dr = (s.radius - s.hole_radius) / rings;
  for (long k = 0; k < rings; ++k) {
    const double inner = s.hole_radius + k * dr, outer = inner + dr, r = inner + 0.5 * dr;
    if (s.dimension == 2) {
      const long n = std::max(1L, std::lround(2.0 * pi * r / s.dx));
      const double volume = pi * (outer * outer - inner * inner) / n;
      const double turn = k % 2 ? 0.5 : 0.0;
      for (long j = 0; j < n; ++j) {
        const double angle = 2.0 * pi * (j + turn) / n;
        f(Vec3{s.center[0] + r * std::cos(angle), s.center[1] + r * std::sin(angle), 0.0}, volume);
      }
    } else {
      const long n = std::max(1L, std::lround(4.0 * pi * r * r / (s.dx * s.dx)));
      const double volume = 4.0 / 3.0 * pi * (outer * outer * outer - inner * inner * inner) / n;
      for (long j = 0; j < n; ++j) {
        const double z = 1.0 - 2.0 * (j + 0.5) / n, rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double angle = golden * (j + k);
        f(Vec3{s.center[0] + r * rho * std::cos(angle), s.center[1] + r * rho * std::sin(angle),
               s.center[2] + r * z},
          volume);
      }
    }
  }
}

// Calls f(p, u, volume) for every particle of the body: position, initial velocity, volume, in
// the lattice's order.
template <class F>
void for_each_lattice_point(const Scene& s, F&& f) {
  const auto with_velocity = [&](const Vec3& p, double volume) {
    f(p, initial_velocity(s, p), volume);
  };
  if (s.lattice == "concentric")
    for_each_concentric_point(s, with_velocity);
  else
    for_each_cartesian_point(s, with_velocity);
}

double speed(const Vec3& u, int dimension) {
  double speed2 = 0.0;
  for (int d = 0; d < dimension; ++d)
    speed2 += u[d] * u[d];
  return std::sqrt(speed2);
}

} // namespace

double lattice_offset(const Scene& s, int d) {
  if (s.shape == "disk" || s.shape == "sphere")
    return 0.5;
  const double cells = 2.0 * s.half_extent(d) / s.dx;
  const long whole = std::lround(cells);
  return std::fabs(cells - static_cast<double>(whole)) < 1e-6 && whole % 2 == 1 ? 0.0 : 0.5;
}

InitialState make_initial_state(const Scene& s) {
  InitialState state;
  state.dimension = s.dimension;
  for_each_lattice_point(s, [&](const Vec3& p, const Vec3& u, double volume) {
    for (int d = 0; d < s.dimension; ++d) {
      state.x.push_back(p[d]);
      state.v.push_back(u[d]);
    }
    state.volume.push_back(volume);
    state.max_speed = std::max(state.max_speed, speed(u, s.dimension));
    ++state.count;
  });
  if (s.has_walls())
    add_walls(s, state);
  return state;
}

LatticeCount count_lattice(const Scene& s) {
  LatticeCount c;
  for_each_lattice_point(s, [&](const Vec3&, const Vec3& u, double) {
    c.max_speed = std::max(c.max_speed, speed(u, s.dimension));
    ++c.count;
  });
  return c;
}

double sound_speed(const Scene& s, double max_initial_speed) {
  if (!s.c0_from_rule)
    return s.c0;
  const bool round = s.shape == "disk" || s.shape == "sphere";
  const double l_ref = s.l_ref > 0.0           ? s.l_ref
                       : round                 ? s.radius
                       : s.shape == "cylinder" ? 0.5 * s.size[1]
                                               : *std::max_element(s.size.begin(), s.size.end());
  const double u_ref = s.u_ref > 0.0 ? s.u_ref : max_initial_speed;
  double g = 0.0;
  for (double c : s.gravity)
    g += c * c;
  g = std::sqrt(g);
  const double c0 =
      10.0 * std::max({u_ref, std::sqrt(s.sigma / (s.rho0 * l_ref)), std::sqrt(g * l_ref)});
  if (!(c0 > 0.0))
    throw SceneError({s.file + ": fluid.c0: the c0 rule gives 0 (no initial speed, gravity or "
                               "surface tension): set fluid.c0 or fluid.u_ref"});
  return c0;
}

} // namespace tensio
