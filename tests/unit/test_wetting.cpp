// Wetting (walls.contact_angle, kernels/wetting.hpp): near the floor the band's normals turn to
// the prescribed angle, away from it they are those of a neutral wall bit for bit, the first
// layer's surface force has no wall-normal part, the floor under a drop is not surface, and a
// restart's setup keeps the checkpoint's acceleration. The shifting keeps the first layer off the
// floor. The sessile-drop reference recovers an exact cap without the particles thrown off the
// drop, and its theory is the cap of the drop's area.
#include "core/host_fields.hpp"
#include "core/simulation.hpp"
#include "references/connected_body.hpp"
#include "references/sessile_drop.hpp"
#include "scene/initial_state.hpp"
#include "scene_fixture.hpp"
#include "setup_fixture.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace {

using namespace tensio;

constexpr double R0 = 1.0e-3;
constexpr double dx = 1.0e-4;

// A half disk (2D) or hemisphere (3D) of R0 = 1 mm on the floor of a tank, R0 / dx = 10.
std::string sessile_scene(int dim, double angle) {
  std::ostringstream s;
  s << "[case]\ndimension = " << dim << "\nreference = \"sessile_drop\"\n[geometry]\nshape = \""
    << (dim == 2 ? "disk" : "sphere") << "\"\nradius = 1.0e-3\ndx = 1.0e-4\ncenter = "
    << (dim == 2 ? "[0.0, 0.0]" : "[0.0, 0.0, 0.0]") << "\n[walls]\ntype = \"tank\"\nmin = "
    << (dim == 2 ? "[-2.0e-3, 0.0]" : "[-2.0e-3, -2.0e-3, 0.0]")
    << "\nmax = " << (dim == 2 ? "[2.0e-3, 2.0e-3]" : "[2.0e-3, 2.0e-3, 2.0e-3]")
    << "\ncontact_angle = " << angle
    << "\n[fluid]\nmu = 0.01\nsigma = 0.072\n[surface_tension]\nmethod = \"A\"\n[run]\nt_end = "
       "0.01\n";
  return s.str();
}

// The fields after the setup stages of the scene (the drop at rest: p = 0, v = 0).
template <int Dim>
HostFields after_setup(const Scene& scene) {
  return test::after_setup<Dim>(scene, make_initial_state(scene), test::SetupFields::output);
}

template <int Dim>
Vec<Dim> vector_at(const HostField& f, int i) {
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d)
    v[d] = f.real[static_cast<std::size_t>(i) * Dim + d];
  return v;
}

template <int Dim>
void expect_first_layer_turned(double angle) {
  const Scene scene =
      test::scene_from_text("turned_" + std::to_string(Dim), sessile_scene(Dim, angle));
  const HostFields fields = after_setup<Dim>(scene);
  const HostField* nhat = find_field(fields, "nhat");
  const HostField* contact = find_field(fields, "wall_contact");
  const HostField* x = find_field(fields, "x");
  ASSERT_TRUE(nhat && contact && x);
  const double expected = std::cos(angle * pi / 180.0);
  int turned = 0;
  for (int i = 0; i < nhat->count(); ++i) {
    const Vec<Dim> c = vector_at<Dim>(*contact, i);
    const Vec<Dim> n = vector_at<Dim>(*nhat, i);
    if (norm(c) != 1.0 || std::fabs(dot(n, c)) > 0.999)
      continue;
    EXPECT_NEAR(dot(n, c), expected, 1e-12) << "particle " << i;
    // t_w points away from the liquid: outwards from the drop's axis, where the particle is
    const Vec<Dim> tangent = n - dot(n, c) * c;
    EXPECT_GT(dot(tangent, vector_at<Dim>(*x, i)), 0.0) << "particle " << i;
    ++turned;
  }
  EXPECT_GE(turned, 2) << "no band particle in the first layer";
}

TEST(WallAdhesion, FirstLayerNormalsMeetTheWallAtTheAngle2D) {
  expect_first_layer_turned<2>(60.0);
  expect_first_layer_turned<2>(120.0);
}

TEST(WallAdhesion, FirstLayerNormalsMeetTheWallAtTheAngle3D) {
  expect_first_layer_turned<3>(45.0);
}

// Beyond r_c of every wall particle the wall adhesion leaves the normals and the curvature alone:
// the same as at 90 degrees bit for bit; near the wall they differ.
TEST(WallAdhesion, OnlyTheBandNearTheWallTurns) {
  const Scene wetting = test::scene_from_text("far_60", sessile_scene(2, 60.0));
  const Scene neutral = test::scene_from_text("far_90", sessile_scene(2, 90.0));
  const HostFields a = after_setup<2>(wetting);
  const HostFields b = after_setup<2>(neutral);
  const HostField& contact = *find_field(a, "wall_contact");
  int far = 0, near = 0, differ = 0;
  for (int i = 0; i < contact.count(); ++i) {
    const bool touched = norm(vector_at<2>(contact, i)) > 0.0;
    const bool same =
        vector_at<2>(*find_field(a, "nhat"), i)[0] == vector_at<2>(*find_field(b, "nhat"), i)[0] &&
        vector_at<2>(*find_field(a, "nhat"), i)[1] == vector_at<2>(*find_field(b, "nhat"), i)[1];
    if (!touched) {
      ++far;
      EXPECT_TRUE(same) << "particle " << i << " far from the wall turned";
    } else {
      ++near;
      differ += same ? 0 : 1;
    }
  }
  EXPECT_GT(far, 0);
  EXPECT_GT(near, 0);
  EXPECT_GT(differ, 0);
}

// Young's balance: the wall takes the wall-normal part of the first layer's surface force. At
// rest with rho = rho0 the pressure, viscous and wall terms vanish, so a is the surface force.
TEST(WallAdhesion, TheWallTakesTheFirstLayersNormalForce) {
  const Scene scene = test::scene_from_text("normal_force", sessile_scene(2, 60.0));
  const HostFields fields = after_setup<2>(scene);
  const HostField& contact = *find_field(fields, "wall_contact");
  const HostField& a = *find_field(fields, "a");
  const HostField& band = *find_field(fields, "band");
  double largest = 0.0, along = 0.0;
  int checked = 0;
  for (int i = 0; i < a.count(); ++i) {
    largest = std::max(largest, norm(vector_at<2>(a, i)));
    const Vec<2> c = vector_at<2>(contact, i);
    if (norm(c) != 1.0 || band.integer[static_cast<std::size_t>(i)] == 0)
      continue;
    along = std::max(along, std::fabs(dot(vector_at<2>(a, i), c)));
    ++checked;
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(along, 1e-12 * largest);
}

// Detection counts the wall particles as neighbours: the first liquid layer under the middle of
// the drop is not flagged as surface.
TEST(WallAdhesion, TheFloorUnderTheDropIsNotSurface) {
  const Scene scene = test::scene_from_text("floor", sessile_scene(2, 60.0));
  const HostFields fields = after_setup<2>(scene);
  const HostField& x = *find_field(fields, "x");
  const HostField& surface = *find_field(fields, "surface");
  int floor = 0;
  for (int i = 0; i < x.count(); ++i) {
    const Vec<2> p = vector_at<2>(x, i);
    if (p[1] < dx && std::fabs(p[0]) < 0.5 * R0) {
      ++floor;
      EXPECT_EQ(surface.integer[static_cast<std::size_t>(i)], 0) << "at x = " << p[0];
    }
  }
  EXPECT_GE(floor, 8);
}

// A restart's setup leaves out every stage that adds to a (the momentum, the walls' momentum,
// the surface force and the contact force): the checkpoint's a comes back unchanged.
TEST(WallAdhesion, ARestartsSetupKeepsTheCheckpointsAcceleration) {
  const Scene scene = test::scene_from_text("restart_setup", sessile_scene(2, 60.0));
  const Plan plan = make_plan(scene);
  const InitialState initial = make_initial_state(scene);
  Simulation<2, smoothing::Spiky3> first(scene, plan, sound_speed(scene, initial.max_speed));
  first.load(initial);
  first.run_setup();
  for (int k = 0; k < 3; ++k)
    first.run_step();
  const HostFields saved = first.state_fields();
  Simulation<2, smoothing::Spiky3> second(scene, plan, sound_speed(scene, initial.max_speed));
  second.load(saved, initial, first.time(), first.steps());
  second.run_setup(true);
  const HostFields restored = second.state_fields();
  const HostField& a_saved = *find_field(saved, "a");
  const HostField& a_restored = *find_field(restored, "a");
  ASSERT_EQ(a_saved.real.size(), a_restored.real.size());
  for (std::size_t k = 0; k < a_saved.real.size(); ++k)
    ASSERT_EQ(a_saved.real[k], a_restored.real[k]) << "component " << k;
}

// The shifting counts the wall particles with the liquid: on the floor, where the wall completes
// the support, the first layer is not shifted towards the wall (without them its one-sided sum
// drives it through the floor), while the surface is shifted along itself. The drop moves at
// 0.1 m/s along the floor, so every particle has its diffusion coefficient.
TEST(WallShifting, TheFirstLayerOnTheFloorIsNotShiftedIntoIt) {
  const Scene scene = test::scene_from_text(
      "shift_floor", sessile_scene(2, 90.0) + "[shifting]\nmethod = \"fickian\"\n"
                                              "[initial_velocity]\ntype = \"uniform\"\n"
                                              "value = [0.1, 0.0]\n");
  const Plan plan = make_plan(scene);
  const InitialState initial = make_initial_state(scene);
  Simulation<2, smoothing::Spiky3> sim(scene, plan, sound_speed(scene, initial.max_speed));
  sim.load(initial);
  sim.run_setup();
  sim.run_step();
  const HostField shift = to_host("shift", sim.fields().shift);
  const HostFields state = sim.state_fields();
  const HostField& x = *find_field(state, "x");
  double floor = 0.0, largest = 0.0;
  int first_layer = 0;
  for (int i = 0; i < x.count(); ++i) {
    const Vec<2> dr = vector_at<2>(shift, i), p = vector_at<2>(x, i);
    largest = std::max(largest, norm(dr));
    if (p[1] < dx && std::fabs(p[0]) < 0.3 * R0) {
      floor = std::max(floor, std::fabs(dr[1]));
      ++first_layer;
    }
  }
  EXPECT_GE(first_layer, 5);
  EXPECT_GT(largest, 1e-5 * dx);
  // measured: 4e-8 dx (the density's first variations); without the walls' term 2e-3 dx
  EXPECT_LT(floor, 1e-6 * dx);
}

// A caller that passes c0 = 0 (a scene's c0 before its rule, initial_state.hpp) is refused: it
// would make the walls' inverse Tait law 0 / 0.
TEST(WallBoundary, ASimulationNeedsASoundSpeed) {
  const Scene scene = test::scene_from_text("no_c0", sessile_scene(2, 60.0));
  const Plan plan = make_plan(scene);
  EXPECT_THROW((Simulation<2, smoothing::Spiky3>(scene, plan, 0.0)), std::invalid_argument);
}

TEST(WallAdhesion, ThePlanHasItsStagesOnlyWithWallsAndSurfaceTension) {
  const Scene wetting = test::scene_from_text("plan_wetting", sessile_scene(2, 60.0));
  const Plan plan = make_plan(wetting);
  EXPECT_TRUE(plan.has_stage(StageId::wall_adhesion));
  EXPECT_TRUE(plan.has_stage(StageId::contact_force));
  EXPECT_TRUE(plan.has_field("wall_contact"));
  for (const Stage& s : plan.step)
    EXPECT_EQ(s.accelerates, s.id == StageId::momentum || s.id == StageId::wall_momentum ||
                                 s.id == StageId::surface_force || s.id == StageId::contact_force)
        << s.name;
  const Scene dry = test::scene_from_text(
      "plan_dry",
      "[geometry]\nshape = \"disk\"\nradius = 1.0e-3\ndx = 1.0e-4\n[walls]\ntype = "
      "\"tank\"\nmin = [-2.0e-3, -2.0e-3]\nmax = [2.0e-3, 2.0e-3]\n[run]\nt_end = 0.01\n");
  const Plan without = make_plan(dry);
  EXPECT_FALSE(without.has_stage(StageId::wall_adhesion));
  EXPECT_FALSE(without.has_stage(StageId::contact_force));
  EXPECT_FALSE(without.has_field("wall_contact"));
}

TEST(WallAdhesion, BadContactAnglesAreRefused) {
  const std::string text = sessile_scene(2, 60.0);
  test::expect_refused("angle_0", text, {"walls.contact_angle=0"}, "walls.contact_angle");
  test::expect_refused("angle_180", text, {"walls.contact_angle=180"}, "walls.contact_angle");
  test::expect_refused("angle_css", text, {"surface_tension.method=css"},
                       "walls.type and surface_tension.force");
  test::expect_refused("angle_no_tension", text,
                       {"surface_tension.method=none", "case.reference=none"},
                       "has no effect without surface tension");
  test::expect_refused("angle_concentric", text, {"geometry.lattice=concentric"},
                       "geometry.lattice");
  test::expect_refused("angle_off_lattice", text, {"geometry.center=[0.0, 0.5e-4]"},
                       "a whole number of dx");
  test::expect_refused("angle_top", text, {"geometry.center=[0.0, 1.5e-3]"}, "open top");
  test::expect_refused("angle_missing",
                       "[geometry]\nshape = \"disk\"\nradius = 1.0e-3\ndx = 1.0e-4\n[walls]\n"
                       "type = \"tank\"\nmin = [-2.0e-3, -2.0e-3]\nmax = [2.0e-3, 2.0e-3]\n"
                       "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"A\"\n[run]\nt_end "
                       "= 0.01\n",
                       {}, "walls.contact_angle");
}

TEST(SessileDrop, TheReferenceNeedsADropOnTheFloorWithoutGravity) {
  const std::string text = sessile_scene(2, 60.0);
  test::expect_refused("sessile_gravity", text, {"body_force.gravity=[0.0, -9.81]"},
                       "body_force.gravity");
  test::expect_refused("sessile_above", text, {"geometry.center=[0.0, 1.0e-3]"},
                       "must start on the floor");
  test::expect_refused("sessile_side", text, {"geometry.center=[-1.5e-3, 0.0]"},
                       "not by a side wall");
  // at 30 degrees the cap of a half disk of R0 = 1 mm is 4.2 mm wide: past the walls at +-2 mm
  test::expect_refused("sessile_wide", text, {"walls.contact_angle=30"}, "reach a side wall");
  test::expect_refused("sessile_lid", text,
                       {"walls.type=box", "walls.max=[2.0e-3, 1.2e-3]", "walls.contact_angle=150"},
                       "the box's lid");
}

// The cap of a half disk's area at 90 degrees is the half disk; at 60 degrees its area is the
// half disk's.
TEST(SessileDrop, TheTheoryIsTheCapOfTheDropsArea) {
  const Scene neutral = test::scene_from_text("cap_90", sessile_scene(2, 90.0));
  const SessileDrop at_90(neutral);
  const auto half = at_90.theory(0.5 * pi * R0 * R0);
  EXPECT_NEAR(half.radius, R0, 1e-15);
  EXPECT_NEAR(half.height, R0, 1e-15);
  EXPECT_NEAR(half.base_radius, R0, 1e-15);
  const Scene wetting = test::scene_from_text("cap_60", sessile_scene(2, 60.0));
  const SessileDrop at_60(wetting);
  const auto cap = at_60.theory(0.5 * pi * R0 * R0);
  const double theta = pi / 3.0;
  EXPECT_NEAR(cap.radius * cap.radius * (theta - std::sin(theta) * std::cos(theta)),
              0.5 * pi * R0 * R0, 1e-18);
  EXPECT_NEAR(cap.height, cap.radius * 0.5, 1e-15);
  const Scene sphere = test::scene_from_text("cap_3d", sessile_scene(3, 90.0));
  const auto hemisphere = SessileDrop(sphere).theory(2.0 / 3.0 * pi * R0 * R0 * R0);
  EXPECT_NEAR(hemisphere.radius, R0, 1e-15);
}

// Surface particles half a spacing inside an exact cap of 120 degrees: the fit recovers it, and
// leaves out three particles thrown off the drop (two on the side wall, one in the air).
TEST(SessileDrop, TheFitRecoversAnExactCap) {
  const Scene scene = test::scene_from_text("fit_cap", sessile_scene(2, 120.0));
  const double R = 0.8e-3, z = R * std::cos(pi / 3.0); // centre above the floor: theta = 120
  HostFields fields;
  HostField x{"x", 2, false, {}, {}};
  HostField surface{"surface", 1, true, {}, {}};
  for (int k = 0; k < 200; ++k) {
    const double phi = 2.0 * pi * k / 200.0;
    const double px = (R - 0.5 * dx) * std::cos(phi), py = z + (R - 0.5 * dx) * std::sin(phi);
    if (py < 0.0)
      continue;
    x.real.push_back(px);
    x.real.push_back(py);
    surface.integer.push_back(1);
  }
  for (const auto& thrown :
       {std::array<double, 2>{1.95e-3, 0.5e-3}, std::array<double, 2>{1.95e-3, 0.6e-3},
        std::array<double, 2>{-1.2e-3, 1.5e-3}}) {
    x.real.insert(x.real.end(), thrown.begin(), thrown.end());
    surface.integer.push_back(1);
  }
  fields.push_back(x);
  fields.push_back(surface);
  const auto cap = SessileDrop(scene).measure(fields);
  EXPECT_EQ(cap.detached, 3);
  EXPECT_NEAR(cap.contact_angle, 120.0, 1e-9);
  EXPECT_NEAR(cap.height, z + R, 1e-15);
  EXPECT_NEAR(cap.base_radius, R * std::sin(pi / 3.0), 1e-15);
}

// Bodies are linked by distances below the link only; the largest wins, of equal ones the one
// holding the lowest id (the lowest index without ids).
TEST(ConnectedBody, TheLargestBodyOfShortLinks) {
  // along x in 3D: 0, 1, 2 (a body of 3), then 3.6, 4.6, 5.6, 6.6 (of 4), then 8.2 (alone)
  std::vector<double> x;
  for (const double p : {0.0, 1.0, 2.0, 3.6, 4.6, 5.6, 6.6, 8.2})
    x.insert(x.end(), {p, 0.3, -0.2});
  EXPECT_EQ(largest_body(x, 3, 1.5), (std::vector<char>{0, 0, 0, 1, 1, 1, 1, 0}));
  EXPECT_EQ(largest_body(x, 3, 1.7), (std::vector<char>{1, 1, 1, 1, 1, 1, 1, 1}));
  const std::vector<double> pairs{0.0, 0.0, 0.0, 1.0, 5.0, 5.0, 5.0, 6.0}; // 2D: two of two
  EXPECT_EQ(largest_body(pairs, 2, 1.5), (std::vector<char>{1, 1, 0, 0}));
  // by id, not by place in memory: the pair holding id 3 wins over the pair of ids 7 and 9
  EXPECT_EQ(largest_body(pairs, 2, 1.5, {7, 9, 5, 3}), (std::vector<char>{0, 0, 1, 1}));
}

} // namespace
