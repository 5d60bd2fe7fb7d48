#pragma once
#include "references/reference.hpp"

namespace tensio {

// dam_break: every detection method at the end of the run, and its flags on particles deep
// inside the liquid (the paper's figure 1).
class DamBreak : public CaseReference {
public:
  using CaseReference::CaseReference;
  bool needs_fields() const override { return true; }
  // adds `deep`, the depth test's verdict per particle (needs the wall positions in the fields)
  void annotate_snapshot(HostFields& fields) const override;
  nlohmann::json summary(const std::vector<Observation>&, const HostFields* fields) const override;
};

// The depth test: a point is empty when the liquid and wall particles within r_c of it are fewer
// than half of a full lattice neighbourhood (pi (r_c/dx)^2 in 2D, 4/3 pi (r_c/dx)^3 in 3D): open
// space, a cavity wider than the support, or spray. A particle is deep when no empty point lies
// within 2 r_c of it, i.e. it is more than about r_c inside liquid of at least half the rest
// density. A low-density region above that (where the colour drops below 0.9 and kernel
// summation flags particles) is no cavity: its particles stay deep, and flags there are false
// positives.
std::vector<bool> deep_particles(const HostField& x, const HostField* walls, double r_c, double dx);

} // namespace tensio
