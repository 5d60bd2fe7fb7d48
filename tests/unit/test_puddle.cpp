// The sessile shape under gravity (scene/sessile_shape.hpp) and the puddle reference: without
// gravity the shape is the circular (spherical) cap; with it, the profile satisfies the
// Young-Laplace equation's first integrals (2D: cos theta = 1 - b h - h^2 / (2 l_c^2); the
// vertical force balance in 2D and 3D), and a wide 2D puddle's height is 2 l_c sin(theta / 2).
// The reference measures a lattice puddle's height, and the scene reader refuses a puddle without
// gravity toward the floor and one whose equilibrium would reach the walls.
#include "core/host_fields.hpp"
#include "kernels/constants.hpp"
#include "references/puddle.hpp"
#include "scene/sessile_shape.hpp"
#include "scene/spherical_cap.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

namespace {

using namespace tensio;

const double l_c = std::sqrt(0.072 / (1000.0 * 9.81));

double half_size(int dim, double R0) {
  return dim == 2 ? 0.5 * pi * R0 * R0 : 2.0 / 3.0 * pi * R0 * R0 * R0;
}

TEST(SessileShape, WithoutGravityItIsTheCap) {
  for (int dim : {2, 3})
    for (double degrees : {30.0, 90.0, 150.0}) {
      const double theta = degrees * pi / 180.0, R = 1.0e-3;
      const SessileShape shape = sessile_shape(dim, cap_size(dim, R, theta), theta, 0.0);
      ASSERT_TRUE(shape.valid);
      EXPECT_NEAR(shape.height, R * (1.0 - std::cos(theta)), 1e-12) << dim << " " << degrees;
      EXPECT_NEAR(shape.base_radius, R * std::sin(theta), 1e-12) << dim << " " << degrees;
      EXPECT_NEAR(shape.half_width, degrees > 90.0 ? R : R * std::sin(theta), 1e-8);
      EXPECT_NEAR(shape.apex_curvature, 1.0 / R, 1e-9 / R);
    }
}

// Integrals of the profile equations that the integration does not use: in 2D
// d(cos psi) = -kappa dd and d(sin psi) = kappa dx; in 3D d(x sin psi) = x kappa dx, kappa = b(d -
// 1) + d / l_c^2 the total curvature. They give cos theta = 1 - b h - h^2 / (2 l_c^2) and
// r_b sin theta = b r_b + (r_b h - A / 2) / l_c^2 in 2D, and
// r_b sin theta = b r_b^2 + (r_b^2 h / 2 - V / (2 pi)) / l_c^2 in 3D.
TEST(SessileShape, UnderGravityTheProfileKeepsItsFirstIntegrals) {
  for (double degrees : {60.0, 90.0, 135.0}) {
    const double theta = degrees * pi / 180.0;
    const double size2 = half_size(2, 8.5e-3), size3 = half_size(3, 8.5e-3);
    const SessileShape s2 = sessile_shape(2, size2, theta, l_c);
    ASSERT_TRUE(s2.valid);
    EXPECT_NEAR(s2.size, size2, 1e-9 * size2);
    const double b = s2.apex_curvature, h = s2.height, r = s2.base_radius;
    EXPECT_NEAR(std::cos(theta), 1.0 - b * h - h * h / (2.0 * l_c * l_c), 1e-9) << degrees;
    EXPECT_NEAR(r * std::sin(theta), b * r * r + r * (r * h - 0.5 * size2) / (l_c * l_c), 1e-9 * r)
        << degrees;
    const SessileShape s3 = sessile_shape(3, size3, theta, l_c);
    ASSERT_TRUE(s3.valid);
    EXPECT_NEAR(s3.size, size3, 1e-9 * size3);
    const double b3 = s3.apex_curvature, h3 = s3.height, r3 = s3.base_radius;
    EXPECT_NEAR(r3 * std::sin(theta),
                b3 * r3 * r3 + (0.5 * r3 * r3 * h3 - size3 / (2.0 * pi)) / (l_c * l_c), 1e-9 * r3)
        << degrees;
  }
}

// The wider the 2D puddle, the closer its height to 2 l_c sin(theta / 2), from below.
TEST(SessileShape, AWidePuddleTendsToTheInfinitePuddlesHeight) {
  const double theta = pi / 2.0, limit = puddle_height(theta, l_c);
  double previous = 0.0;
  for (double bond : {1.0, 10.0, 100.0}) {
    const SessileShape s = sessile_shape(2, half_size(2, std::sqrt(bond) * l_c), theta, l_c);
    ASSERT_TRUE(s.valid);
    EXPECT_LT(s.height, limit);
    EXPECT_GT(s.height, previous);
    previous = s.height;
  }
  EXPECT_NEAR(previous, limit, 1e-6 * limit);
}

const std::string half_disk = "shape = \"disk\"\nradius = 8.5e-3\ncenter = [0.0, 0.0]";

// A puddle too wide to trace (2D, Bond number 1e5, or an angle of a millionth of a radian) is
// not shot: the shape is invalid, and the scene reader says so.
TEST(SessileShape, APuddleTooWideToTraceIsInvalid) {
  EXPECT_FALSE(sessile_shape(2, half_size(2, std::sqrt(1e5) * l_c), pi / 2.0, l_c).valid);
  EXPECT_FALSE(sessile_shape(2, half_size(2, 3.0 * l_c), 1e-6, l_c).valid);
}

std::string puddle_scene(const std::string& gravity, const std::string& geometry = half_disk) {
  std::ostringstream s;
  s << "[case]\ndimension = 2\nreference = \"puddle\"\n[geometry]\n"
    << geometry
    << "\ndx = 4.25e-4\n[walls]\ntype = \"tank\"\nmin = [-2.7625e-2, 0.0]\nmax = [2.7625e-2, "
       "1.275e-2]\ncontact_angle = 90\n[fluid]\nmu = 0.05\nsigma = 0.072\n[body_force]\ngravity = "
    << gravity << "\n[surface_tension]\nmethod = \"A\"\n[run]\nt_end = 0.01\n";
  return s.str();
}

// A lattice of spacing dx = l_c / 5 (the Gaussian's width 1.25 dx), 9 rows high, under a flat
// top, off the axis by a third of a spacing: the measured height is the 9 rows', whatever the
// particles beyond five widths of the axis do.
TEST(Puddle, TheHeightIsTheWeightedVolumeOverTheAxis) {
  const Scene scene = test::scene_from_text("puddle_height", puddle_scene("[0.0, -9.81]"));
  const Puddle puddle(scene);
  const double s = puddle.capillary_length() / 5.0, axis = 1.0e-3 + s / 3.0;
  HostField x{"x", 2, false, {}, {}};
  HostField m{"m", 1, false, {}, {}};
  HostField rho{"rho", 1, false, {}, {}};
  for (int i = -20; i < 20; ++i) {
    const double px = 1.0e-3 + (i + 0.5) * s;
    const int rows = std::fabs(px - axis) < 1.3 * puddle.capillary_length() ? 9 : 14;
    for (int k = 0; k < rows; ++k) {
      x.real.push_back(px);
      x.real.push_back((k + 0.5) * s);
      m.real.push_back(1000.0 * s * s);
      rho.real.push_back(1000.0);
    }
  }
  HostFields fields{x, m, rho};
  EXPECT_NEAR(puddle.height(fields, Vec3{axis, 0.0, 0.0}), 9.0 * s, 1e-5 * s);
}

TEST(Puddle, TheReaderWantsGravityTowardTheFloorAndRoomForTheEquilibrium) {
  test::expect_refused("puddle_no_gravity", puddle_scene("[0.0, 0.0]"), {}, "body_force.gravity");
  test::expect_refused("puddle_up", puddle_scene("[0.0, 9.81]"), {}, "toward the floor");
  test::expect_refused("puddle_sideways", puddle_scene("[1.0, -9.81]"), {}, "last axis alone");
  // at 45 degrees the 2D puddle of this half disk is 31 mm in half width: past the walls
  test::expect_refused("puddle_wide", puddle_scene("[0.0, -9.81]"), {"walls.contact_angle=45"},
                       "reach a side wall");
  test::expect_refused("puddle_untraceable", puddle_scene("[0.0, -9.81]"),
                       {"walls.contact_angle=1e-4"}, "no equilibrium");
  EXPECT_NO_THROW(test::scene_from_text("puddle_ok", puddle_scene("[0.0, -9.81]")));
  // a 2D puddle may start as a slab on the floor, not above it
  const std::string slab = "shape = \"rectangle\"\nsize = [2.72e-2, 4.25e-3]\ncenter = ";
  EXPECT_NO_THROW(
      test::scene_from_text("puddle_slab", puddle_scene("[0.0, -9.81]", slab + "[0.0, 2.125e-3]")));
  test::expect_refused("puddle_slab_above", puddle_scene("[0.0, -9.81]", slab + "[0.0, 2.55e-3]"),
                       {}, "lower face at walls.min");
}

} // namespace
