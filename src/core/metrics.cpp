#include "core/metrics.hpp"

#include <algorithm>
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

Metrics::Metrics(const Scene& scene) : scene_(scene), reference_(make_reference(scene)) {}

std::string Metrics::csv_header() const {
  std::string h = "step,t,dt,dt_limit,kinetic_energy,max_speed";
  for (int d = 0; d < scene_.dimension; ++d)
    h += std::string(",com_") + axis[d];
  for (int d = 0; d < scene_.dimension; ++d)
    h += std::string(",lower_") + axis[d] + ",upper_" + axis[d];
  for (const auto& c : reference_->columns())
    h += "," + c;
  return h;
}

std::string Metrics::observe(Observation o, const HostFields* fields) {
  o.case_values = reference_->values(o, series_, fields);
  std::string r = std::to_string(o.step) + "," + number(o.time) + "," + number(o.dt) + "," +
                  o.dt_limit + "," + number(o.kinetic_energy) + "," + number(o.max_speed);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.center_of_mass[d]);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.lower[d]) + "," + number(o.upper[d]);
  for (double v : o.case_values)
    r += "," + number(v);
  series_.push_back(std::move(o));
  return r;
}

void Metrics::resume(const std::string& csv_rows) {
  std::istringstream in(csv_rows);
  std::string line;
  std::getline(in, line); // header
  const int d = scene_.dimension;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    Observation o;
    o.step = std::stol(cells[0]);
    o.time = std::stod(cells[1]);
    o.dt = std::stod(cells[2]);
    o.dt_limit = cells[3];
    o.kinetic_energy = std::stod(cells[4]);
    o.max_speed = std::stod(cells[5]);
    std::size_t k = 6;
    for (int c = 0; c < d; ++c)
      o.center_of_mass[c] = std::stod(cells[k++]);
    for (int c = 0; c < d; ++c) {
      o.lower[c] = std::stod(cells[k++]);
      o.upper[c] = std::stod(cells[k++]);
    }
    for (; k < cells.size(); ++k)
      o.case_values.push_back(std::stod(cells[k]));
    series_.push_back(std::move(o));
  }
}

nlohmann::json Metrics::summary(const HostFields* final_fields) const {
  nlohmann::json m = recorded_;
  if (!series_.empty()) {
    double max_speed = 0.0;
    for (const auto& o : series_)
      max_speed = std::max(max_speed, o.max_speed);
    m["max_velocity"] = max_speed;
    m["kinetic_energy_end"] = series_.back().kinetic_energy;
    m.update(reference_->summary(series_, final_fields));
  }
  return m;
}

} // namespace tensio
