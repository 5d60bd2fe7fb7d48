#pragma once
// A run's measurements: the time series of observations that diagnostics.csv holds, with the
// case reference's own columns, and the metrics of summary.json.
#include "references/reference.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tensio {

class Metrics {
public:
  explicit Metrics(const Scene& scene);

  // Whether observe() and finish() need the particle fields on the host.
  bool needs_fields() const { return reference_->needs_fields(); }
  std::string csv_header() const;
  // Records an observation (with the reference's values) and returns its CSV row.
  std::string observe(Observation o, const HostFields* fields);
  // The series so far at full precision, for a checkpoint: the dataset history_values (one row
  // an observation), history_dt_limit (an index into labels) and the labels.
  HostFields history(std::vector<std::string>& labels) const;
  // Continues the series of an earlier run from its checkpoint's history.
  void resume(const HostFields& history, const std::vector<std::string>& labels);
  // diagnostics.csv as it stands: the header and a row for each observation so far.
  std::string csv_rows() const;
  // The step of the last observation, -1 before the first.
  long last_step() const { return series_.empty() ? -1 : series_.back().step; }
  // Adds the reference's own fields to a snapshot's.
  void annotate_snapshot(HostFields& fields) const { reference_->annotate_snapshot(fields); }
  // metrics.* of summary.json, with the final fields when the reference needs them.
  nlohmann::json summary(const HostFields* final_fields) const;
  // A diagnostic value of the run (e.g. correction-matrix fallbacks), reported with the metrics.
  void record(const std::string& name, double value) { recorded_[name] = value; }

private:
  std::string row(const Observation& o) const;

  const Scene& scene_;
  std::unique_ptr<CaseReference> reference_;
  std::vector<Observation> series_;
  nlohmann::json recorded_ = nlohmann::json::object();
};

} // namespace tensio
