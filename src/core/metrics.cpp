#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tensio {
namespace {

const char* axis[3] = {"x", "y", "z"};

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

} // namespace

std::vector<std::string> Metrics::case_columns() const {
  if (scene_.reference == "free_fall")
    return {"center_of_mass_error"};
  return {};
}

// free_fall: |x_com(t) - (x_com(0) + v0 t + g t^2 / 2)|, the deviation from the exact
// trajectory of a body whose internal forces sum to zero.
std::vector<double> Metrics::case_values(const Observation& o) const {
  if (scene_.reference != "free_fall" || series_.empty())
    return std::vector<double>(case_columns().size(), 0.0);
  const Observation& first = series_.front();
  const double t = o.time - first.time;
  double error2 = 0.0;
  for (int d = 0; d < scene_.dimension; ++d) {
    const double v0 = scene_.velocity == "uniform" ? scene_.velocity_value[d] : 0.0;
    const double exact = first.center_of_mass[d] + v0 * t + 0.5 * scene_.gravity[d] * t * t;
    error2 += (o.center_of_mass[d] - exact) * (o.center_of_mass[d] - exact);
  }
  return {std::sqrt(error2)};
}

std::string Metrics::csv_header() const {
  std::string h = "step,t,dt,dt_limit,kinetic_energy,max_speed";
  for (int d = 0; d < scene_.dimension; ++d)
    h += std::string(",com_") + axis[d];
  for (int d = 0; d < scene_.dimension; ++d)
    h += std::string(",lower_") + axis[d] + ",upper_" + axis[d];
  for (const auto& c : case_columns())
    h += "," + c;
  return h;
}

std::string Metrics::csv_row(const Observation& o) const {
  std::string r = std::to_string(o.step) + "," + number(o.time) + "," + number(o.dt) + "," +
                  o.dt_limit + "," + number(o.kinetic_energy) + "," + number(o.max_speed);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.center_of_mass[d]);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.lower[d]) + "," + number(o.upper[d]);
  for (double v : case_values(o))
    r += "," + number(v);
  return r;
}

void Metrics::observe(const Observation& o) {
  series_.push_back(o);
}

nlohmann::json Metrics::summary() const {
  nlohmann::json m = nlohmann::json::object();
  if (series_.empty())
    return m;
  const Observation& last = series_.back();
  double max_speed = 0.0;
  for (const auto& o : series_)
    max_speed = std::max(max_speed, o.max_speed);
  m["max_velocity"] = max_speed;
  m["kinetic_energy_end"] = last.kinetic_energy;
  if (scene_.reference == "free_fall") {
    double worst = 0.0;
    for (const auto& o : series_)
      worst = std::max(worst, case_values(o)[0]);
    const double t = last.time - series_.front().time;
    double g = 0.0;
    for (double c : scene_.gravity)
      g += c * c;
    const double fall = 0.5 * std::sqrt(g) * t * t;
    m["center_of_mass_error"] = worst;
    m["fall_distance"] = fall;
    m["center_of_mass_relative_error"] = fall > 0.0 ? worst / fall : 0.0;
  }
  return m;
}

} // namespace tensio
