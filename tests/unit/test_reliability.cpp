// Inputs that must neither hang, exhaust memory nor act at random: integers no double holds,
// a folder as the scene, unsafe case names, scenes over their budget, intervals that would not
// advance, and restarts of a changed scene.
#include "app/output_schedule.hpp"
#include "app/prepare.hpp"
#include "core/budget.hpp"
#include "core/metrics.hpp"
#include "scene/initial_state.hpp"
#include "scene/resolved.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

namespace {

using namespace tensio;
using tensio::test::errors_of;
using tensio::test::scene_from_text;
using tensio::test::write_scene;

const std::string disk = "[geometry]\nshape = \"disk\"\nradius = 1.7e-3\ndx = 1.0e-4\n"
                         "[run]\nt_end = 0.01\n";
const Memory eight_gb{8e9, "host"};

// prepare() as `check` calls it; the scene error's text, or "" when it is accepted.
std::string check_errors(const std::string& name, const std::string& text,
                         const std::vector<std::string>& overrides = {}) {
  try {
    prepare(write_scene(name, text), overrides, eight_gb, Lattice::count);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Reliability, IntegersThatNoDoubleHoldsAreAnErrorEveryTime) {
  std::set<std::string> outcomes;
  for (int call = 0; call < 30; ++call)
    outcomes.insert(errors_of("rho_min", disk + "[fluid]\nrho0 = -9223372036854775807\n"));
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_NE(outcomes.begin()->find("rho_min.toml:8:1: fluid.rho0: the integer "
                                   "-9223372036854775807 has no exact double value"),
            std::string::npos)
      << *outcomes.begin();
  const std::string odd = errors_of("rho_odd", disk + "[fluid]\nrho0 = 9007199254740993\n");
  EXPECT_NE(odd.find("fluid.rho0: the integer 9007199254740993 has no exact double value"),
            std::string::npos)
      << odd;
  const std::string centre = errors_of("centre", disk + "[domain]\nmin = [9007199254740993, 0]\n",
                                       {"domain.max=[1.0, 1.0]"});
  EXPECT_NE(centre.find("domain.min: the integer 9007199254740993 in the array has no exact double "
                        "value"),
            std::string::npos)
      << centre;
  // an integer that a double holds exactly is its value
  EXPECT_DOUBLE_EQ(scene_from_text("rho_exact", disk + "[fluid]\nrho0 = 9007199254740992\n").rho0,
                   9007199254740992.0);
  EXPECT_DOUBLE_EQ(scene_from_text("rho_int", disk + "[fluid]\nrho0 = 998\n").rho0, 998.0);
}

TEST(Reliability, AFolderIsNotASceneFile) {
  const auto folder = std::filesystem::temp_directory_path() / "tensio_tests_folder.toml";
  std::filesystem::create_directories(folder);
  try {
    load_scene(folder.string());
    ADD_FAILURE() << "a folder was read as a scene";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not a scene file"), std::string::npos)
        << e.what();
  }
  const std::string shape = errors_of("no_shape", "[geometry]\ndx = 1e-4\n[run]\nt_end = 1.0\n");
  EXPECT_NE(shape.find("geometry.shape: is required (disk, rectangle, sphere, box, cylinder)"),
            std::string::npos)
      << shape;
}

TEST(Reliability, ACaseNameIsOnePathComponent) {
  for (const char* name : {"../../evil/x", "/abs", "..", "a b", ""}) {
    const std::string m =
        errors_of("name", disk + "[case]\nname = \"" + std::string(name) + "\"\n");
    EXPECT_NE(m.find("name.toml:8:1: case.name: must be one path component"), std::string::npos)
        << m;
  }
  EXPECT_EQ(scene_from_text("odd name (copy)", disk).name, "odd_name__copy_");
  EXPECT_EQ(scene_from_text("drop-1.5", disk).name, "drop-1.5");
}

TEST(Reliability, TheBudgetEstimatesTheLatticeWithoutMakingIt) {
  const std::string shapes[] = {
      disk, disk + "[fluid]\nmu = 0.001\n",
      "[case]\ndimension = 3\n[geometry]\nshape = \"sphere\"\nradius = 1.2e-3\ndx = 1e-4\n"
      "[run]\nt_end = 0.01\n",
      "[case]\ndimension = 3\n[geometry]\nshape = \"box\"\nsize = [1e-3, 2e-3, 1.5e-3]\n"
      "dx = 1e-4\n[run]\nt_end = 0.01\n",
      "[case]\ndimension = 3\n[geometry]\nshape = \"cylinder\"\nsize = [6e-3, 1.2e-3, 1.2e-3]\n"
      "dx = 1e-4\nperturbation = 0.1\nwavelength = 3e-3\n[run]\nt_end = 0.01\n"};
  int k = 0;
  for (const auto& text : shapes) {
    const Scene s = scene_from_text("shape" + std::to_string(k), text,
                                    k == 1 ? std::vector<std::string>{"geometry.hole_radius=6e-4"}
                                           : std::vector<std::string>{});
    ++k;
    const Budget b = estimate_budget(s, make_plan(s), eight_gb);
    const InitialState initial = make_initial_state(s);
    // round bodies from their volume: the staircase of the lattice takes up to 4 % at R / dx = 6
    // (the cylinder here); boxes exactly
    EXPECT_NEAR(b.particles, initial.count, 0.05 * initial.count) << text;
    if (s.shape == "box") {
      EXPECT_EQ(b.particles, initial.count);
    }
    EXPECT_EQ(count_lattice(s).count, initial.count);
    EXPECT_DOUBLE_EQ(count_lattice(s).max_speed, initial.max_speed);
  }
  const std::string tank = "[geometry]\nshape = \"rectangle\"\nsize = [1e-2, 5e-3]\n"
                           "center = [5e-3, 2.5e-3]\ndx = 2.5e-4\n[walls]\ntype = \"tank\"\n"
                           "min = [0.0, 0.0]\nmax = [2e-2, 1e-2]\n[run]\nt_end = 0.01\n";
  for (const char* type : {"tank", "box"}) {
    const Scene s =
        scene_from_text(std::string("walls_") + type, tank, {std::string("walls.type=") + type});
    EXPECT_EQ(estimate_budget(s, make_plan(s), eight_gb).wall_particles,
              make_initial_state(s).wall_count)
        << type;
  }
}

TEST(Reliability, ScenesOverTheirBudgetAreRefusedAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  // a disk of radius 1000 m at dx = 0.1 mm: 3e14 particles, refused before any allocation
  const std::string huge = check_errors("huge", disk, {"geometry.radius=1000.0"});
  EXPECT_NE(huge.find("geometry.dx: the scene would hold about 3.14e+14 particles"),
            std::string::npos)
      << huge;
  EXPECT_NE(huge.find("over run.max_particles, whose default"), std::string::npos) << huge;
  // a domain of +-1e9 m: too many grid cells (of r_c + the default skin, 3.15 dx), named at the
  // domain's key
  const std::string domain =
      check_errors("domain", disk + "[domain]\nmin = [-1e9, -1e9]\nmax = [1e9, 1e9]\n");
  EXPECT_NE(domain.find("domain.toml:8:1: domain.min: the domain holds 4.03e+25 cells"),
            std::string::npos)
      << domain;
  // walls of a million layers are out of the schema's range; a vast box of walls is over budget
  const std::string layers =
      errors_of("layers", disk + "[walls]\ntype = \"box\"\nmin = [-2e-3, -2e-3]\n"
                                 "max = [2e-3, 2e-3]\nlayers = 1000000000\n");
  EXPECT_NE(layers.find("walls.layers: must be >= 1 and <= 100"), std::string::npos) << layers;
  const std::string walls =
      check_errors("walls", disk + "[walls]\ntype = \"box\"\nmin = [-200.0, -200.0]\n"
                                   "max = [200.0, 200.0]\n");
  EXPECT_NE(walls.find("walls.max: the scene would hold about"), std::string::npos) << walls;
  // a thin shell of a vast sphere: few particles, but a lattice box of 8e12 points to visit
  const std::string shell =
      check_errors("shell", "[case]\ndimension = 3\n[geometry]\nshape = \"sphere\"\nradius = 1.0\n"
                            "hole_radius = 0.9999999\ndx = 1e-4\n[run]\nt_end = 0.01\n");
  EXPECT_NE(shell.find("shell.toml:6:1: geometry.hole_radius: filling the body visits 8e+12 "
                       "points of the lattice"),
            std::string::npos)
      << shell;
  // an explicit limit names where it is set
  const std::string limit = check_errors("limit", disk, {"run.max_particles=100"});
  EXPECT_NE(limit.find("over run.max_particles = 100 (at --set run.max_particles=100)"),
            std::string::npos)
      << limit;
  EXPECT_EQ(check_errors("within", disk, {"run.max_particles=1000", "fluid.c0=1.0"}), "");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(Reliability, IntervalsThatCouldNotAdvanceAreRefused) {
  for (const char* key : {"output_interval", "checkpoint_interval", "diagnostics_interval"}) {
    const std::string m = errors_of("tiny", disk, {std::string("run.") + key + "=1e-300"});
    EXPECT_NE(m.find(std::string("run.") + key + ": asks for 1e+298 outputs over run.t_end"),
              std::string::npos)
        << m;
  }
  // the smallest accepted intervals, as far as rows x checkpoints <= 1e9 allows together
  const Scene s = scene_from_text("smallest", disk,
                                  {"run.output_interval=1e-7", "run.checkpoint_interval=1e-7",
                                   "run.diagnostics_interval=1e-6"});
  EXPECT_DOUBLE_EQ(s.output_interval, 1e-7);
  const std::string series =
      errors_of("series", disk, {"run.checkpoint_interval=1e-7", "run.diagnostics_interval=1e-9"});
  EXPECT_NE(
      series.find("--set run.checkpoint_interval=1e-7: run.checkpoint_interval: with 10000000 "
                  "diagnostics rows and 100000 checkpoints"),
      std::string::npos)
      << series;
  const std::string support = errors_of("support", disk, {"kernel.support_over_dx=1e20"});
  EXPECT_NE(support.find("kernel.support_over_dx: must be > 0 and <= 20"), std::string::npos)
      << support;
  const std::string h = errors_of("h_wide", disk, {"kernel.h_over_dx=50"});
  EXPECT_NE(h.find("kernel.h_over_dx: gives r_c = 150 dx for spiky3: at most 20 dx"),
            std::string::npos)
      << h;
}

TEST(Reliability, TheOutputScheduleAlwaysMovesPastTheStep) {
  OutputSchedule every(0.0, 1e-3);
  EXPECT_TRUE(every.due(0.0));
  EXPECT_DOUBLE_EQ(every.next(), 1e-3);
  EXPECT_FALSE(every.due(0.5e-3));
  EXPECT_TRUE(every.due(2.5e-3)); // several intervals in one step: one output
  EXPECT_DOUBLE_EQ(every.next(), 3e-3);
  // an interval below t's rounding: due once at t, then not again until t moves
  OutputSchedule tiny(0.0, 1e-300);
  EXPECT_TRUE(tiny.due(1e-5));
  EXPECT_GT(tiny.next(), 1e-5);
  EXPECT_FALSE(tiny.due(1e-5));
  EXPECT_TRUE(tiny.due(std::nextafter(1e-5, 1.0)));
  OutputSchedule huge(1e300, 1e300);
  EXPECT_FALSE(huge.due(1e10));
}

TEST(Reliability, ARestartNamesEveryKeyThatChangesTheState) {
  const Scene saved = scene_from_text("saved", disk);
  const std::string text = to_text(state_keys(saved));
  EXPECT_EQ(from_text(text), state_keys(saved));
  EXPECT_TRUE(restart_mismatches(saved, text, "c.h5").empty());
  const Scene longer =
      scene_from_text("saved", disk, {"run.t_end=0.02", "run.output_interval=1e-3"});
  EXPECT_TRUE(restart_mismatches(longer, text, "c.h5").empty());
  const Scene finer = scene_from_text("saved", disk, {"geometry.dx=2e-4", "fluid.mu=0.01"});
  const auto m = restart_mismatches(finer, text, "c.h5");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NE(m[0].find("--set geometry.dx=2e-4: geometry.dx = 0.00020000000000000001, but "
                      "0.0001 in the checkpoint c.h5"),
            std::string::npos)
      << m[0];
  EXPECT_NE(m[1].find("--set fluid.mu=0.01: fluid.mu"), std::string::npos) << m[1];
  // a preset's ingredients are compared as resolved
  const Scene a = scene_from_text("saved", disk + "[fluid]\nsigma = 0.07\n[surface_tension]\n"
                                                  "method = \"A\"\n");
  const Scene b = scene_from_text("saved", disk + "[fluid]\nsigma = 0.07\n[surface_tension]\n"
                                                  "method = \"B\"\n");
  EXPECT_EQ(restart_mismatches(b, to_text(state_keys(a)), "c.h5").size(), 4u);
  // a checkpoint written before a key existed: the key left at its default matches, set does not
  ResolvedKeys older;
  for (const auto& kv : state_keys(saved))
    if (kv.first != "kernel.normalise_gradient")
      older.push_back(kv);
  EXPECT_TRUE(restart_mismatches(saved, to_text(older), "c.h5").empty());
  const Scene normalised = scene_from_text("saved", disk, {"kernel.normalise_gradient=true"});
  const auto set = restart_mismatches(normalised, to_text(older), "c.h5");
  ASSERT_EQ(set.size(), 1u);
  EXPECT_NE(set[0].find("kernel.normalise_gradient = true, but (no value)"), std::string::npos)
      << set[0];
}

TEST(Reliability, TheDiagnosticsSeriesSurvivesACheckpointBitwise) {
  const Scene s = scene_from_text("series", disk + "[fluid]\nsigma = 0.07\n[surface_tension]\n"
                                                   "method = \"A\"\n[case]\nreference = "
                                                   "\"oscillating_drop\"\n");
  Metrics before(s);
  const HostFields particles = {HostField{"x", 2, false, {0.1, 0.2, -0.3, 0.05, 0.7, -0.1}, {}}};
  for (int k = 0; k < 5; ++k) {
    Observation o;
    o.step = 10 * k;
    o.time = 1.0 / 3.0 * k;
    o.dt = 1e-5 / 7.0;
    o.dt_limit = k % 2 ? "acoustic" : "capillary";
    o.kinetic_energy = std::exp(-0.1 * k) / 3.0;
    o.max_speed = std::sqrt(2.0 + k);
    o.lower = {-1.0 / 7.0, -2.0 / 7.0, 0.0};
    o.upper = {1.0 / 7.0, 2.0 / 7.0 + 1e-3 * std::sin(k), 0.0};
    before.observe(o, &particles);
  }
  std::vector<std::string> labels;
  const HostFields history = before.history(labels);
  Metrics after(s);
  after.resume(history, labels);
  EXPECT_EQ(after.csv_rows(), before.csv_rows());
  EXPECT_EQ(after.summary(nullptr).dump(), before.summary(nullptr).dump());
}

} // namespace
