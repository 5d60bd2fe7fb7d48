// The Verlet skin (neighbours.skin_over_dx): a run with it rebuilds the neighbour list on fewer
// steps than it takes, and after 100 steps every particle is bitwise where the same run without
// the skin (a list at every step) puts it: the rows are in the order of the ids
// (kernels/binning.hpp), so every sum over neighbours is taken in the same order although the
// skin re-sorts the particles only when it rebuilds. On an oscillating drop with method A and on
// a tank of moving water (the lists between the liquid and the walls); with shifting, between
// skins. With implicit viscosity too: the solver's dot products do not depend on the order of
// their terms (kernels/reproducible_dot.hpp). A build with SIMD neighbour loops
// (TENSIO_NATIVE, cmake/TensioHostVector.cmake) sums a row in lanes, and the skin's extra entries
// (beyond r_c, summed as zeros) move the pairs between lanes: there the positions agree to
// 1e-9 dx, the bound the performance issue set (measured: 8e-15 dx).
#include "core/host_fields.hpp"
#include "core/simulation_impl.hpp"
#include "scene/initial_state.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace tensio;

constexpr int steps = 100;

#if defined(TENSIO_SIMD_LOOPS)
constexpr double lane_tolerance = 1e-9;
#else
constexpr double lane_tolerance = 0.0;
#endif

struct Outcome {
  std::vector<double> x; // by particle id
  long list_builds = 0;
};

Outcome run_steps(const Scene& scene) {
  const InitialState initial = make_initial_state(scene);
  const Plan plan = make_plan(scene);
  double fastest = 0.0;
  for (std::size_t c = 0; c + 1 < initial.v.size(); c += 2)
    fastest = std::max(fastest, std::hypot(initial.v[c], initial.v[c + 1]));
  Simulation<2, smoothing::Spiky3> sim(scene, plan, sound_speed(scene, fastest));
  sim.load(initial);
  sim.run_setup();
  for (int s = 0; s < steps; ++s)
    sim.run_step();
  EXPECT_FALSE(sim.failure().failed) << sim.failure().reason;
  const HostFields state = sim.state_fields();
  const auto& x = find_field(state, "x")->real;
  const auto& id = find_field(state, "id")->integer;
  Outcome out;
  out.x.resize(x.size());
  for (std::size_t k = 0; k < id.size(); ++k)
    for (int d = 0; d < 2; ++d)
      out.x[static_cast<std::size_t>(id[k]) * 2 + d] = x[k * 2 + d];
  out.list_builds = sim.list_builds();
  return out;
}

double largest_difference(const Outcome& a, const Outcome& b) {
  EXPECT_EQ(a.x.size(), b.x.size());
  double largest = 0.0;
  for (std::size_t c = 0; c < std::min(a.x.size(), b.x.size()); ++c)
    largest = std::max(largest, std::abs(a.x[c] - b.x[c]));
  return largest;
}

Outcome run_with_skin(const std::string& name, const std::string& text, const std::string& skin) {
  return run_steps(test::scene_from_text(name, text, {"neighbours.skin_over_dx=" + skin}));
}

// The runs with skins 0.15 and 0.5 against the run with reference_skin, every position within
// lane_tolerance dx of it (0: bitwise).
void expect_skin_changes_nothing(const std::string& name, const std::string& text,
                                 const std::string& reference_skin = "0") {
  const double tolerance = lane_tolerance;
  const Outcome reference = run_with_skin(name, text, reference_skin);
  if (reference_skin == "0") {
    EXPECT_EQ(reference.list_builds, steps + 1);
  }
  const double dx = test::scene_from_text(name, text).dx;
  for (const char* skin : {"0.15", "0.5"}) {
    if (skin == reference_skin)
      continue;
    const Outcome skinned = run_with_skin(name, text, skin);
    EXPECT_LT(skinned.list_builds, steps / 2) << "skin " << skin;
    EXPECT_GT(skinned.list_builds, 1) << "skin " << skin << ": the particles never moved skin / 2";
    EXPECT_LE(largest_difference(skinned, reference), tolerance * dx) << "skin " << skin;
  }
}

const std::string oscillating_drop =
    "[case]\ndimension = 2\nreference = \"oscillating_drop\"\n[geometry]\nshape = \"disk\"\n"
    "radius = 1.0e-3\ndx = 1.0e-4\n[fluid]\nmu = 0.003\nsigma = 0.072\n[initial_velocity]\n"
    "type = \"oscillating_drop\"\nu0 = 2.0\nr0 = 0.05\n[surface_tension]\nmethod = \"A\"\n"
    "[run]\nt_end = 1.0\n";

TEST(VerletSkin, OscillatingDropMovesAsWithAListEveryStep) {
  expect_skin_changes_nothing("skin_drop", oscillating_drop);
}

TEST(VerletSkin, ImplicitViscosityMovesAsWithAListEveryStep) {
  expect_skin_changes_nothing("skin_implicit",
                              oscillating_drop + "[viscosity]\nintegration = \"implicit\"\n");
}

// Shifting runs after the drift, on the list of the last binning: without a skin it takes the
// listed pairs, some of which the drift moved beyond r_c, and misses those it moved within (at
// the edge of the support, where the kernel is small); with a skin it takes the pairs within r_c
// at its own positions. So the skins agree with each other (bitwise, or to lane_tolerance), and
// a list at every step stays within 1e-5 dx of them.
TEST(VerletSkin, ShiftingMovesAsWithAnySkin) {
  const std::string text = oscillating_drop + "[shifting]\nmethod = \"fickian\"\n";
  expect_skin_changes_nothing("skin_shifting", text, "0.15");
  const double dx = test::scene_from_text("skin_shifting", text).dx;
  EXPECT_LE(largest_difference(run_with_skin("skin_shifting", text, "0"),
                               run_with_skin("skin_shifting", text, "0.15")),
            1e-5 * dx);
}

TEST(VerletSkin, WaterInATankMovesAsWithAListEveryStep) {
  expect_skin_changes_nothing(
      "skin_tank",
      "[case]\ndimension = 2\n[geometry]\nshape = \"rectangle\"\nsize = [0.02, 0.04]\n"
      "center = [0.01, 0.02]\ndx = 1.0e-3\n[walls]\ntype = \"tank\"\nmin = [0.0, 0.0]\n"
      "max = [0.08, 0.08]\n[domain]\nmin = [-0.01, -0.01]\nmax = [0.09, 0.2]\n[fluid]\n"
      "density_diffusion = 0.1\nnegative_pressure = false\n[body_force]\n"
      "gravity = [0.0, -9.81]\n[initial_velocity]\ntype = \"uniform\"\nvalue = [0.5, 0.0]\n"
      "[run]\nt_end = 1.0\n");
}

} // namespace
