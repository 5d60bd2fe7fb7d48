#pragma once
// Case metrics: what a run measures against its analytic reference (case.reference), from the
// time series of observations that diagnostics.csv also holds.
#include "core/host_fields.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensio {

// The liquid as a whole at one time.
struct Observation {
  long step = 0;
  double time = 0.0;
  double dt = 0.0;
  std::string dt_limit;
  double mass = 0.0;
  double kinetic_energy = 0.0;
  double max_speed = 0.0;
  Vec3 center_of_mass{};
  Vec3 lower{}, upper{};
};

class Metrics {
public:
  explicit Metrics(const Scene& scene) : scene_(scene) {}

  // The CSV header and one row for an observation (the case's own columns last).
  std::string csv_header() const;
  std::string csv_row(const Observation& o) const;
  void observe(const Observation& o);
  // The static disk: detection counts, normal angles and curvature errors from the fields of
  // the interface analysis (metrics.detection, .normals, .curvature_prescribed,
  // .curvature_computed).
  void analyse_static_disk(const HostFields& fields);
  // A diagnostic value of the run (e.g. correction-matrix fallbacks), reported with the metrics.
  void record(const std::string& name, double value) { recorded_[name] = value; }
  // metrics.* of summary.json
  nlohmann::json summary() const;

private:
  std::vector<std::string> case_columns() const;
  std::vector<double> case_values(const Observation& o) const;

  const Scene& scene_;
  std::vector<Observation> series_;
  nlohmann::json recorded_ = nlohmann::json::object();
  nlohmann::json static_disk_ = nlohmann::json::object();
};

} // namespace tensio
