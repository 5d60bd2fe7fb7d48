// puddle (puddle.hpp): the height and half width of a drop spread by gravity, as means over the
// last quarter of the run (the puddle sloshes for a while before it settles), against the
// Young-Laplace equilibrium of the liquid's area (volume) at the prescribed angle.
#include "references/puddle.hpp"

#include "kernels/constants.hpp"

#include <cmath>
#include <limits>

namespace tensio {

Puddle::Puddle(const Scene& scene)
    : CaseReference(scene),
      capillary_length_(std::sqrt(
          scene.sigma /
          (scene.rho0 * std::fabs(scene.gravity[static_cast<std::size_t>(scene.dimension - 1)])))) {
}

double Puddle::height(const HostFields& fields, const Vec3& axis) const {
  const int dim = scene_.dimension;
  const std::size_t up = static_cast<std::size_t>(dim - 1);
  const HostField* x = find_field(fields, "x");
  const HostField* m = find_field(fields, "m");
  const HostField* rho = find_field(fields, "rho");
  if (!x || !m || !rho)
    return std::numeric_limits<double>::quiet_NaN();
  const double width = 0.25 * capillary_length_;
  const double norm =
      dim == 2 ? 1.0 / (std::sqrt(2.0 * pi) * width) : 1.0 / (2.0 * pi * width * width);
  double height = 0.0;
  for (int i = 0; i < x->count(); ++i) {
    const std::size_t at = static_cast<std::size_t>(i) * static_cast<std::size_t>(dim);
    double r2 = 0.0;
    for (std::size_t d = 0; d < up; ++d)
      r2 += (x->real[at + d] - axis[d]) * (x->real[at + d] - axis[d]);
    if (r2 < 25.0 * width * width)
      height += m->real[static_cast<std::size_t>(i)] / rho->real[static_cast<std::size_t>(i)] *
                norm * std::exp(-0.5 * r2 / (width * width));
  }
  return height;
}

std::vector<double> Puddle::values(const Observation& o, const std::vector<Observation>&,
                                   const HostFields* fields) const {
  const int up = scene_.dimension - 1;
  double width = 0.0;
  for (int d = 0; d < up; ++d)
    width += 0.5 * (o.upper[d] - o.lower[d]);
  return {height(*fields, o.center_of_mass), width / up + 0.5 * scene_.dx};
}

nlohmann::json Puddle::summary(const std::vector<Observation>& series, const HostFields*) const {
  const Observation& first = series.front();
  const Observation& last = series.back();
  const double theta = scene_.contact_angle * pi / 180.0;
  const double size = first.mass / scene_.rho0;
  const SessileShape expected = sessile_shape(scene_.dimension, size, theta, capillary_length_);
  const double limit = puddle_height(theta, capillary_length_);
  const double quarter = first.time + 0.75 * (last.time - first.time);
  double sums[2] = {0.0, 0.0};
  long late = 0;
  for (const auto& o : series)
    if (o.time >= quarter && std::isfinite(o.case_values.at(0))) {
      sums[0] += o.case_values.at(0);
      sums[1] += o.case_values.at(1);
      ++late;
    }
  const double height = sums[0] / static_cast<double>(late);
  const double width = sums[1] / static_cast<double>(late);
  const std::size_t up = static_cast<std::size_t>(scene_.dimension - 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // the Bond number of the half disk (hemisphere) of the liquid's area (volume)
  const double radius =
      scene_.dimension == 2 ? std::sqrt(2.0 * size / pi) : std::cbrt(1.5 * size / pi);
  const double height_theory = expected.valid ? expected.height : nan;
  const double width_theory = expected.valid ? expected.half_width : nan;
  return {
      {"puddle_height", height},
      {"puddle_height_theory", height_theory},
      {"puddle_height_error", (height - height_theory) / height_theory},
      {"puddle_height_limit", limit},
      {"puddle_height_limit_error", (height - limit) / limit},
      {"half_width", width},
      {"half_width_theory", width_theory},
      {"half_width_error", (width - width_theory) / width_theory},
      {"capillary_length", capillary_length_},
      {"bond_number", scene_.rho0 * std::fabs(scene_.gravity[up]) * radius * radius / scene_.sigma},
      {"contact_angle_prescribed", scene_.contact_angle},
      {"observations_late", late},
      {"speed_end", last.max_speed},
      {"kinetic_energy_end", last.kinetic_energy}};
}

} // namespace tensio
