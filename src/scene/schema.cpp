#include "scene/schema.hpp"

#include "kernels/band_table.hpp"
#include "kernels/curvature_table.hpp"
#include "kernels/delta_table.hpp"
#include "kernels/detection_table.hpp"
#include "kernels/kernel_table.hpp"
#include "kernels/normals_table.hpp"

#include "scene/methods_table.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tensio {
namespace {

Bound above(double v) {
  return {v, false, true};
}
Bound at_least(double v) {
  return {v, true, true};
}
Bound at_most(double v) {
  return {v, true, true};
}
Bound below(double v) {
  return {v, false, true};
}

KeySpec key(std::string path, ValueType type, std::string unit, std::string def, std::string doc) {
  KeySpec k;
  k.path = std::move(path);
  k.type = type;
  k.unit = std::move(unit);
  k.default_text = std::move(def);
  k.doc = std::move(doc);
  return k;
}

// The choices of a key from its table (kernels/*_table.hpp): the names, and the key's text
// followed by each name with its description.
template <class Entry, std::size_t N>
std::vector<std::string> names_of(const Entry (&table)[N]) {
  std::vector<std::string> names;
  for (const Entry& e : table)
    names.emplace_back(e.name);
  return names;
}
template <class Entry, std::size_t N>
std::string described(const std::string& lead, const Entry (&table)[N]) {
  std::string text = lead + ":";
  for (std::size_t i = 0; i < N; ++i)
    text += std::string(i ? ", " : " ") + "`" + table[i].name + "` (" + table[i].description + ")";
  return text + ".";
}

// surface_tension.method: none, the presets of src/scene/methods_table.hpp, custom
std::vector<std::string> method_names() {
  std::vector<std::string> names = names_of(presets);
  names.insert(names.begin(), "none");
  names.emplace_back("custom");
  return names;
}

// detection.combined_with: the tests the combined scheme can run on its candidates, as the
// analyses' combined variants name them (kernels/detection_table.hpp).
std::vector<std::string> combined_tests() {
  std::vector<std::string> names;
  for (const auto& v : detection::analysed)
    if (v.method == DetectionMethod::combined)
      for (const auto& m : detection::methods)
        if (m.value == v.combined_with)
          names.emplace_back(m.name);
  return names;
}

// The presets' detections, grouped: "A, B, css: kernel_summation; C: cover_vector".
std::string preset_detections() {
  std::vector<std::pair<std::string, std::string>> groups; // detection, presets
  for (const Preset& p : presets) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& g) { return g.first == p.detection; });
    if (it == groups.end())
      groups.emplace_back(p.detection, p.name);
    else
      it->second += std::string(", ") + p.name;
  }
  std::string text;
  for (const auto& [detection, names] : groups)
    text += (text.empty() ? "" : "; ") + names + ": " + detection;
  return text;
}

KeySpec with_choices(KeySpec k, std::vector<std::string> choices) {
  k.choices = std::move(choices);
  return k;
}
KeySpec bounded(KeySpec k, Bound lower, Bound upper = {}) {
  k.lower = lower;
  k.upper = upper;
  return k;
}

std::vector<KeySpec> make_keys() {
  using T = ValueType;
  return {
      key("case.name", T::string, "", "the file's stem",
          "Name of the case in outputs and reports."),
      key("case.description", T::string, "", "\"\"", "One line on what the case shows."),
      with_choices(key("case.dimension", T::integer, "", "2", "Spatial dimension."), {"2", "3"}),
      with_choices(
          key("case.reference", T::string, "", "\"none\"",
              "Analytic reference the run's metrics are measured against: `free_fall` "
              "(centre of mass against x0 + v0 t + g t^2/2), `rest` (a liquid that must "
              "stay at rest: largest speed and kinetic energy), `laplace` (inside pressure "
              "against sigma (d-1)/R of the shape's area, circularity, reach: the farthest "
              "particle from the centre of mass over R), "
              "`oscillating_drop` (period and amplitude decay rate of a damped cosine fitted to "
              "the deformation, against eq. 24 and 2 n (n - 1) nu / R^2), "
              "`static_disk` (every interface model on a disk or sphere without time "
              "integration), `dam_break` (every detection method in each snapshot, and "
              "their false positives deep inside the liquid), `rayleigh_plateau` (a "
              "perturbed cylinder: growth rate of the perturbation against Rayleigh's "
              "dispersion relation, the neck radius, pinch-off and the pieces), `sessile_drop` (a "
              "drop on "
              "the floor of walls: the contact angle, height and base of a circle or sphere "
              "fitted to its surface, against the cap of its volume at walls.contact_angle), "
              "`puddle` (a drop, or in 2D a slab, on the floor under gravity toward it: its height "
              "and half width "
              "against the Young-Laplace equilibrium of its volume, and the height against the "
              "infinite puddle's 2 sqrt(sigma / (rho g)) sin(theta / 2))."),
          {"none", "free_fall", "rest", "laplace", "oscillating_drop", "static_disk", "dam_break",
           "rayleigh_plateau", "sessile_drop", "puddle"}),

      with_choices(key("geometry.shape", T::string, "", "required",
                       "Initial liquid body: `disk` or `rectangle` in 2D, `sphere`, `box` or "
                       "`cylinder` (a liquid column along x with hemispherical ends, size = "
                       "[length, diameter, diameter]) in 3D, filled on the cell-centred lattice "
                       "about its centre."),
                   {"disk", "rectangle", "sphere", "box", "cylinder"}),
      bounded(key("geometry.dx", T::number, "m", "required", "Initial particle spacing."),
              above(0.0)),
      with_choices(key("geometry.lattice", T::string, "", "\"cartesian\"",
                       "How the body is filled: `cartesian` (the cell-centred lattice about its "
                       "centre) or `concentric` (a disk's rings, a sphere's shells, of spacing dx "
                       "about the centre, each with round(perimeter / dx) particles, or "
                       "round(area / dx^2) on a golden spiral: a start that fits the body, with no "
                       "stepped surface; each particle's mass gives rho0 over its ring's or "
                       "shell's volume)."),
                   {"cartesian", "concentric"}),
      with_choices(key("geometry.initial_pressure", T::string, "", "\"zero\"",
                       "The pressure the liquid starts at: `zero`, or `laplace`, the Laplace "
                       "pressure (d - 1) sigma / R of a disk or sphere of radius R, given by "
                       "the density of the Tait equation (rho0 (1 + gamma p / (rho0 c0^2))^(1 / "
                       "gamma)), so that a round drop starts in equilibrium and no breathing "
                       "mode is excited (needs a surface-tension method)."),
                   {"zero", "laplace"}),
      key("geometry.center", T::vector, "m", "origin", "Centre of the shape."),
      bounded(key("geometry.radius", T::number, "m", "required for disk and sphere",
                  "Radius of a disk or sphere."),
              above(0.0)),
      bounded(key("geometry.size", T::vector, "m", "required for rectangle and box",
                  "Side lengths of a rectangle or box."),
              above(0.0)),
      bounded(key("geometry.corner_radius", T::number, "m", "0",
                  "Radius that rounds a rectangle's corners, a box's edges and corners (the "
                  "rectangle or box shrunk by it, grown by a disk or ball of it): a start whose "
                  "curvature is bounded by 1 / corner_radius at every resolution, where a sharp "
                  "corner's grows as 1 / dx. At most half the smallest side."),
              at_least(0.0)),
      bounded(key("geometry.hole_radius", T::number, "m", "0",
                  "Radius of an empty hole about the centre (an interior void)."),
              at_least(0.0)),
      bounded(key("geometry.perturbation", T::number, "", "0",
                  "A cylinder's radius is R (1 + perturbation cos(2 pi (x - x_c) / "
                  "wavelength)): the seed of the Rayleigh-Plateau instability."),
              at_least(0.0), at_most(0.5)),
      bounded(key("geometry.wavelength", T::number, "m", "required with a perturbation",
                  "Wavelength of a cylinder's radius perturbation."),
              above(0.0)),

      key("domain.min", T::vector, "m", "centre - 5 x extent",
          "Lower corner of the computational box; a particle that leaves it stops the run."),
      key("domain.max", T::vector, "m", "centre + 5 x extent",
          "Upper corner of the computational box (default: 10 times the shape's extent)."),

      bounded(key("fluid.rho0", T::number, "kg/m^3", "1000", "Reference density."), above(0.0)),
      bounded(key("fluid.mu", T::number, "Pa s", "0.001", "Dynamic viscosity."), at_least(0.0)),
      bounded(key("fluid.sigma", T::number, "N/m", "0", "Surface tension coefficient."),
              at_least(0.0)),
      bounded(key("fluid.c0", T::number, "m/s", "the rule",
                  "Artificial speed of sound. Default: c0 = 10 max(u_ref, sqrt(sigma/(rho0 "
                  "l_ref)), sqrt(|g| l_ref))."),
              above(0.0)),
      bounded(key("fluid.gamma", T::number, "", "7", "Tait exponent."), above(0.0)),
      bounded(key("fluid.density_diffusion", T::number, "", "0",
                  "delta of the density diffusion of Molteni & Colagrossi (delta-SPH; 0.1 is "
                  "usual): damps the acoustic noise of weakly compressible SPH."),
              at_least(0.0)),
      key("fluid.negative_pressure", T::boolean, "", "true",
          "false floors the pressure at 0 and the density at rho0: the liquid sustains no "
          "tension (against the tensile instability of stretched free surfaces, and spray "
          "that drifts into walls)."),
      bounded(key("fluid.u_ref", T::number, "m/s", "largest initial speed",
                  "Reference speed for the c0 rule."),
              at_least(0.0)),
      bounded(key("fluid.l_ref", T::number, "m", "radius, or largest side",
                  "Reference length for the c0 rule."),
              above(0.0)),

      with_choices(key("kernel.name", T::string, "", "\"spiky3\"", "Smoothing kernel."),
                   names_of(smoothing::kernel_table)),
      bounded(key("kernel.support_over_dx", T::number, "", "3",
                  "Support radius over spacing, r_c/dx; h = r_c / (kernel's support in h)."),
              above(0.0), at_most(max_support_over_dx)),
      bounded(key("kernel.h_over_dx", T::number, "", "from support_over_dx",
                  "Smoothing length over spacing, h/dx (instead of support_over_dx, never both)."),
              above(0.0)),
      key("kernel.normalise_gradient", T::boolean, "", "false",
          "true scales the kernel gradient by one factor, so that the SPH gradient of a linear "
          "field is exact on the Cartesian lattice of spacing dx (spiky3 at r_c = 3 dx is 3.7 % "
          "weak in 2D and 1 % in 3D, at every resolution; smooth kernels within 1 %)."),

      bounded(key("neighbours.skin_over_dx", T::number, "", "0.15",
                  "Verlet skin over dx: the neighbour list holds the pairs within r_c + skin and "
                  "is rebuilt (with the sort by cell) only once a particle has moved skin / 2 "
                  "since the last build; the loops take the pairs within r_c in the order of "
                  "their ids, so a run is bitwise the run without the skin (0: a list at every "
                  "step), implicit viscosity included (built with TENSIO_NATIVE, whose SIMD "
                  "loops sum in lanes, to 1e-9 dx); with shifting within 1e-5 dx (without a "
                  "skin the shift takes the last binning's pairs, with one its own). "
                  "0.15, the default, is within 2 % of the fastest of 0.1 to 0.3 on each case "
                  "(1.15x on the 2D square drop and 1.19x on the 3D cube drop at 1e5 particles, "
                  "1.24x on the oscillating drop, 1.32x on the dam break, against skin 0; "
                  "bench/results/cpu/skin.md)."),
              at_least(0.0), at_most(max_skin_over_dx)),

      with_choices(
          key("initial_velocity.type", T::string, "", "\"rest\"",
              "`rest`, `uniform` (value) or `oscillating_drop` (eqs. 22-23 with u0, r0; in "
              "3D their axisymmetric counterpart, the strain u0 / r0 exp(-r / r0) "
              "(x, -y / 2, -z / 2))."),
          {"rest", "uniform", "oscillating_drop"}),
      key("initial_velocity.value", T::vector, "m/s", "zero", "Velocity of `uniform`."),
      bounded(key("initial_velocity.u0", T::number, "m/s", "2", "u0 of eqs. 22-23."),
              at_least(0.0)),
      bounded(key("initial_velocity.r0", T::number, "m", "0.05", "r0 of eqs. 22-23."), above(0.0)),

      key("body_force.gravity", T::vector, "m/s^2", "zero", "Gravitational acceleration g."),

      with_choices(key("walls.type", T::string, "", "\"none\"",
                       "Solid walls of dummy particles (Adami et al. 2012): `tank` (no lid: "
                       "the top face, along the last axis, is open) or `box` (closed)."),
                   {"none", "tank", "box"}),
      key("walls.min", T::vector, "m", "required with walls", "Inner lower corner of the walls."),
      key("walls.max", T::vector, "m", "required with walls", "Inner upper corner of the walls."),
      bounded(key("walls.layers", T::integer, "", "ceil(r_c / dx)",
                  "Layers of wall particles (at least enough to fill r_c)."),
              at_least(1.0), at_most(100.0)),
      bounded(key("walls.contact_angle", T::number, "deg", "required with surface tension at walls",
                  "Static contact angle through the liquid (90 neutral, below 90 wetting): the "
                  "normals of the band near a wall turn to n_w cos(theta) + t_w sin(theta) and "
                  "the wall takes the force's wall-normal part (kernels/wetting.hpp)."),
              above(0.0), below(180.0)),

      key("run.integrate", T::boolean, "", "true",
          "false: a geometry-only scene (the plan has no time integration)."),
      bounded(key("run.t_end", T::number, "s", "required when integrating",
                  "The run stops at the first step with t >= t_end."),
              above(0.0)),
      bounded(key("run.output_interval", T::number, "s", "t_end / 20",
                  "Time between snapshots (at most 1e5 over t_end; at most one a step)."),
              above(0.0)),
      bounded(key("run.diagnostics_interval", T::number, "s", "t_end / 1000",
                  "Time between rows of diagnostics.csv (at most 1e7 over t_end; at most one a "
                  "step)."),
              above(0.0)),
      bounded(key("run.checkpoint_interval", T::number, "s", "output_interval",
                  "Time between checkpoints (one is always written at the end; at most 1e5 over "
                  "t_end)."),
              above(0.0)),
      bounded(key("run.dt", T::number, "s", "adaptive", "A fixed time step instead of the limits."),
              above(0.0)),
      bounded(key("run.cfl", T::number, "", "0.25", "Acoustic factor C in dt <= C h/(c0 + |v|)."),
              above(0.0), at_most(1.0)),
      bounded(
          key("run.max_steps", T::integer, "", "0", "Stop after this many steps (0: no limit)."),
          at_least(0.0)),
      bounded(key("run.max_particles", T::integer, "", "fitted to memory",
                  "The most particles (liquid and walls) a run may hold: `check` and `run` "
                  "estimate the count and the memory from the geometry before allocating, and "
                  "refuse a larger scene. Default: those whose fields fill half the memory of the "
                  "device (the host's for Serial and OpenMP)."),
              at_least(1.0), at_most(2147483647.0)),
      bounded(key("run.max_density_ratio", T::number, "", "1.2",
                  "The run stops as unstable when a particle's density leaves [rho0 / r, r rho0] "
                  "(weakly compressible SPH is built for about 1 % variation)."),
              above(1.0)),
      key("run.energy_check", T::boolean, "", "true",
          "Stop as unstable when the kinetic energy exceeds twice the energy available to it "
          "(initial kinetic energy, the surface energy the initial shape can release, the "
          "gravitational energy across the domain) plus that of the whole liquid at 0.1 c0."),

      key("run.stage_timing", T::boolean, "", "false",
          "true waits for each stage's kernels to finish (a fence) and times it: the summary's "
          "stage_seconds and the report's time per stage. false leaves the stages unfenced, so "
          "that a GPU queues one stage behind another; each stage is still a Kokkos profiling "
          "region (tensio::<stage>) that Kokkos Tools can time. `tensio bench` always times."),

      key("output.snapshots", T::boolean, "", "true", "Write HDF5 snapshots and the XDMF index."),

      with_choices(key("surface_tension.method", T::string, "", "\"none\"",
                       described("Interface model: the paper's Table 1 presets `A`, `B`, `C`, "
                                 "Tensio's `css` and `balanced`, or `custom` with the ingredients "
                                 "below, or `none`, no surface-tension stages. The presets",
                                 presets)),
                   method_names()),
      with_choices(key("surface_tension.detection", T::string, "", preset_detections(),
                       described("Surface-particle detection", detection::methods)),
                   names_of(detection::methods)),
      with_choices(key("surface_tension.normals", T::string, "", "set by the preset",
                       described("Normal scheme (custom only)", normals::schemes)),
                   names_of(normals::schemes)),
      with_choices(
          key("surface_tension.curvature", T::string, "", "set by the preset",
              "Curvature formula (custom only): the paper's `morris`, `sirotkin` and "
              "`adami`, or `sirotkin_band`, eq. 18 with the correction matrix of the "
              "band's own neighbours (exact for a linear normal over the set it sums; "
              "eq. 18 reads about 25 % low on the band's innermost layer), or "
              "`surface_fit`, the surface divergence of the normals fitted over the surface "
              "particles only: their normals' tangential components, fitted by weighted "
              "least squares as linear functions of the tangential coordinates in the "
              "particle's normal frame, moved half a spacing out to the interface (no "
              "inward bias; needs a surface set, is at the interface already, and serves "
              "the balanced force with balanced_curvature = \"surface\")."),
          names_of(curvature::formulas)),
      with_choices(key("surface_tension.curvature_at", T::string, "", "\"particle\"",
                       "Where the band's curvature is taken: `particle` (the level set through "
                       "each particle, the paper's), or `interface`: moved along the normal to the "
                       "surface, kappa / (1 + kappa s / (d - 1)) with s the particle's depth below "
                       "the outermost particles + dx / 2 (needs a surface set)."),
                   {"particle", "interface"}),
      with_choices(key("surface_tension.balanced_curvature", T::string, "", "\"band\"",
                       "Whose curvature the balanced force's interface pressure sigma kappa_i "
                       "averages, over i's support (force = \"balanced\"): `band` (the band "
                       "particles) or `surface` (the surface particles of the band: the "
                       "interface's own curvature, without the band's inner layers, which eq. 18 "
                       "reads about 25 % low; a particle with none in its support keeps its own "
                       "kappa_i; needs a transition band)."),
                   {"band", "surface"}),
      with_choices(key("surface_tension.delta", T::string, "", "set by the preset",
                       described("Surface delta (custom only)", surface_force::deltas)),
                   names_of(surface_force::deltas)),
      with_choices(
          key("surface_tension.band", T::string, "", "set by the preset",
              described("Particles that carry curvature and force (custom only)", normals::bands)),
          names_of(normals::bands)),
      with_choices(key("surface_tension.force", T::string, "",
                       "A, B, C, custom: csf; css: css; balanced: balanced",
                       "The surface force (custom only): `csf`, the paper's body force -sigma "
                       "kappa nhat delta on the band; `css`, the continuum surface stress tau = "
                       "sigma delta (I - nhat nhat), summed in pairs like the pressure so that "
                       "the total momentum is conserved to round-off (needs no curvature); "
                       "`balanced`, the free surface's pressure condition p = sigma kappa written "
                       "with the momentum equation's pressure operator, (sigma kappa_i - p_ref) "
                       "sum_j (V_i^2 + V_j^2) grad W_ij / m_i on the band, kappa_i the band's "
                       "average curvature (see balanced_curvature) and p_ref, the Laplace "
                       "pressure of the liquid's volume, taken out of the pressure term and the "
                       "equation of state's background pressure (a drop at rest is at rho0); a "
                       "uniform Laplace pressure balances it at every particle (no delta, no "
                       "lambda; no walls)."),
                   {"csf", "css", "balanced"}),
      bounded(key("surface_tension.artificial_stress", T::number, "", "0.3",
                  "css: Monaghan's (2000) eps: each pair's stress is scaled by 1 - eps (W(r) / "
                  "W(dx))^4, so that surface particles closer than about 0.8 dx repel instead of "
                  "pairing up under the tension (the tensile instability)."),
              at_least(0.0), at_most(10.0)),
      bounded(key("surface_tension.coefficient", T::number, "",
                  "A: 3, B: 6.5, C: 1, custom: 1 (css: normalised; balanced: none)",
                  "lambda of the surface delta."),
              above(0.0)),
      key("surface_tension.normalise_delta", T::boolean, "", "the css force: true; otherwise false",
          "true computes lambda when the run starts, so that the delta integrates to one across "
          "a flat free surface of the Cartesian lattice with this kernel, support, detection, "
          "normals and band (instead of a coefficient calibrated for one of them); with the css "
          "force, so that the stress pulls across a cut normal to that surface as hard as a "
          "pressure sigma per unit length pushes through the bulk."),
      key("surface_tension.allow_correction_matrix", T::boolean, "", "true",
          "false forbids the correction-matrix stage (and the ingredients that need it)."),
      bounded(key("detection.threshold", T::number, "", "0.9",
                  "Kernel summation: surface where the colour c_i is below this."),
              above(0.0), at_most(1.0)),
      bounded(key("detection.candidate_threshold", T::number, "", "0.97",
                  "Combined scheme: candidates where c_i is below this."),
              above(0.0), at_most(1.0)),
      bounded(key("detection.cone_angle", T::number, "deg", "60",
                  "Cover vector: full angle theta of the cone about b_i."),
              above(0.0), at_most(180.0)),
      bounded(key("detection.sector_radius_over_rc", T::number, "", "1",
                  "Disk sectors: radius of the disk over r_c."),
              above(0.0), at_most(1.0)),
      bounded(key("detection.sectors", T::integer, "", "8",
                  "Disk sectors in 2D (3D uses the 26 directions of a cube)."),
              at_least(3.0), at_most(64.0)),
      with_choices(key("detection.combined_with", T::string, "", "\"cover_vector\"",
                       "The test the combined scheme runs on its candidates."),
                   combined_tests()),
      bounded(key("normals.epsilon_dx", T::number, "", "0.01",
                  "Normal filter (eq. 13): keep n_i where |n_i| > epsilon_dx / dx."),
              above(0.0)),
      with_choices(key("shifting.method", T::string, "", "\"none\"",
                       "Particle shifting after each drift: `fickian` (Lind et al. 2012 "
                       "diffusion, Sun et al. 2017 surface treatment: full in the bulk, "
                       "tangential on and near the detected surface, the wall particles "
                       "counted with the liquid; needs a surface-tension method for the "
                       "surface flags and normals)."),
                   {"none", "fickian"}),
      bounded(key("shifting.coefficient", T::number, "", "0.5",
                  "A of the shifting diffusion D = A h |v_i| dt (Lind et al. 2012 use 1 to 6; 2 "
                  "gives a 9 % period error on the water oscillating drop, 0.5 gives 1.2 %)."),
              above(0.0), at_most(100.0)),
      bounded(
          key("shifting.max_over_dx", T::number, "", "0.1", "Cap on one step's shift, over dx."),
          above(0.0), at_most(0.5)),
      with_choices(key("viscosity.integration", T::string, "", "\"explicit\"",
                       "`implicit`: the viscous term by backward Euler, solved by conjugate "
                       "gradients (Kokkos Kernels) after the other forces, so that the step is "
                       "not bound by 0.125 h^2 rho0 / mu (very viscous liquids; not with walls)."),
                   {"explicit", "implicit"}),
      with_choices(
          key("viscosity.form", T::string, "", "\"laplacian\"",
              "The viscous pair term. `laplacian`: eq. 2's, eta v_ij dW/dr / r (Morris; Hu & "
              "Adams), the Laplacian of v, whose dissipation eta |grad v|^2 misses the free "
              "surface's traction: an irrotational mode (the oscillating drop) decays at half "
              "the rate. `central`: Monaghan's pair force along r_ij, eta (d + 2) (v_ij . r_ij) "
              "dW/dr / r^3, which dissipates 2 eta e:e like the Navier-Stokes stress, at a free "
              "surface too (README.md, \"The models\"; explicit steps, no walls)."),
          {"laplacian", "central"}),
      bounded(key("viscosity.artificial", T::number, "", "0",
                  "alpha of Monaghan's (1992) artificial viscosity, added to the momentum "
                  "equation for approaching pairs: Pi_ij = -alpha c0 h mu_ij / rho_ij, mu_ij = h "
                  "v_ij . r_ij / (r^2 + 0.01 h^2) (kernels/pair_terms.hpp). It keeps two "
                  "particles of a free jet at p = 0 from passing through each other "
                  "(cases/dam_break.toml, 0.01 as in DualSPHysics's dam breaks); 0: none, the "
                  "paper's model. Between liquid particles only, not at walls."),
              at_least(0.0), at_most(1.0)),
      bounded(key("viscosity.tolerance", T::number, "", "1e-8",
                  "Relative residual |M v* - A v| / |M v*| at which CG stops."),
              above(0.0), at_most(1e-2)),
      bounded(key("viscosity.max_iterations", T::integer, "", "500",
                  "CG iterations per component before the run stops as unstable."),
              at_least(1.0), at_most(100000.0)),
  };
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

} // namespace

const std::vector<KeySpec>& scene_keys() {
  static const std::vector<KeySpec> keys = make_keys();
  return keys;
}

const KeySpec* find_key(const std::string& path) {
  for (const auto& k : scene_keys())
    if (k.path == path)
      return &k;
  return nullptr;
}

namespace {

const std::string& literal_default(const std::string& path, ValueType type) {
  const KeySpec* k = find_key(path);
  if (k == nullptr)
    throw std::logic_error("the schema has no key " + path);
  if (k->type != type)
    throw std::logic_error("the schema's " + path + " is a " + type_name(k->type) + ", not a " +
                           type_name(type));
  return k->default_text;
}

[[noreturn]] void not_literal(const std::string& path, const std::string& text) {
  throw std::logic_error("the schema's default of " + path + " (" + text +
                         ") is not a literal: its section reader computes it");
}

} // namespace

double default_number(const std::string& path) {
  const std::string& text = literal_default(path, ValueType::number);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    not_literal(path, text);
  return v;
}

long default_integer(const std::string& path) {
  const std::string& text = literal_default(path, ValueType::integer);
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
    not_literal(path, text);
  return v;
}

bool default_boolean(const std::string& path) {
  const std::string& text = literal_default(path, ValueType::boolean);
  if (text != "true" && text != "false")
    not_literal(path, text);
  return text == "true";
}

std::string default_string(const std::string& path) {
  const std::string& text = literal_default(path, ValueType::string);
  if (text.size() < 2 || text.front() != '"' || text.back() != '"')
    not_literal(path, text);
  return text.substr(1, text.size() - 2);
}

std::array<double, 3> default_vector(const std::string& path) {
  const std::string& text = literal_default(path, ValueType::vector);
  if (text != "zero" && text != "origin")
    not_literal(path, text);
  return {};
}

std::string closest_key(const std::string& path) {
  std::string best;
  std::size_t best_distance = 4; // farther than 3 edits is no suggestion
  for (const auto& k : scene_keys()) {
    const std::size_t d = edit_distance(path, k.path);
    if (d < best_distance) {
      best_distance = d;
      best = k.path;
    }
  }
  return best;
}

std::string choices_text(const KeySpec& k) {
  std::string s;
  for (const auto& c : k.choices)
    s += (s.empty() ? "" : ", ") + c;
  return s;
}

std::string type_name(ValueType type) {
  switch (type) {
  case ValueType::number:
    return "number";
  case ValueType::integer:
    return "integer";
  case ValueType::boolean:
    return "boolean";
  case ValueType::string:
    return "string";
  case ValueType::vector:
    return "array of numbers (one per dimension)";
  }
  return "";
}

std::string keys_markdown() {
  std::ostringstream out;
  out << "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n";
  for (const auto& k : scene_keys()) {
    std::string type = k.type == ValueType::vector ? "vector" : type_name(k.type);
    std::string doc = k.doc;
    if (!k.choices.empty() && k.type == ValueType::string) {
      doc += " One of:";
      for (const auto& c : k.choices)
        doc += " `" + c + "`";
      doc += ".";
    }
    out << "| `" << k.path << "` | " << type << " | " << (k.unit.empty() ? "-" : k.unit) << " | "
        << escape_cell(k.default_text) << " | " << escape_cell(doc) << " |\n";
  }
  return out.str();
}

} // namespace tensio
