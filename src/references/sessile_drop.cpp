// sessile_drop (sessile_drop.hpp): the cap fitted to the surface against the cap of the drop's
// volume at the prescribed angle. A drop relaxing from a half disk (hemisphere) rocks about its
// equilibrium for a while, so the metrics are means over the last quarter of the run, like the
// Laplace pressure's, over the observations whose fit holds (fits_late of them; a fit through
// fewer than dimension + 2 surface particles is NaN); the *_end values are the last observation's.
// detached_particles_end counts the particles off the drop at the end (thrown from the contact
// line, left on a wall): the fit leaves them out, the theory's volume holds them.
#include "references/sessile_drop.hpp"

#include "fits/fits.hpp"
#include "kernels/constants.hpp"
#include "references/connected_body.hpp"
#include "scene/spherical_cap.hpp"

#include <cmath>
#include <limits>

namespace tensio {

SessileDrop::Cap SessileDrop::theory(double volume) const {
  const double theta = scene_.contact_angle * pi / 180.0;
  const double c = std::cos(theta);
  Cap cap;
  cap.contact_angle = scene_.contact_angle;
  cap.radius = cap_radius(scene_.dimension, volume, theta);
  cap.height = cap.radius * (1.0 - c);
  cap.base_radius = cap.radius * std::sin(theta);
  return cap;
}

SessileDrop::Cap SessileDrop::measure(const HostFields& fields) const {
  const int dim = scene_.dimension;
  const double floor = scene_.walls_min[static_cast<std::size_t>(dim - 1)];
  const HostField* x = find_field(fields, "x");
  const HostField* surface = find_field(fields, "surface");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Cap cap{nan, nan, nan, nan, 0};
  if (!x || !surface)
    return cap;
  const HostField* id = find_field(fields, "id");
  const std::vector<char> drop =
      largest_body(x->real, dim, 1.5 * scene_.dx, id ? id->integer : std::vector<int>{});
  std::vector<double> points;
  for (int i = 0; i < x->count(); ++i) {
    const std::size_t at = static_cast<std::size_t>(i) * dim;
    if (!drop[static_cast<std::size_t>(i)])
      ++cap.detached;
    else if (surface->integer[static_cast<std::size_t>(i)] &&
             x->real[at + dim - 1] - floor > scene_.dx)
      points.insert(points.end(), x->real.begin() + at, x->real.begin() + at + dim);
  }
  const SphereFit fit = fit_sphere(points, dim);
  if (!fit.valid)
    return cap;
  cap.radius = fit.radius + 0.5 * scene_.dx;
  const double z = fit.center[static_cast<std::size_t>(dim - 1)] - floor;
  cap.height = z + cap.radius;
  cap.base_radius = std::sqrt(std::max(0.0, cap.radius * cap.radius - z * z));
  cap.contact_angle = 2.0 * std::atan2(cap.height, cap.base_radius) * 180.0 / pi;
  return cap;
}

std::vector<double> SessileDrop::values(const Observation&, const std::vector<Observation>&,
                                        const HostFields* fields) const {
  const Cap cap = measure(*fields);
  return {cap.contact_angle, cap.height, cap.base_radius, static_cast<double>(cap.detached)};
}

nlohmann::json SessileDrop::summary(const std::vector<Observation>& series,
                                    const HostFields*) const {
  const Observation& first = series.front();
  const Observation& last = series.back();
  const Cap expected = theory(first.mass / scene_.rho0);
  const double quarter = first.time + 0.75 * (last.time - first.time);
  double sums[3] = {0.0, 0.0, 0.0};
  long late = 0;
  for (const auto& o : series)
    if (o.time >= quarter && std::isfinite(o.case_values.at(0))) {
      for (int k = 0; k < 3; ++k)
        sums[k] += o.case_values.at(static_cast<std::size_t>(k));
      ++late;
    }
  const double angle = sums[0] / static_cast<double>(late);
  const double height = sums[1] / static_cast<double>(late);
  const double base = sums[2] / static_cast<double>(late);
  return {{"contact_angle", angle},
          {"contact_angle_prescribed", expected.contact_angle},
          {"contact_angle_error", angle - expected.contact_angle},
          {"contact_angle_end", last.case_values.at(0)},
          {"cap_height", height},
          {"cap_height_theory", expected.height},
          {"cap_height_error", std::fabs(height - expected.height) / expected.height},
          {"base_radius", base},
          {"base_radius_theory", expected.base_radius},
          {"base_radius_error", std::fabs(base - expected.base_radius) / expected.base_radius},
          {"cap_radius_theory", expected.radius},
          {"fits_late", late},
          {"detached_particles_end", last.case_values.at(3)},
          {"speed_end", last.max_speed},
          {"kinetic_energy_end", last.kinetic_energy}};
}

} // namespace tensio
