// Scene files: defaults, the lattice of methods.md, and every class of bad input rejected with
// the file, line and key in the message.
#include "core/energy_budget.hpp"

#include "core/plan.hpp"
#include "kernels/constants.hpp"
#include "kernels/smoothing_kernels.hpp"
#include "references/laplace.hpp"
#include "references/rayleigh_plateau.hpp"
#include "scene/initial_state.hpp"
#include "scene/methods_table.hpp"
#include "scene/resolved.hpp"
#include "scene/schema.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace {

using namespace tensio;
using tensio::test::errors_of;
using tensio::test::expect_refused;
using tensio::test::scene_from_text;
using tensio::test::write_scene;

const std::string disk = "[geometry]\nshape = \"disk\"\nradius = 1.7e-3\ndx = 1.0e-4\n"
                         "[run]\nt_end = 0.01\n";

TEST(EnergyBudget, SurfaceEnergyOfTheShapeAndGravityAcrossTheDomain) {
  const Scene drop = scene_from_text(
      "budget_disk", disk + "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"A\"\n");
  EXPECT_NEAR(shape_measure(drop).surface, 2.0 * pi * 1.7e-3, 1e-15);
  EXPECT_NEAR(releasable_energy(drop, 1.0), 0.0, 1e-18); // a disk is already minimal
  const Scene square = scene_from_text(
      "budget_square", "[geometry]\nshape = \"rectangle\"\nsize = [5e-3, 5e-3]\ndx = 1e-4\n"
                       "[fluid]\nsigma = 0.072\n[body_force]\ngravity = [0.0, -9.81]\n"
                       "[domain]\nmin = [-0.01, -0.02]\nmax = [0.01, 0.02]\n[run]\nt_end = 0.1\n"
                       "[surface_tension]\nmethod = \"A\"\n");
  const double surface = 0.072 * (4.0 * 5e-3 - 2.0 * std::sqrt(pi * 25e-6));
  EXPECT_NEAR(releasable_energy(square, 2.0), surface + 2.0 * 9.81 * 0.04, 1e-12);
  EXPECT_NEAR(kinetic_energy_limit(square, 4.0, 2.0, 0.5),
              2.0 * (0.5 + surface + 2.0 * 9.81 * 0.04) + 0.5 * 2.0 * 0.16, 1e-12);
}

TEST(Scene, DefaultsAndDerivedLengths) {
  const Scene s = scene_from_text("defaults", disk);
  EXPECT_EQ(s.name, "defaults");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.kernel, "spiky3");
  EXPECT_DOUBLE_EQ(s.support_radius, 3.0e-4);
  EXPECT_DOUBLE_EQ(s.h, 1.0e-4); // spiky3: r_c = 3 h
  EXPECT_DOUBLE_EQ(s.rho0, 1000.0);
  EXPECT_DOUBLE_EQ(s.output_interval, 0.01 / 20);
  EXPECT_DOUBLE_EQ(s.domain_min[0], -10 * 1.7e-3);
  EXPECT_DOUBLE_EQ(s.domain_max[1], 10 * 1.7e-3);
  const Scene cubic = scene_from_text("cubic", disk + "[kernel]\nname = \"cubic_spline\"\n");
  EXPECT_DOUBLE_EQ(cubic.h, 1.5e-4); // cubic spline: r_c = 2 h
  const Scene by_h = scene_from_text("by_h", disk + "[kernel]\nh_over_dx = 1.3\n");
  EXPECT_DOUBLE_EQ(by_h.h, 1.3e-4);
  EXPECT_DOUBLE_EQ(by_h.support_radius, 3.0 * 1.3e-4);
}

// methods.md: the cell-centred lattice gives 912 particles for the oscillating drop, 2500 for
// the square drop and 872 for the 5 mm disk.
// The schema is where a default is documented (tensio keys, cases/README.md): every numeric
// default it states is the value the reader fills in, as the resolved scene shows it.
TEST(Scene, SchemaDefaultsAreWhatTheReaderFillsIn) {
  const std::string text = disk;
  const ResolvedKeys resolved = state_keys(scene_from_text("defaults", text));
  int compared = 0;
  for (const KeySpec& k : scene_keys()) {
    if (text.find(k.path.substr(k.path.find('.') + 1) + " =") != std::string::npos)
      continue; // given by the scene
    char* end = nullptr;
    const double documented = std::strtod(k.default_text.c_str(), &end);
    if (end == k.default_text.c_str() || *end != '\0')
      continue; // not a plain number ("set by the preset", "radius, or largest side", ...)
    for (const auto& [path, value] : resolved)
      if (path == k.path) {
        EXPECT_EQ(std::stod(value), documented) << k.path;
        ++compared;
      }
  }
  EXPECT_GT(compared, 20);
}

// The schema is the one place a default is written: each literal default (number, integer,
// boolean, quoted string, the zero vector) reads back as the typed value the reader fills in; a
// default that follows from other keys, or a required key, has none, and asking for one is an
// error of the program, not a value.
TEST(Scene, LiteralDefaultsComeFromTheSchema) {
  int literal = 0, computed = 0;
  for (const KeySpec& k : scene_keys()) {
    const std::string& text = k.default_text;
    char* end = nullptr;
    switch (k.type) {
    case ValueType::number: {
      const double v = std::strtod(text.c_str(), &end);
      if (end != text.c_str() && *end == '\0') {
        EXPECT_EQ(default_number(k.path), v) << k.path;
        ++literal;
      } else {
        EXPECT_THROW(default_number(k.path), std::logic_error) << k.path;
        ++computed;
      }
      break;
    }
    case ValueType::integer:
      if (text.find_first_not_of("0123456789") == std::string::npos) {
        EXPECT_EQ(default_integer(k.path), std::stol(text)) << k.path;
        ++literal;
      } else {
        EXPECT_THROW(default_integer(k.path), std::logic_error) << k.path;
        ++computed;
      }
      break;
    case ValueType::boolean:
      if (text == "true" || text == "false") {
        EXPECT_EQ(default_boolean(k.path), text == "true") << k.path;
        ++literal;
      } else {
        EXPECT_THROW(default_boolean(k.path), std::logic_error) << k.path;
        ++computed;
      }
      break;
    case ValueType::string:
      if (text.size() >= 2 && text.front() == '"') {
        EXPECT_EQ('"' + default_string(k.path) + '"', text) << k.path;
        ++literal;
      } else {
        EXPECT_THROW(default_string(k.path), std::logic_error) << k.path;
        ++computed;
      }
      break;
    case ValueType::vector:
      if (text == "zero" || text == "origin") {
        EXPECT_EQ(default_vector(k.path), (Vec3{0.0, 0.0, 0.0})) << k.path;
        ++literal;
      } else {
        EXPECT_THROW(default_vector(k.path), std::logic_error) << k.path;
        ++computed;
      }
      break;
    }
  }
  EXPECT_GT(literal, 40);
  EXPECT_GT(computed, 10);
  EXPECT_THROW(default_number("fluid.no_such_key"), std::logic_error);
  EXPECT_THROW(default_string("fluid.mu"), std::logic_error); // a number, not a string

  // the strings and booleans the reader fills in are the schema's, as the resolved scene shows
  const ResolvedKeys resolved = state_keys(scene_from_text("defaults", disk));
  int compared = 0;
  for (const auto& [path, value] : resolved) {
    const KeySpec* k = find_key(path);
    if (k == nullptr || disk.find(path.substr(path.find('.') + 1) + " =") != std::string::npos)
      continue;
    if (k->type == ValueType::boolean &&
        (k->default_text == "true" || k->default_text == "false")) {
      EXPECT_EQ(value, k->default_text) << path;
      ++compared;
    }
    if (k->type == ValueType::string && k->default_text.size() >= 2 &&
        k->default_text.front() == '"') {
      EXPECT_TRUE(value == k->default_text || value == default_string(path))
          << path << ": " << value;
      ++compared;
    }
  }
  EXPECT_GT(compared, 8);
}

TEST(Scene, LatticeParticleCounts) {
  EXPECT_EQ(make_initial_state(scene_from_text("drop", disk)).count, 912);
  EXPECT_EQ(make_initial_state(
                scene_from_text("square", "[geometry]\nshape = \"rectangle\"\nsize = "
                                          "[5.0e-3, 5.0e-3]\ndx = 1.0e-4\n[run]\nt_end = 1.0\n"))
                .count,
            2500);
  EXPECT_EQ(make_initial_state(scene_from_text("static_disk",
                                               "[geometry]\nshape = \"disk\"\nradius = 5.0e-3\ndx "
                                               "= 3.0e-4\n[run]\nintegrate = false\n"))
                .count,
            872);
  const auto ball = make_initial_state(
      scene_from_text("ball", "[case]\ndimension = 3\n[geometry]\nshape = \"sphere\"\nradius = "
                              "1.0e-3\ndx = 2.0e-4\n[run]\nt_end = 1.0\n"));
  // the lattice points (i + 1/2, j + 1/2, k + 1/2) dx inside a sphere of radius 5 dx
  int expected = 0;
  for (int i = -6; i < 6; ++i)
    for (int j = -6; j < 6; ++j)
      for (int k = -6; k < 6; ++k)
        expected += (i + 0.5) * (i + 0.5) + (j + 0.5) * (j + 0.5) + (k + 0.5) * (k + 0.5) < 25.0;
  EXPECT_EQ(ball.count, expected);
  // a rectangle an odd number of dx across fills its cells: 5 x 4 of them, at its lower corner
  // + (i + 1/2) dx, where a lattice of walls at that corner continues it
  const auto slab = make_initial_state(
      scene_from_text("slab", "[geometry]\nshape = \"rectangle\"\nsize = [5.0e-4, 4.0e-4]\n"
                              "center = [0.0, 2.0e-4]\ndx = 1.0e-4\n[run]\nt_end = 1.0\n"));
  ASSERT_EQ(slab.count, 20);
  for (int i = 0; i < slab.count; ++i)
    for (int d = 0; d < 2; ++d) {
      const double corner = d == 0 ? -2.5e-4 : 0.0;
      const double cells = (slab.x[static_cast<std::size_t>(2 * i + d)] - corner) / 1.0e-4 - 0.5;
      EXPECT_NEAR(cells, std::round(cells), 1e-9) << i << " " << d;
    }
}

// A cylinder along x with a perturbed radius and hemispherical ends: the lattice points
// (i + 1/2) dx with y^2 + z^2 < (R (1 + eps cos(k x)))^2, R = 3 dx, eps = 0.2, 4 wavelengths of
// 6 dx, and within R of the ends' centres beyond them.
TEST(Scene, PerturbedCylinder) {
  const std::string column =
      "[case]\ndimension = 3\nreference = \"rayleigh_plateau\"\n"
      "[geometry]\nshape = \"cylinder\"\nsize = [2.4e-3, 6e-4, 6e-4]\n"
      "perturbation = 0.2\nwavelength = 6e-4\ndx = 1e-4\n"
      "[fluid]\nsigma = 0.07\n[surface_tension]\nmethod = \"A\"\n[run]\nt_end = 1.0\n";
  const auto state = make_initial_state(scene_from_text("column", column));
  int expected = 0;
  for (int i = -12; i < 12; ++i)
    for (int j = -4; j < 4; ++j)
      for (int k = -4; k < 4; ++k) {
        const double r = 3.0 * (1.0 + 0.2 * std::cos(2.0 * tensio::pi * (i + 0.5) / 6.0));
        const double cap = std::fabs(i + 0.5) - 9.0,
                     r2 = (j + 0.5) * (j + 0.5) + (k + 0.5) * (k + 0.5);
        expected += cap > 0.0 ? cap * cap + r2 < 9.0 : r2 < r * r;
      }
  EXPECT_EQ(state.count, expected);
  const std::string oval = errors_of("oval", "[case]\ndimension = 3\n[geometry]\nshape = "
                                             "\"cylinder\"\nsize = [2e-3, 6e-4, 5e-4]\n"
                                             "dx = 1e-4\n[run]\nt_end = 1.0\n");
  EXPECT_NE(oval.find("oval.toml:5:1: geometry.size and geometry.shape: a cylinder's size is "
                      "[length, diameter, diameter]"),
            std::string::npos)
      << oval;
  const std::string bare = errors_of("bare", disk, {"geometry.wavelength=1e-3"});
  EXPECT_NE(bare.find("geometry.wavelength and geometry.shape: a perturbation needs a cylinder"),
            std::string::npos)
      << bare;
}

// Rayleigh's dispersion relation: the fastest growth, omega sqrt(rho R^3 / sigma) = 0.3433 at
// kR = 0.697 (Rayleigh 1878; Eggers & Villermaux 2008, fig. 6), and none for kR >= 1.
TEST(Scene, RayleighPlateauGrowthRate) {
  const auto scene_at = [](double wavelength) {
    return scene_from_text("rp",
                           "[case]\ndimension = 3\nreference = \"rayleigh_plateau\"\n"
                           "[geometry]\nshape = \"cylinder\"\nsize = [2e-2, 1e-3, 1e-3]\n"
                           "perturbation = 0.1\ndx = 1e-4\n[fluid]\nsigma = 0.072\n"
                           "[surface_tension]\nmethod = \"A\"\n[run]\nt_end = 1.0\n",
                           {"geometry.wavelength=" + std::to_string(wavelength)});
  };
  const double tau = std::sqrt(1000.0 * std::pow(5e-4, 3) / 0.072);
  const Scene fastest = scene_at(2.0 * tensio::pi * 5e-4 / 0.697);
  EXPECT_NEAR(RayleighPlateau(fastest).growth_rate_theory() * tau, 0.3433, 5e-4);
  const Scene stable = scene_at(2.0 * tensio::pi * 5e-4 / 1.1);
  EXPECT_EQ(RayleighPlateau(stable).growth_rate_theory(), 0.0);
}

// The laplace reference's reach: the farthest particle from the centre over R, near 1 for the
// lattice disk, and the distance of a particle thrown out once there is one.
TEST(Scene, LaplaceReachFindsAThrownParticle) {
  const Scene s = scene_from_text("reach", disk);
  const auto state = make_initial_state(s);
  HostFields fields(3);
  fields[0].name = "x";
  fields[0].components = 2;
  fields[0].real = state.x;
  fields[1].name = "p";
  fields[1].real.assign(state.count, 0.0);
  fields[2].name = "surface";
  fields[2].integral = true;
  fields[2].integer.assign(state.count, 0);
  const Laplace laplace(s);
  Observation o;
  const double reach = laplace.values(o, {}, &fields).at(2);
  EXPECT_LT(reach, 1.0);
  EXPECT_GT(reach, 1.0 - s.dx / s.radius);
  fields[0].real.insert(fields[0].real.end(), {0.0, -3.0 * s.radius});
  fields[1].real.push_back(0.0);
  fields[2].integer.push_back(0);
  EXPECT_DOUBLE_EQ(laplace.values(o, {}, &fields).at(2), 3.0);
}

TEST(Scene, OscillatingDropVelocityField) {
  const Scene s = scene_from_text(
      "oscillating",
      disk + "[initial_velocity]\ntype = \"oscillating_drop\"\nu0 = 2.0\nr0 = 0.05\n");
  const auto state = make_initial_state(s);
  // eqs. 22-23 at a particle, from its position
  for (int i = 0; i < state.count; i += 97) {
    const double x = state.x[2 * i], y = state.x[2 * i + 1], r = std::hypot(x, y);
    const double e = std::exp(-r / 0.05);
    EXPECT_NEAR(state.v[2 * i], 2.0 * (x / 0.05) * (1.0 - y * y / (0.05 * r)) * e, 1e-15);
    EXPECT_NEAR(state.v[2 * i + 1], -2.0 * (y / 0.05) * (1.0 - x * x / (0.05 * r)) * e, 1e-15);
  }
}

// In 3D the field is the l = 2 mode's potential flow, the axisymmetric strain about x:
// u0 / r0 exp(-r / r0) (x, -y / 2, -z / 2), which carries no net momentum and whose strain is
// traceless (its divergence is that of the exp factor only, O(R / r0) of the rate); on the
// lattice, symmetric about the centre, the momenta cancel.
TEST(Scene, OscillatingSphereVelocityFieldIsTheAxisymmetricStrain) {
  const Scene s = scene_from_text(
      "oscillating_sphere",
      "[case]\ndimension = 3\n[geometry]\nshape = \"sphere\"\nradius = 1.7e-3\ndx = 2.0e-4\n"
      "[run]\nt_end = 0.01\n[initial_velocity]\n"
      "type = \"oscillating_drop\"\nu0 = 0.45\nr0 = 0.05\n");
  const auto state = make_initial_state(s);
  ASSERT_GT(state.count, 1000);
  double momentum[3] = {0.0, 0.0, 0.0}, speed = 0.0;
  for (int i = 0; i < state.count; ++i) {
    const double* x = &state.x[3 * i];
    const double* v = &state.v[3 * i];
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double rate = 0.45 / 0.05 * std::exp(-r / 0.05);
    EXPECT_NEAR(v[0], rate * x[0], 1e-15);
    EXPECT_NEAR(v[1], -0.5 * rate * x[1], 1e-15);
    EXPECT_NEAR(v[2], -0.5 * rate * x[2], 1e-15);
    for (int d = 0; d < 3; ++d)
      momentum[d] += v[d];
    speed += std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  for (int d = 0; d < 3; ++d)
    EXPECT_LT(std::fabs(momentum[d]), 1e-12 * speed) << d;
}

TEST(Scene, UnknownKeyNamesFileLineAndSuggestion) {
  const std::string m = errors_of("unknown", disk + "[fluid]\nrho0 = 1000.0\nmuu = 0.001\n");
  EXPECT_NE(m.find("unknown.toml:9:1: unknown key 'fluid.muu' (did you mean 'fluid.mu'?)"),
            std::string::npos)
      << m;
  const std::string section = errors_of("section", disk + "[fluids]\nmu = 0.001\n");
  EXPECT_NE(section.find("section.toml:8:1: unknown key 'fluids.mu'"), std::string::npos)
      << section;
}

TEST(Scene, WrongTypesAreNamed) {
  const std::string m =
      errors_of("types", disk + "[fluid]\nmu = \"water\"\n[case]\ndimension = 2.5\n");
  EXPECT_NE(m.find("types.toml:8:1: fluid.mu: expected number (Pa s), got a string"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("types.toml:10:1: case.dimension: expected integer, got a number"),
            std::string::npos)
      << m;
  const std::string v = errors_of("vector", disk + "[body_force]\ngravity = [0.0, -9.81, 0.0]\n");
  EXPECT_NE(v.find("vector.toml:8:1: body_force.gravity: expected 2 components"), std::string::npos)
      << v;
}

TEST(Scene, UnphysicalValuesAreRejected) {
  const std::string dx = errors_of("dx", "[geometry]\nshape = \"disk\"\nradius = 1e-3\ndx = -1e-4\n"
                                         "[run]\nt_end = 1.0\n");
  EXPECT_NE(dx.find("dx.toml:4:1: geometry.dx: must be > 0 (m), got -0.0001"), std::string::npos)
      << dx;
  const std::string t = errors_of("t_end", disk + "[fluid]\nmu = 0.001\n", {"run.t_end=0"});
  EXPECT_NE(t.find("--set run.t_end=0: run.t_end: must be > 0 (s), got 0"), std::string::npos) << t;
  const std::string h =
      errors_of("h", disk + "[kernel]\nname = \"cubic_spline\"\nsupport_over_dx = 1.5\n");
  EXPECT_NE(h.find("h.toml:9:1: kernel.support_over_dx: gives h = 0.75 dx for cubic_spline"),
            std::string::npos)
      << h;
  const std::string mu = errors_of("mu", disk + "[fluid]\nmu = -0.001\n");
  EXPECT_NE(mu.find("mu.toml:8:1: fluid.mu: must be >= 0 (Pa s)"), std::string::npos) << mu;
}

TEST(Scene, IncompatibleChoicesNameBothKeys) {
  const std::string m =
      errors_of("both", disk + "[kernel]\nsupport_over_dx = 3.0\nh_over_dx = 1.0\n");
  EXPECT_NE(m.find("both.toml:8:1: kernel.support_over_dx and kernel.h_over_dx: give one of the "
                   "two, not both (kernel.h_over_dx at "),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("both.toml:9:1)"), std::string::npos) << m;
  EXPECT_EQ(m.find("h must be at least dx"), std::string::npos) << "no follow-on error: " << m;
  const std::string shape = errors_of("shape", "[case]\ndimension = 3\n" + disk);
  EXPECT_NE(shape.find("geometry.shape and case.dimension: a disk needs case.dimension = 2"),
            std::string::npos)
      << shape;
}

TEST(Scene, ImplicitViscosityNeedsViscosityAndNoWalls) {
  const std::string none = errors_of("inviscid", disk + "[fluid]\nmu = 0.0\n[viscosity]\n"
                                                        "integration = \"implicit\"\n");
  EXPECT_NE(none.find("inviscid.toml:10:1: viscosity.integration and fluid.mu: implicit viscosity "
                      "needs mu > 0"),
            std::string::npos)
      << none;
  const std::string unused = errors_of("unused", disk + "[viscosity]\ntolerance = 1e-9\n");
  EXPECT_NE(unused.find("unused.toml:8:1: viscosity.tolerance and viscosity.integration: has no "
                        "effect with explicit viscosity"),
            std::string::npos)
      << unused;
  const std::string loose = errors_of("loose", disk + "[viscosity]\nintegration = "
                                                      "\"implicit\"\ntolerance = 0.1\n");
  EXPECT_NE(loose.find("loose.toml:9:1: viscosity.tolerance: must be > 0 and <= 0.01, got 0.1"),
            std::string::npos)
      << loose;
}

TEST(Scene, CentralViscosityNeedsViscosityAndExplicitSteps) {
  const std::string none = errors_of("central_inviscid", disk + "[fluid]\nmu = 0.0\n[viscosity]\n"
                                                                "form = \"central\"\n");
  EXPECT_NE(none.find("central_inviscid.toml:10:1: viscosity.form and fluid.mu: has no effect "
                      "without viscosity (mu = 0)"),
            std::string::npos)
      << none;
  const std::string implicit = errors_of(
      "central_implicit", disk + "[viscosity]\nintegration = \"implicit\"\nform = \"central\"\n");
  EXPECT_NE(implicit.find("central_implicit.toml:9:1: viscosity.form and viscosity.integration: "
                          "the central form is explicit only"),
            std::string::npos)
      << implicit;
  const Scene central = scene_from_text("central", disk, {"viscosity.form=central"});
  EXPECT_TRUE(central.central_viscosity());
  EXPECT_FALSE(scene_from_text("laplacian", disk).central_viscosity());
}

TEST(Scene, SyntaxErrorHasLineAndColumn) {
  const std::string m = errors_of("syntax", disk + "[fluid\nmu = 1\n");
  EXPECT_NE(m.find("syntax.toml:7:"), std::string::npos) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST(Scene, OverridesAreCheckedLikeTheFile) {
  const Scene s = scene_from_text("set", disk, {"fluid.mu=0.01", "kernel.name=wendland_c2"});
  EXPECT_DOUBLE_EQ(s.mu, 0.01);
  EXPECT_EQ(s.kernel, "wendland_c2");
  const std::string unknown = errors_of("set_unknown", disk, {"fluid.nu=1"});
  EXPECT_NE(unknown.find("--set fluid.nu=1: unknown key 'fluid.nu' (did you mean 'fluid.mu'?)"),
            std::string::npos)
      << unknown;
  const std::string choice = errors_of("set_choice", disk, {"kernel.name=gaussian"});
  EXPECT_NE(choice.find("--set kernel.name=gaussian: kernel.name: must be one of cubic_spline, "
                        "wendland_c2, quintic_spline, spiky3, got \"gaussian\""),
            std::string::npos)
      << choice;
}

TEST(Scene, EveryDocumentedKeyIsInTheReadme) {
  std::ifstream in(std::string(TENSIO_SOURCE_DIR) + "/cases/README.md");
  std::stringstream readme;
  readme << in.rdbuf();
  EXPECT_NE(readme.str().find(keys_markdown()), std::string::npos)
      << "cases/README.md does not hold the current key table: regenerate it with `tensio keys`";
}

TEST(Plan, OnlyTheStagesTheSceneNeeds) {
  const Plan still =
      make_plan(scene_from_text("still", "[geometry]\nshape = \"disk\"\nradius = "
                                         "1e-3\ndx = 1e-4\n[run]\nintegrate = false\n"));
  EXPECT_TRUE(still.step.empty());
  EXPECT_FALSE(still.has_field("p"));
  const Plan inviscid = make_plan(scene_from_text("inviscid", disk + "[fluid]\nmu = 0.0\n"));
  for (const auto& s : inviscid.step)
    if (s.id == StageId::momentum) {
      EXPECT_EQ(s.detail, "pressure");
    }
  const Plan implicit =
      make_plan(scene_from_text("implicit", disk + "[viscosity]\nintegration = \"implicit\"\n"));
  EXPECT_TRUE(implicit.has_stage(StageId::implicit_viscosity));
  EXPECT_FALSE(inviscid.has_stage(StageId::implicit_viscosity));
  for (const auto& s : implicit.step)
    if (s.id == StageId::momentum) {
      EXPECT_EQ(s.detail, "pressure"); // the viscous term is the implicit stage's
    }
  EXPECT_EQ(implicit.step[implicit.step.size() - 2].id, StageId::implicit_viscosity)
      << "after the final kick, before the state check";
  const Plan falling =
      make_plan(scene_from_text("falling", disk + "[body_force]\ngravity = [0.0, -9.81]\n"));
  for (const auto& s : falling.step)
    if (s.id == StageId::momentum) {
      EXPECT_EQ(s.detail, "pressure, viscous, gravity");
    }
}

} // namespace

// geometry.lattice = "concentric": rings (shells) of spacing about dx whose particles' volumes
// add up to the body's exactly, with no two particles much closer than dx.
TEST(Scene, ConcentricLatticeFitsTheBody) {
  const auto closest = [](const InitialState& s) {
    double d2 = 1e300;
    const int dim = s.dimension;
    for (int i = 0; i < s.count; ++i)
      for (int j = i + 1; j < s.count; ++j) {
        double r2 = 0.0;
        for (int d = 0; d < dim; ++d)
          r2 += std::pow(s.x[dim * i + d] - s.x[dim * j + d], 2);
        d2 = std::min(d2, r2);
      }
    return std::sqrt(d2);
  };
  const auto total = [](const InitialState& s) {
    double v = 0.0;
    for (double p : s.volume)
      v += p;
    return v;
  };
  const auto drop =
      make_initial_state(scene_from_text("rings", disk, {"geometry.lattice=concentric"}));
  const double R = 1.7e-3, dx = 1e-4;
  EXPECT_NEAR(total(drop), pi * R * R, 1e-12 * pi * R * R);
  EXPECT_NEAR(drop.count, pi * R * R / (dx * dx), 0.01 * drop.count);
  EXPECT_GT(closest(drop), 0.85 * dx);
  double farthest = 0.0;
  for (int i = 0; i < drop.count; ++i)
    farthest = std::max(farthest, std::hypot(drop.x[2 * i], drop.x[2 * i + 1]));
  EXPECT_NEAR(farthest, R - 0.5 * dx, 1e-12); // the outer ring, half a spacing inside R
  const auto annulus = make_initial_state(scene_from_text(
      "rings_hole", disk, {"geometry.lattice=concentric", "geometry.hole_radius=6e-4"}));
  EXPECT_NEAR(total(annulus), pi * (R * R - 36e-8), 1e-12 * pi * R * R);
  const auto ball = make_initial_state(scene_from_text(
      "shells", "[case]\ndimension = 3\n[geometry]\nshape = \"sphere\"\nradius = 1e-3\ndx = 1e-4\n"
                "lattice = \"concentric\"\n[run]\nt_end = 0.01\n"));
  EXPECT_NEAR(total(ball), 4.0 / 3.0 * pi * 1e-9, 1e-12 * 4.0 / 3.0 * pi * 1e-9);
  EXPECT_NEAR(ball.count, 4.0 / 3.0 * pi * 1e-9 / 1e-12, 0.02 * ball.count);
  EXPECT_GT(closest(ball), 0.6 * dx);
  const std::string box = errors_of("concentric_box", "[geometry]\nshape = \"rectangle\"\n"
                                                      "size = [1e-3, 1e-3]\ndx = 1e-4\nlattice = "
                                                      "\"concentric\"\n[run]\nt_end = 0.01\n");
  EXPECT_NE(box.find("geometry.lattice and geometry.shape: the concentric lattice fills a disk or "
                     "a sphere, not a rectangle"),
            std::string::npos)
      << box;
}

// Each preset of src/scene/methods_table.hpp names choices its keys accept, the scene reader
// gives a scene that names it exactly those ingredients, and the schema lists it among the
// methods with its description.
TEST(Scene, PresetsNameTheChoicesOfTheirKeys) {
  const auto accepts = [](const char* path, const std::string& value) {
    const auto& c = find_key(path)->choices;
    return std::find(c.begin(), c.end(), value) != c.end();
  };
  for (const Preset& p : presets) {
    SCOPED_TRACE(p.name);
    EXPECT_TRUE(accepts("surface_tension.method", p.name));
    EXPECT_NE(find_key("surface_tension.method")->doc.find(p.description), std::string::npos);
    EXPECT_TRUE(accepts("surface_tension.detection", p.detection));
    EXPECT_TRUE(accepts("surface_tension.normals", p.normals));
    // the balanced force has no delta
    EXPECT_EQ(std::string(p.delta).empty(), std::string(p.force) == "balanced");
    if (*p.delta) {
      EXPECT_TRUE(accepts("surface_tension.delta", p.delta));
    }
    EXPECT_TRUE(accepts("surface_tension.band", p.band));
    EXPECT_TRUE(accepts("surface_tension.force", p.force));
    EXPECT_EQ(std::string(p.curvature).empty(), std::string(p.force) == "css");
    if (*p.curvature) {
      EXPECT_TRUE(accepts("surface_tension.curvature", p.curvature));
    }
    const SurfaceTension t =
        scene_from_text(std::string("preset_") + p.name,
                        disk + "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"" + p.name +
                            "\"\n")
            .surface_tension;
    EXPECT_EQ(t.detection, p.detection);
    EXPECT_EQ(t.normals, p.normals);
    EXPECT_EQ(t.curvature, p.curvature);
    EXPECT_EQ(t.delta, p.delta);
    EXPECT_EQ(t.band, p.band);
    EXPECT_EQ(t.force, p.force);
    if (!t.normalise_delta) {
      EXPECT_EQ(t.coefficient, p.coefficient);
    }
  }
  EXPECT_EQ(find_key("surface_tension.detection")->default_text,
            "A, B, css, balanced: kernel_summation; C: cover_vector");
}

// geometry.corner_radius rounds a rectangle's corners and a box's edges and corners: the filled
// lattice holds the rounded body's area (volume) to its cells, every particle lies within the
// radius of the shrunk box, the Laplace reference takes the rounded body's equivalent radius, and
// the key is refused on a round body and beyond half the smallest side.
TEST(Scene, CornerRadiusRoundsTheBox) {
  const double L = 1e-3, r = 2e-4, a = L - 2.0 * r;
  const auto square = make_initial_state(
      scene_from_text("rounded_square", "[geometry]\nshape = \"rectangle\"\nsize = [1e-3, 1e-3]\n"
                                        "dx = 1e-5\ncorner_radius = 2e-4\n[run]\nt_end = 0.01\n"));
  const double area = a * a + 4.0 * r * a + pi * r * r;
  EXPECT_NEAR(square.count * 1e-10, area, 2e-3 * area);
  double worst = 0.0;
  for (int i = 0; i < square.count; ++i) {
    const double u = std::max(0.0, std::fabs(square.x[2 * i]) - 0.5 * a);
    const double v = std::max(0.0, std::fabs(square.x[2 * i + 1]) - 0.5 * a);
    worst = std::max(worst, std::hypot(u, v));
  }
  EXPECT_LT(worst, r);
  EXPECT_GT(worst, r - 1e-5); // the rounded corner is filled to its edge
  const Scene sq = scene_from_text("rounded_square_ref",
                                   "[geometry]\nshape = \"rectangle\"\nsize = [1e-3, 1e-3]\n"
                                   "dx = 1e-5\ncorner_radius = 2e-4\n[run]\nt_end = 0.01\n");
  EXPECT_NEAR(equivalent_radius(sq), std::sqrt(area / pi), 1e-15);

  const auto box = make_initial_state(scene_from_text(
      "rounded_box", "[case]\ndimension = 3\n[geometry]\nshape = \"box\"\n"
                     "size = [1e-3, 1e-3, 1e-3]\ndx = 2.5e-5\ncorner_radius = 3e-4\n[run]\n"
                     "t_end = 0.01\n"));
  const double c = L - 6e-4, R3 = 3e-4;
  const double volume =
      c * c * c + 6.0 * R3 * c * c + 3.0 * pi * R3 * R3 * c + 4.0 / 3.0 * pi * R3 * R3 * R3;
  EXPECT_NEAR(box.count * std::pow(2.5e-5, 3), volume, 5e-3 * volume);

  const std::string rect = "[geometry]\nshape = \"rectangle\"\nsize = [1e-3, 4e-4]\n"
                           "dx = 1e-5\n[run]\nt_end = 0.01\n";
  expect_refused("corner_too_big", rect, {"geometry.corner_radius=2.1e-4"},
                 "geometry.corner_radius and geometry.size: is more than half the smallest side");
  expect_refused("corner_disk", disk, {"geometry.corner_radius=1e-4"},
                 "geometry.corner_radius and geometry.shape: rounded corners need a rectangle or "
                 "a box, not a disk");
  expect_refused("corner_negative", rect, {"geometry.corner_radius=-1e-4"},
                 "geometry.corner_radius");
}

// geometry.initial_pressure = "laplace" is refused where there is no single Laplace pressure or
// no force to hold it, naming the key.
TEST(Scene, LaplaceStartNeedsARoundBodyAndASurfaceForce) {
  const std::string st = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"A\"\n";
  const std::string box = errors_of("laplace_box", "[geometry]\nshape = \"rectangle\"\n"
                                                   "size = [1e-3, 1e-3]\ndx = 1e-4\n"
                                                   "initial_pressure = \"laplace\"\n[run]\n"
                                                   "t_end = 0.01\n" +
                                                       st);
  EXPECT_NE(box.find("geometry.initial_pressure and geometry.shape: the Laplace pressure is that "
                     "of a disk or a sphere, not of a rectangle"),
            std::string::npos)
      << box;
  const std::string ring =
      errors_of("laplace_ring", disk + st,
                {"geometry.initial_pressure=laplace", "geometry.hole_radius=5e-4"});
  EXPECT_NE(ring.find("geometry.initial_pressure and geometry.hole_radius"), std::string::npos)
      << ring;
  const std::string bare = errors_of("laplace_bare", disk, {"geometry.initial_pressure=laplace"});
  EXPECT_NE(bare.find("geometry.initial_pressure and surface_tension.method"), std::string::npos)
      << bare;
  EXPECT_EQ(scene_from_text("laplace_drop", disk + st, {"geometry.initial_pressure=laplace"})
                .initial_pressure,
            "laplace");
}

// The surface fit runs through the surface set, gives the interface's curvature already, and
// serves the balanced force's surface average only: it is refused without a surface set, beside
// curvature_at = "interface" and with another force or average, each pair of keys named; the
// plan's curvature stage reads the surface flags.
TEST(Scene, SurfaceFitNeedsASurfaceSetAndIsAtTheInterface) {
  const std::string fit = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"custom\"\n"
                          "normals = \"color_gradient_corrected\"\ncurvature = \"surface_fit\"\n"
                          "band = \"transition\"\n";
  const std::string custom = fit + "force = \"balanced\"\nbalanced_curvature = \"surface\"\n";
  const std::string none =
      errors_of("fit_no_surface", disk + custom,
                {"surface_tension.detection=none", "surface_tension.band=filter"});
  EXPECT_NE(none.find("surface_tension.curvature and surface_tension.detection"), std::string::npos)
      << none;
  const std::string twice =
      errors_of("fit_at_interface", disk + custom, {"surface_tension.curvature_at=interface"});
  EXPECT_NE(twice.find("surface_tension.curvature_at and surface_tension.curvature"),
            std::string::npos)
      << twice;
  const std::string band =
      errors_of("fit_band", disk + custom, {"surface_tension.balanced_curvature=band"});
  EXPECT_NE(band.find("surface_tension.curvature and surface_tension.balanced_curvature"),
            std::string::npos)
      << band;
  const std::string other = errors_of("fit_csf", disk + fit + "delta = \"gradient\"\n");
  EXPECT_NE(other.find("surface_tension.curvature and surface_tension.force"), std::string::npos)
      << other;
  const Scene s = scene_from_text("fit", disk + custom);
  EXPECT_EQ(s.surface_tension.curvature, "surface_fit");
  const Plan plan = make_plan(s);
  bool reads_surface = false;
  for (const Stage& stage : plan.step)
    if (stage.id == StageId::curvature)
      for (const std::string& r : stage.reads)
        reads_surface = reads_surface || r == "surface";
  EXPECT_TRUE(reads_surface);
}

// The interface curvature is measured from the surface set: without one, the key is named.
TEST(Scene, CurvatureAtTheInterfaceNeedsASurfaceSet) {
  const std::string custom = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"custom\"\n"
                             "normals = \"color_gradient\"\ncurvature = \"morris\"\n"
                             "delta = \"gradient\"\nband = \"filter\"\n";
  const std::string e =
      errors_of("interface_no_surface", disk + custom,
                {"surface_tension.detection=none", "surface_tension.curvature_at=interface"});
  EXPECT_NE(e.find("surface_tension.curvature_at and surface_tension.detection"), std::string::npos)
      << e;
  const Scene s = scene_from_text("interface", disk + custom,
                                  {"surface_tension.curvature_at=interface",
                                   "surface_tension.curvature=sirotkin_band",
                                   "kernel.normalise_gradient=true"});
  EXPECT_EQ(s.surface_tension.curvature_at, "interface");
  EXPECT_TRUE(s.normalise_gradient);
  const std::string keys = to_text(state_keys(s));
  EXPECT_NE(keys.find("surface_tension.curvature_at = interface"), std::string::npos) << keys;
  EXPECT_NE(keys.find("kernel.normalise_gradient = true"), std::string::npos) << keys;
}

// method = "css": the surface stress needs no curvature, so the plan has no curvature stage or
// field; its lambda is normalised; a curvature, a force or an artificial stress where it has no
// effect is refused, naming the key.
TEST(Scene, SurfaceStressRunsNoCurvatureStage) {
  const std::string st = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"css\"\n";
  const Scene css = scene_from_text("css", disk + st);
  EXPECT_EQ(css.surface_tension.force, "css");
  EXPECT_TRUE(css.surface_tension.normalise_delta);
  EXPECT_EQ(css.surface_tension.band, "surface");
  const Plan plan = make_plan(css);
  EXPECT_FALSE(plan.has_stage(StageId::curvature));
  EXPECT_FALSE(plan.has_field("curvature"));
  EXPECT_TRUE(plan.has_stage(StageId::surface_force));
  EXPECT_NE(plan.describe().find("CSS: "), std::string::npos) << plan.describe();
  EXPECT_TRUE(make_plan(scene_from_text("csf", disk + st, {"surface_tension.method=A"}))
                  .has_stage(StageId::curvature));

  expect_refused("css_curvature", disk + st, {"surface_tension.curvature=morris"},
                 "surface_tension.curvature and surface_tension.method");
  expect_refused("a_force", disk + st, {"surface_tension.method=A", "surface_tension.force=css"},
                 "surface_tension.force and surface_tension.method");
  expect_refused("css_narrow", disk + st, {"kernel.support_over_dx=1"},
                 "surface_tension.artificial_stress and kernel.support_over_dx");
  const std::string custom = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"custom\"\n"
                             "normals = \"color_gradient\"\ndelta = \"gradient\"\n"
                             "band = \"transition\"\n";
  const Scene custom_css =
      scene_from_text("custom_css", disk + custom,
                      {"surface_tension.force=css", "surface_tension.artificial_stress=0.2"});
  EXPECT_EQ(custom_css.surface_tension.artificial_stress, 0.2);
  EXPECT_TRUE(custom_css.surface_tension.normalise_delta);
  expect_refused("custom_css_curvature", disk + custom,
                 {"surface_tension.force=css", "surface_tension.curvature=morris"},
                 "surface_tension.curvature and surface_tension.force");
  expect_refused("custom_css_at", disk + custom,
                 {"surface_tension.force=css", "surface_tension.curvature_at=interface"},
                 "surface_tension.curvature_at and surface_tension.force");
  expect_refused("custom_csf", disk + custom, {},
                 "surface_tension.curvature and surface_tension.method");
  expect_refused("csf_stress", disk + custom,
                 {"surface_tension.curvature=morris", "surface_tension.artificial_stress=0.2"},
                 "surface_tension.artificial_stress and surface_tension.force");
}

TEST(Scene, NormalisedDeltaRefusesAGivenCoefficient) {
  const std::string st = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"A\"\n";
  const std::string both =
      errors_of("normalised_both", disk + st,
                {"surface_tension.normalise_delta=true", "surface_tension.coefficient=3"});
  EXPECT_NE(both.find("surface_tension.coefficient and surface_tension.normalise_delta"),
            std::string::npos)
      << both;
  const Scene s =
      scene_from_text("normalised", disk + st, {"surface_tension.normalise_delta=true"});
  EXPECT_TRUE(s.surface_tension.normalise_delta);
  const std::string keys = to_text(state_keys(s));
  EXPECT_NE(keys.find("surface_tension.coefficient = computed"), std::string::npos) << keys;
}
