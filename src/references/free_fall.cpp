// free_fall: a body whose internal forces sum to zero moves with its centre of mass on
// x0 + v0 t + g t^2 / 2 exactly; the metric is the largest deviation from it.
#include "references/free_fall.hpp"

#include <algorithm>
#include <cmath>

namespace tensio {

std::vector<double> FreeFall::values(const Observation& o, const std::vector<Observation>& earlier,
                                     const HostFields*) const {
  const Observation& first = earlier.empty() ? o : earlier.front();
  const double t = o.time - first.time;
  double error2 = 0.0;
  for (int d = 0; d < scene_.dimension; ++d) {
    const double v0 = scene_.velocity == "uniform" ? scene_.velocity_value[d] : 0.0;
    const double exact = first.center_of_mass[d] + v0 * t + 0.5 * scene_.gravity[d] * t * t;
    error2 += (o.center_of_mass[d] - exact) * (o.center_of_mass[d] - exact);
  }
  return {std::sqrt(error2)};
}

nlohmann::json FreeFall::summary(const std::vector<Observation>& series, const HostFields*) const {
  double worst = 0.0;
  for (const auto& o : series)
    worst = std::max(worst, o.case_values.at(0));
  const double t = series.back().time - series.front().time;
  double g = 0.0;
  for (double c : scene_.gravity)
    g += c * c;
  const double fall = 0.5 * std::sqrt(g) * t * t;
  return {{"center_of_mass_error", worst},
          {"fall_distance", fall},
          {"center_of_mass_relative_error", fall > 0.0 ? worst / fall : 0.0}};
}

} // namespace tensio
