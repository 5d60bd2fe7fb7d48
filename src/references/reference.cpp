#include "references/reference.hpp"

#include "kernels/constants.hpp"
#include "references/dam_break.hpp"
#include "references/free_fall.hpp"
#include "references/laplace.hpp"
#include "references/oscillation.hpp"
#include "references/puddle.hpp"
#include "references/rayleigh_plateau.hpp"
#include "references/sessile_drop.hpp"
#include "references/static_disk.hpp"

#include <algorithm>
#include <cmath>

namespace tensio {

std::unique_ptr<CaseReference> make_reference(const Scene& s) {
  if (s.reference == "free_fall")
    return std::make_unique<FreeFall>(s);
  if (s.reference == "static_disk")
    return std::make_unique<StaticDisk>(s);
  if (s.reference == "laplace")
    return std::make_unique<Laplace>(s);
  if (s.reference == "oscillating_drop")
    return std::make_unique<Oscillation>(s);
  if (s.reference == "dam_break")
    return std::make_unique<DamBreak>(s);
  if (s.reference == "rayleigh_plateau")
    return std::make_unique<RayleighPlateau>(s);
  if (s.reference == "sessile_drop")
    return std::make_unique<SessileDrop>(s);
  if (s.reference == "puddle")
    return std::make_unique<Puddle>(s);
  return std::make_unique<CaseReference>(s); // "none" and "rest": the generic metrics only
}

double equivalent_radius(const Scene& s) {
  if (s.shape == "disk" || s.shape == "sphere")
    return s.radius;
  if (s.shape == "cylinder")
    return 0.5 * s.size[1];
  // a rectangle or box with rounded corners: the shrunk box grown by a disk or ball of radius r
  const double r = s.corner_radius;
  const double a = s.size[0] - 2.0 * r, b = s.size[1] - 2.0 * r;
  if (s.dimension == 2)
    return std::sqrt((a * b + 2.0 * r * (a + b) + pi * r * r) / pi);
  const double c = s.size[2] - 2.0 * r;
  const double volume = a * b * c + 2.0 * r * (a * b + b * c + c * a) + pi * r * r * (a + b + c) +
                        4.0 / 3.0 * pi * r * r * r;
  return std::cbrt(3.0 * volume / (4.0 * pi));
}

std::vector<double> distances(const HostField& x, const Vec3& centre) {
  std::vector<double> r(x.count());
  for (int i = 0; i < x.count(); ++i) {
    double r2 = 0.0;
    for (int d = 0; d < x.components; ++d) {
      const double u = x.real[static_cast<std::size_t>(i) * x.components + d] - centre[d];
      r2 += u * u;
    }
    r[i] = std::sqrt(r2);
  }
  return r;
}

} // namespace tensio
