#pragma once
#include "references/reference.hpp"
#include "scene/sessile_shape.hpp"

namespace tensio {

// puddle: a drop on the floor of the walls under gravity toward the floor (body_force.gravity
// along the last axis, negative) spreads to the Young-Laplace equilibrium of its own area
// (volume) that meets the floor at walls.contact_angle (sessile_shape.hpp). Measured: the height
// on the vertical axis through the liquid's centre of mass, as the sum of the particles' volumes
// m / rho weighted by a normalised Gaussian of the horizontal distance to the axis, of width
// l_c / 4 (cut at 5 widths). On a lattice of spacing dx such a sum is the column's height to
// within 2 exp(-2 pi^2 (width / dx)^2), 1e-5 at width = 0.8 dx (Poisson summation); the top of a
// puddle of Bond number 10 is flat over several l_c, and the sum needs no detection and averages
// the surface's roughness. The half
// width (half the liquid's extent along each horizontal axis, averaged over them, plus dx / 2:
// the outermost particles sit half a spacing inside the interface). Against the equilibrium's
// height and half width, and against the infinite puddle's height 2 l_c sin(theta / 2), the limit
// at large Bond number rho g R0^2 / sigma.
class Puddle : public CaseReference {
public:
  explicit Puddle(const Scene& scene);
  std::vector<std::string> columns() const override { return {"puddle_height", "half_width"}; }
  bool needs_fields() const override { return true; }
  std::vector<double> values(const Observation& o, const std::vector<Observation>&,
                             const HostFields* fields) const override;
  nlohmann::json summary(const std::vector<Observation>& series, const HostFields*) const override;

  double capillary_length() const { return capillary_length_; }
  // The measured height of the liquid about the vertical through `axis`.
  double height(const HostFields& fields, const Vec3& axis) const;

private:
  double capillary_length_;
};

} // namespace tensio
