#pragma once
// A validated scene: every value in SI units, every default filled in, every cross-key rule
// checked (see schema.cpp for the keys and parse.cpp for the checks). The reader fills in every
// member, from the scene file or from the schema, which is the one place a default is written:
// none is defaulted here.
#include <array>
#include <map>
#include <string>
#include <vector>

namespace tensio {

using Vec3 = std::array<double, 3>; // components beyond the scene's dimension are 0

// Limits of a scene that keep every run finite: the widest kernel support (r_c / dx), and the
// most snapshots (or checkpoints) and diagnostics rows that the intervals may ask for over t_end.
constexpr double max_support_over_dx = 20.0;
// The largest Verlet skin, over dx (neighbours.skin_over_dx).
constexpr double max_skin_over_dx = 3.0;
constexpr double max_snapshots = 1e5;
constexpr double max_diagnostics_rows = 1e7;
// and the most diagnostics rows that all checkpoints together write (each holds the series)
constexpr double max_series_writes = 1e9;

// The interface model: the paper's Table 1 presets or a custom combination, resolved to its
// ingredients (methods.md, steps 1 to 5).
struct SurfaceTension {
  std::string method;    // none, A, B, C, css, custom
  std::string detection; // kernel_summation, cover_vector, disk_sectors, combined, none
  std::string normals; // color_gradient, color_gradient_corrected, russell, ordoubadi, cover_vector
  std::string curvature;      // morris, sirotkin, adami, sirotkin_band; empty with the css force
  std::string delta;          // gradient, inverse_dx, kernel
  std::string band;           // transition, surface, filter
  double coefficient{};       // lambda of the surface delta
  std::string force;          // csf (a body force sigma kappa nhat delta), css (a surface stress)
  double artificial_stress{}; // css: Monaghan's eps, against the tensile instability
  // true: lambda is computed when the run starts, so that the delta integrates to one across a
  // flat free surface of the Cartesian lattice (core/delta_normalisation.hpp)
  bool normalise_delta{};
  bool allow_correction_matrix{};
  std::string curvature_at; // particle, interface
  // the balanced force's curvature: the Shepard average over the band, or the surface particles
  std::string balanced_curvature; // band, surface
  // [detection]
  double threshold{};
  double candidate_threshold{};
  double cone_angle{}; // degrees, the full angle theta of the cone
  double sector_radius_over_rc{};
  int sectors{};
  std::string combined_with;
  // [normals]
  double epsilon_dx{}; // epsilon = epsilon_dx / dx

  bool active() const { return method != "none"; }
  // the css force is the divergence of a stress: it needs no curvature
  bool needs_curvature() const { return active() && force != "css"; }
  // the balanced force takes the pressure operator's sum in place of a delta
  bool needs_delta() const { return active() && force != "balanced"; }
  // the balanced force: its reference pressure is the equation of state's background pressure
  bool balanced() const { return active() && force == "balanced"; }
  bool needs_correction_matrix() const {
    return normals == "color_gradient_corrected" || curvature == "sirotkin";
  }
  bool needs_surface_set() const { return detection != "none"; }
  // the detection computes the cover vector b_i (the cover-vector normals are -b_i)
  bool computes_cover_vector() const {
    return detection == "cover_vector" ||
           (detection == "combined" && combined_with == "cover_vector");
  }
};

struct Scene {
  std::string file; // the scene file as given on the command line
  std::string text; // the file's contents, with the --set overrides listed after it
  std::vector<std::string> overrides;
  std::map<std::string, std::string> locations; // key -> file:line:column or --set key=value
  // Where a key was written, or the file when it was left at its default.
  std::string where(const std::string& key) const {
    const auto it = locations.find(key);
    return it == locations.end() ? file : it->second;
  }

  // [case]
  std::string name;
  std::string description;
  int dimension{};
  std::string reference;

  // [geometry]
  std::string shape;
  double dx{};
  std::string lattice; // or "concentric" (rings or shells about the centre)
  // "zero", or "laplace": a disk or sphere starts at its Laplace pressure (d - 1) sigma / R
  std::string initial_pressure;
  Vec3 center{};
  double radius{};
  Vec3 size{};
  double hole_radius{};
  double corner_radius{}; // a rectangle's corners, a box's edges and corners, rounded
  double perturbation{};  // a cylinder's radius R (1 + perturbation cos(2 pi x / wavelength))
  double wavelength{};

  // [domain]
  Vec3 domain_min{}, domain_max{};

  // [fluid]
  double rho0{};
  double mu{};
  double sigma{};
  double c0{}; // after the rule when the scene gives none
  bool c0_from_rule{};
  double gamma{};
  bool negative_pressure{};   // false: the EOS floors p at 0
  double density_diffusion{}; // delta of delta-SPH (0: none)
  double u_ref{};
  double l_ref{};

  // [kernel]
  std::string kernel;
  double support_over_dx{}; // r_c / dx
  double h{};               // smoothing length
  double support_radius{};  // r_c
  // true: the gradient is scaled to be exact for a linear field on the start lattice
  // (core/gradient_normalisation.hpp)
  bool normalise_gradient{};

  // [neighbours]
  double skin_over_dx{}; // the Verlet skin over dx (0 in a scene without time integration)
  double skin{};         // m
  // The neighbour search's radius: r_c + skin.
  double neighbour_reach() const { return support_radius + skin; }

  // [initial_velocity]
  std::string velocity;
  Vec3 velocity_value{};
  double u0{};
  double r0{};

  // [body_force]
  Vec3 gravity{};

  // [walls]
  std::string walls;             // none, tank (open top), box (closed)
  Vec3 walls_min{}, walls_max{}; // the inner faces of the walls
  int wall_layers{};
  double contact_angle{}; // degrees through the liquid; 0 without surface tension at walls
  bool has_walls() const { return walls != "none"; }
  // Half the initial body's extent along d, from its centre (a perturbed cylinder bulges out to
  // R (1 + perturbation)).
  double half_extent(int d) const {
    if (shape == "disk" || shape == "sphere")
      return radius;
    return 0.5 * size[d] * (shape == "cylinder" && d > 0 ? 1.0 + perturbation : 1.0);
  }

  // [run]
  bool integrate{};
  double t_end{};
  double output_interval{};
  double diagnostics_interval{};
  double checkpoint_interval{};
  double dt{}; // 0: adaptive
  double cfl{};
  long max_steps{};           // 0: no limit
  long max_particles{};       // 0: fitted to the memory (core/budget.hpp)
  double max_density_ratio{}; // stop when rho / rho0 leaves [1 / r, r]
  bool energy_check{};        // stop when the kinetic energy exceeds the energy budget
  bool stage_timing{};        // fence and time every stage

  // [shifting]
  std::string shifting; // or "fickian"
  double shifting_max_over_dx{};
  double shifting_coefficient{}; // A of D = A h |v| dt

  // [viscosity]
  std::string viscosity_integration; // or "implicit" (backward Euler, CG)
  std::string viscosity_form;        // "laplacian" (eq. 2) or "central" (Monaghan)
  double artificial_viscosity{};     // Monaghan's alpha, 0: none
  double viscosity_tolerance{};      // CG's relative residual
  long viscosity_max_iterations{};
  bool implicit_viscosity() const { return viscosity_integration == "implicit"; }
  bool central_viscosity() const { return viscosity_form == "central"; }

  // [output]
  bool snapshots{};

  // [surface_tension], [detection], [normals]
  SurfaceTension surface_tension;
};

} // namespace tensio
