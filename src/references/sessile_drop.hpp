#pragma once
#include "references/reference.hpp"

namespace tensio {

// sessile_drop: a drop on the floor of the walls (the lower face along the last axis) relaxing to
// the circular (spherical) cap of its own area (volume) that meets the floor at
// walls.contact_angle. The cap is measured by a circle (sphere) fitted to the surface particles
// of the drop (the largest body of particles linked within 1.5 dx, connected_body.hpp) more than
// dx above the floor (fits.hpp), its radius grown by dx / 2: the surface particles sit
// half a spacing inside the interface. From its centre's height z_c above the floor and radius R,
// the height h = z_c + R, the base radius b = sqrt(R^2 - z_c^2) and the angle through the liquid
// theta = 2 atan(h / b). The theory: 2D, A = R^2 (theta - sin theta cos theta); 3D,
// V = pi R^3 (2 + cos theta) (1 - cos theta)^2 / 3; h = R (1 - cos theta), b = R sin theta.
class SessileDrop : public CaseReference {
public:
  using CaseReference::CaseReference;
  std::vector<std::string> columns() const override {
    return {"contact_angle", "cap_height", "base_radius", "detached_particles"};
  }
  bool needs_fields() const override { return true; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>&,
                             const HostFields* fields) const override;
  nlohmann::json summary(const std::vector<Observation>& series, const HostFields*) const override;

  struct Cap {
    double contact_angle = 0.0; // degrees
    double height = 0.0;
    double base_radius = 0.0;
    double radius = 0.0;
    int detached = 0; // particles not of the drop (measure only)
  };
  // The cap of a drop of this area (2D) or volume (3D) at the prescribed contact angle.
  Cap theory(double volume) const;
  // The cap fitted to the particles (NaN where fewer than dimension + 2 surface particles lie
  // more than dx above the floor).
  Cap measure(const HostFields& fields) const;
};

} // namespace tensio
