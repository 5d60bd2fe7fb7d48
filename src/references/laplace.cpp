// laplace (methods.md, "Analytic references"): the mean pressure of the particles within R/2 of
// the centre of mass against sigma (d-1) / R, with R the radius of the circle (sphere) of the
// initial area (volume): L / sqrt(pi) for the square drop. The drop's acoustic breathing mode
// (period about 2 R / c0) makes the inside pressure oscillate about its mean, so the metric is
// the time mean over the last quarter of the run (pressure_inside_end is the last value).
// Circularity: the standard deviation of the surface particles' distance to the centre of mass
// over its mean, at the end. Reach: the largest particle distance to the centre of mass over R,
// which stays near 1 for a drop that holds together and grows with every particle it throws out.
#include "references/laplace.hpp"

#include <algorithm>
#include <cmath>

namespace tensio {
namespace {

struct Inside {
  double pressure = 0.0;
  double circularity = 0.0;
  double reach = 0.0;
};

Inside measure(const Scene& s, const Observation& o, const HostFields& fields) {
  Inside in;
  const double R = equivalent_radius(s);
  const auto r = distances(*find_field(fields, "x"), o.center_of_mass);
  const auto& p = find_field(fields, "p")->real;
  double sum = 0.0;
  long count = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] < 0.5 * R) {
      sum += p[i];
      ++count;
    }
  in.pressure = count ? sum / count : 0.0;
  in.reach = r.empty() ? 0.0 : *std::max_element(r.begin(), r.end()) / R;
  if (const HostField* surface = find_field(fields, "surface")) {
    double s1 = 0.0, s2 = 0.0;
    long k = 0;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (surface->integer[i]) {
        s1 += r[i];
        s2 += r[i] * r[i];
        ++k;
      }
    const double mean = k ? s1 / k : 0.0;
    in.circularity = k ? std::sqrt(std::max(0.0, s2 / k - mean * mean)) / mean : 0.0;
  }
  return in;
}

} // namespace

double Laplace::theory() const {
  return scene_.sigma * (scene_.dimension - 1) / equivalent_radius(scene_);
}

std::vector<double> Laplace::values(const Observation& o, const std::vector<Observation>&,
                                    const HostFields* fields) const {
  const Inside in = measure(scene_, o, *fields);
  return {in.pressure, in.circularity, in.reach};
}

nlohmann::json Laplace::summary(const std::vector<Observation>& series, const HostFields*) const {
  const Observation& last = series.back();
  const double p_theory = theory();
  double max_run = 0.0, max_late = 0.0, late_sum = 0.0, reach_run = 0.0;
  long late = 0;
  const double half = 0.5 * (series.front().time + last.time);
  const double quarter = series.front().time + 0.75 * (last.time - series.front().time);
  for (const auto& o : series) {
    max_run = std::max(max_run, o.max_speed);
    reach_run = std::max(reach_run, o.case_values.at(2));
    if (o.time >= half)
      max_late = std::max(max_late, o.max_speed);
    if (o.time >= quarter) {
      late_sum += o.case_values.at(0);
      ++late;
    }
  }
  const double p_mean = late ? late_sum / late : last.case_values.at(0);
  const double R = equivalent_radius(scene_);
  const double capillary_time =
      std::sqrt(scene_.rho0 * std::pow(R, 3) / std::max(scene_.sigma, 1e-300));
  return {{"pressure_inside_mean", p_mean},
          {"pressure_inside_end", last.case_values.at(0)},
          {"pressure_theory", p_theory},
          {"laplace_pressure_error", std::fabs(p_mean - p_theory) / p_theory},
          {"circularity", last.case_values.at(1)},
          {"reach_end", last.case_values.at(2)},
          {"reach_max", reach_run},
          {"equivalent_radius", R},
          {"max_velocity", last.max_speed},
          {"max_velocity_run", max_run},
          {"max_spurious_velocity", max_late},
          {"capillary_velocity", scene_.mu > 0.0 ? scene_.sigma / scene_.mu : 0.0},
          {"capillary_time", capillary_time},
          {"capillary_times_run", (last.time - series.front().time) / capillary_time},
          {"kinetic_energy_end", last.kinetic_energy}};
}

} // namespace tensio
