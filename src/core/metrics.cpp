#include "core/metrics.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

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

std::string Metrics::row(const Observation& o) const {
  std::string r = std::to_string(o.step) + "," + number(o.time) + "," + number(o.dt) + "," +
                  o.dt_limit + "," + number(o.kinetic_energy) + "," + number(o.max_speed);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.center_of_mass[d]);
  for (int d = 0; d < scene_.dimension; ++d)
    r += "," + number(o.lower[d]) + "," + number(o.upper[d]);
  for (double v : o.case_values)
    r += "," + number(v);
  return r;
}

std::string Metrics::observe(Observation o, const HostFields* fields) {
  o.case_values = reference_->values(o, series_, fields);
  std::string r = row(o);
  series_.push_back(std::move(o));
  return r;
}

std::string Metrics::csv_rows() const {
  std::string rows = csv_header() + "\n";
  for (const auto& o : series_)
    rows += row(o) + "\n";
  return rows;
}

namespace {

// The columns of history_values before the reference's own: step, t, dt, mass, kinetic energy,
// max speed, then the centre of mass, lower and upper corners per dimension.
int fixed_columns(int dim) {
  return 6 + 3 * dim;
}

} // namespace

HostFields Metrics::history(std::vector<std::string>& labels) const {
  const int dim = scene_.dimension;
  const int width = fixed_columns(dim) + static_cast<int>(reference_->columns().size());
  HostField values{"history_values", width, false, {}, {}};
  HostField limits{"history_dt_limit", 1, true, {}, {}};
  labels.clear();
  for (const auto& o : series_) {
    if (static_cast<int>(o.case_values.size()) + fixed_columns(dim) != width)
      throw std::logic_error("an observation without every column of its reference");
    values.real.insert(values.real.end(), {static_cast<double>(o.step), o.time, o.dt, o.mass,
                                           o.kinetic_energy, o.max_speed});
    for (int d = 0; d < dim; ++d)
      values.real.push_back(o.center_of_mass[d]);
    for (int d = 0; d < dim; ++d)
      values.real.insert(values.real.end(), {o.lower[d], o.upper[d]});
    values.real.insert(values.real.end(), o.case_values.begin(), o.case_values.end());
    auto at = std::find(labels.begin(), labels.end(), o.dt_limit);
    if (at == labels.end())
      at = labels.insert(labels.end(), o.dt_limit);
    limits.integer.push_back(static_cast<int>(at - labels.begin()));
  }
  return {values, limits};
}

void Metrics::resume(const HostFields& history, const std::vector<std::string>& labels) {
  const int dim = scene_.dimension;
  const int width = fixed_columns(dim) + static_cast<int>(reference_->columns().size());
  const HostField* values = find_field(history, "history_values");
  const HostField* limits = find_field(history, "history_dt_limit");
  if (!values || !limits || values->components != width || values->count() != limits->count())
    throw std::runtime_error("the checkpoint's diagnostics series does not fit this case's "
                             "reference");
  series_.clear();
  for (int k = 0; k < values->count(); ++k) {
    const double* v = values->real.data() + static_cast<std::size_t>(k) * width;
    const int label = limits->integer[static_cast<std::size_t>(k)];
    if (label < 0 || label >= static_cast<int>(labels.size()))
      throw std::runtime_error("the checkpoint's diagnostics series names no time-step limit");
    Observation o;
    o.step = static_cast<long>(v[0]);
    o.time = v[1];
    o.dt = v[2];
    o.mass = v[3];
    o.kinetic_energy = v[4];
    o.max_speed = v[5];
    o.dt_limit = labels[static_cast<std::size_t>(label)];
    int c = 6;
    for (int d = 0; d < dim; ++d)
      o.center_of_mass[d] = v[c++];
    for (int d = 0; d < dim; ++d) {
      o.lower[d] = v[c++];
      o.upper[d] = v[c++];
    }
    o.case_values.assign(v + c, v + width);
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
