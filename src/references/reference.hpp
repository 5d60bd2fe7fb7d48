#pragma once
// What a case is measured against (case.reference): its own columns of diagnostics.csv and its
// metrics in summary.json. One class per reference, each in its own file.
#include "core/host_fields.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <memory>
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
  std::vector<double> case_values; // the reference's columns
};

class CaseReference {
public:
  explicit CaseReference(const Scene& scene) : scene_(scene) {}
  virtual ~CaseReference() = default;
  CaseReference(const CaseReference&) = delete;
  CaseReference& operator=(const CaseReference&) = delete;

  virtual std::vector<std::string> columns() const { return {}; }
  // Whether values() and summary() read the particle fields (copied to the host for them).
  virtual bool needs_fields() const { return false; }
  // The reference's columns at one observation; earlier holds the observations before it.
  virtual std::vector<double> values(const Observation&, const std::vector<Observation>&,
                                     const HostFields*) const {
    return {};
  }
  // Fields the reference adds to each snapshot (computed on the host from the others).
  virtual void annotate_snapshot(HostFields&) const {}
  // metrics.* at the end of the run, from the whole series and the final fields.
  virtual nlohmann::json summary(const std::vector<Observation>&, const HostFields*) const {
    return nlohmann::json::object();
  }

protected:
  const Scene& scene_;
};

std::unique_ptr<CaseReference> make_reference(const Scene& scene);

// Shared geometry of the references: the radius of the circle (sphere) with the area (volume)
// of the initial shape, and particle distances to a centre.
double equivalent_radius(const Scene& scene);
std::vector<double> distances(const HostField& x, const Vec3& centre);

} // namespace tensio
