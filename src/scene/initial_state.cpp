#include "scene/initial_state.hpp"

#include "scene/parse.hpp"

#include <algorithm>
#include <cmath>

namespace tensio {
namespace {

bool inside(const Scene& s, const Vec3& p) {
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
        (1.0 + (s.perturbation > 0.0
                    ? s.perturbation * std::cos(2.0 * 3.14159265358979323846 * x / s.wavelength)
                    : 0.0));
    // hemispherical ends of the unperturbed radius: a flat end's rim would be a corner
    const double cap = std::fabs(x) - (0.5 * s.size[0] - 0.5 * s.size[1]);
    if (cap > 0.0)
      return cap * cap + y * y + z * z < 0.25 * s.size[1] * s.size[1];
    return y * y + z * z < radius * radius;
  }
  for (int d = 0; d < s.dimension; ++d)
    if (std::fabs(p[d] - s.center[d]) >= 0.5 * s.size[d] - 1e-9 * s.dx)
      return false;
  return true;
}

// Eqs. 22-23 of the paper, with x, y measured from the drop's centre.
Vec3 oscillating_drop_velocity(const Scene& s, const Vec3& p) {
  const double x = p[0] - s.center[0];
  const double y = p[1] - s.center[1];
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

} // namespace

InitialState make_initial_state(const Scene& s) {
  InitialState state;
  state.dimension = s.dimension;
  int half_count[3] = {0, 0, 0};
  for (int d = 0; d < s.dimension; ++d)
    half_count[d] = static_cast<int>(std::ceil(s.half_extent(d) / s.dx)) + 1;
  const int kz = s.dimension == 3 ? half_count[2] : 0;
  for (int k = -kz; k < std::max(kz, 1); ++k)
    for (int j = -half_count[1]; j < half_count[1]; ++j)
      for (int i = -half_count[0]; i < half_count[0]; ++i) {
        Vec3 p{s.center[0] + (i + 0.5) * s.dx, s.center[1] + (j + 0.5) * s.dx, 0.0};
        if (s.dimension == 3)
          p[2] = s.center[2] + (k + 0.5) * s.dx;
        if (!inside(s, p))
          continue;
        Vec3 u{};
        if (s.velocity == "uniform")
          u = s.velocity_value;
        else if (s.velocity == "oscillating_drop")
          u = oscillating_drop_velocity(s, p);
        double speed2 = 0.0;
        for (int d = 0; d < s.dimension; ++d) {
          state.x.push_back(p[d]);
          state.v.push_back(u[d]);
          speed2 += u[d] * u[d];
        }
        state.max_speed = std::max(state.max_speed, std::sqrt(speed2));
        ++state.count;
      }
  if (s.has_walls())
    add_walls(s, state);
  return state;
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
