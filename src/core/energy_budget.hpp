#pragma once
// The energy a liquid's motion can draw on, for the stop criterion "kinetic energy growing
// without a source": the initial kinetic energy, the surface energy sigma (S_0 - S_min) the
// initial shape releases by relaxing to a disk or sphere of the same volume, and the
// gravitational energy M |g_d| (max_d - min_d) of a fall across the whole domain. In 2D every
// quantity is per unit depth.
#include "scene/scene.hpp"

namespace tensio {

// Surface (2D: perimeter) and volume (2D: area) of the scene's initial shape.
struct ShapeMeasure {
  double surface = 0.0;
  double volume = 0.0;
};
ShapeMeasure shape_measure(const Scene& scene);

// sigma (S_0 - S_min) + M |g| . (domain extent): the energy a motion can gain from a source.
double releasable_energy(const Scene& scene, double mass);

// The bound above which the kinetic energy means an unstable run: twice the initial kinetic
// energy plus the releasable energy, plus the kinetic energy of the whole mass at 0.1 c0 (past
// Mach 0.1 weakly compressible SPH is out of its range whatever the budget).
double kinetic_energy_limit(const Scene& scene, double c0, double mass, double kinetic0);

} // namespace tensio
