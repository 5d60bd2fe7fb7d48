// The momentum-conserving surface force (surface_tension.method = "css"): on a jittered drop its
// forces sum to zero to round-off in 2D and 3D (the CSF force's do not), an isolated drop's
// centre of mass stays where it started, a drop's diameter carries the tension that lambda was
// normalised for on a flat surface, and a flat free surface feels no force.
#include "core/gradient_normalisation.hpp"
#include "core/host_fields.hpp"
#include "core/simulation.hpp"
#include "scene/initial_state.hpp"
#include "scene_fixture.hpp"
#include "setup_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

namespace {

using namespace tensio;

// A square (2D) or box (3D) drop of side 1.2 mm at dx = 0.1 mm, at rest, with surface tension.
std::string drop_scene(int dim, const std::string& method) {
  std::ostringstream s;
  s << "[case]\ndimension = " << dim << "\nreference = \"laplace\"\n[geometry]\nshape = \""
    << (dim == 2 ? "rectangle" : "box")
    << "\"\nsize = " << (dim == 2 ? "[1.2e-3, 1.2e-3]" : "[1.2e-3, 1.2e-3, 1.2e-3]")
    << "\ndx = 1.0e-4\n[fluid]\nmu = 0.01\nsigma = 0.072\nc0 = 4.0\n[surface_tension]\nmethod = \""
    << method << "\"\n[run]\nt_end = 1.0\n";
  return s.str();
}

// The scene's start with every particle moved by up to 0.2 dx (seeded), so that no symmetry
// cancels the forces.
InitialState jittered_start(const Scene& scene) {
  InitialState initial = make_initial_state(scene);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> jitter(-0.2 * scene.dx, 0.2 * scene.dx);
  for (double& x : initial.x)
    x += jitter(gen);
  return initial;
}

std::string scientific(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(3) << v;
  return s.str();
}

struct ForceSum {
  double sum = 0.0;   // |sum_i m_i a_i|
  double scale = 0.0; // sum_i |m_i a_i|
};

// At rest with rho = rho0 the pressure and the viscous term vanish: the setup's acceleration is
// the surface force alone.
template <int Dim>
ForceSum surface_force_sum(const std::string& method) {
  const Scene scene =
      test::scene_from_text(method + "_" + std::to_string(Dim), drop_scene(Dim, method));
  const HostFields state = test::after_setup<Dim>(scene, jittered_start(scene));
  const auto& a = find_field(state, "a")->real;
  const auto& m = find_field(state, "m")->real;
  Vec<Dim> total = Vec<Dim>::zero();
  ForceSum f;
  for (int i = 0; i < static_cast<int>(m.size()); ++i) {
    Vec<Dim> force;
    for (int d = 0; d < Dim; ++d)
      force[d] = m[i] * a[static_cast<std::size_t>(i) * Dim + d];
    total += force;
    f.scale += norm(force);
  }
  f.sum = norm(total);
  return f;
}

template <int Dim>
void expect_momentum_conserved() {
  const ForceSum css = surface_force_sum<Dim>("css");
  const ForceSum csf = surface_force_sum<Dim>("A");
  ::testing::Test::RecordProperty("css_ratio", scientific(css.sum / css.scale));
  ::testing::Test::RecordProperty("A_ratio", scientific(csf.sum / csf.scale));
  EXPECT_GT(css.scale, 0.0);
  EXPECT_LE(css.sum, 1e-12 * css.scale) << "css: |sum F| / sum |F| = " << css.sum / css.scale;
  // the test can fail: the CSF force of method A on the same start does not sum to zero
  EXPECT_GT(csf.sum, 1e-6 * csf.scale) << "A: |sum F| / sum |F| = " << csf.sum / csf.scale;
}

TEST(SurfaceStress, ForcesSumToZeroToRoundOff2D) {
  expect_momentum_conserved<2>();
}
TEST(SurfaceStress, ForcesSumToZeroToRoundOff3D) {
  expect_momentum_conserved<3>();
}

// A drop on the concentric lattice (R = 0.85 mm, dx = 0.1 mm), off the origin, over 300 steps
// (about 2 ms): with every internal force pairwise, the centre of mass stays where it started,
// to 1e-12 of the drop's radius; method A's moves at least a thousand times further.
double centre_of_mass_drift(const std::string& method) {
  const Scene scene = test::scene_from_text(
      "drift_" + method,
      "[case]\nreference = \"laplace\"\n[geometry]\nshape = \"disk\"\nradius = 0.85e-3\n"
      "center = [0.37e-4, 0.21e-4]\ndx = 1.0e-4\nlattice = \"concentric\"\n"
      "initial_pressure = \"laplace\"\n[fluid]\nmu = 0.003\nsigma = 0.072\nc0 = 4.0\n"
      "[surface_tension]\nmethod = \"" +
          method + "\"\n[run]\nt_end = 1.0\n");
  const Plan plan = make_plan(scene);
  Simulation<2, smoothing::Spiky3> sim(scene, plan, scene.c0);
  const InitialState initial = make_initial_state(scene);
  sim.load(initial);
  sim.run_setup();
  for (int s = 0; s < 300; ++s)
    sim.run_step();
  EXPECT_FALSE(sim.failure().failed)
      << method << ": " << sim.failure().reason << " at step " << sim.failure().step;
  const HostFields state = sim.state_fields();
  const auto& x = find_field(state, "x")->real;
  const auto& m = find_field(state, "m")->real;
  const auto& id = find_field(state, "id")->integer;
  double mass = 0.0, start[2] = {0.0, 0.0}, end[2] = {0.0, 0.0};
  for (int i = 0; i < sim.count(); ++i) {
    mass += m[i];
    for (int d = 0; d < 2; ++d) {
      end[d] += m[i] * x[2 * static_cast<std::size_t>(i) + d];
      start[d] += m[i] * initial.x[2 * static_cast<std::size_t>(id[i]) + d];
    }
  }
  return std::hypot(end[0] - start[0], end[1] - start[1]) / mass;
}

TEST(SurfaceStress, CentreOfMassStaysPut) {
  const double radius = 0.85e-3;
  const double css = centre_of_mass_drift("css");
  const double csf = centre_of_mass_drift("A");
  RecordProperty("css_drift_m", scientific(css));
  RecordProperty("A_drift_m", scientific(csf));
  EXPECT_LT(css, 1e-12 * radius) << "css drift " << css << " m";
  EXPECT_GT(csf, 1e3 * css) << "A drift " << csf << " m";
}

// What the normalised lambda promises, on a body it was not calibrated on: the drop's upper half
// is pulled towards the lower half by the tension of the two places where the diameter y = 0
// cuts the surface, 2 M sigma per unit depth (M = 0.963, the bulk lattice moment of spiky3 at
// 3 dx, which the pressure that balances it reads through as well). On the concentric lattice at
// rest (p = 0) the setup's acceleration is the css force alone, and the pairs inside the upper
// half cancel exactly: the sum over it is the tension across the cut. Measured 0.994 and 0.986 of
// 2 M sigma at R/dx = 17 and 34 (the concentric rings are not the Cartesian rows lambda was set
// on); without M it would read 3 % high.
TEST(SurfaceStress, ADiameterCarriesTwiceTheTension) {
  for (const double dx : {1.0e-4, 5.0e-5}) {
    std::ostringstream text;
    text << "[case]\nreference = \"laplace\"\n[geometry]\nshape = \"disk\"\nradius = 1.7e-3\n"
         << "dx = " << dx << "\nlattice = \"concentric\"\n[fluid]\nsigma = 0.072\nc0 = 4.0\n"
         << "[surface_tension]\nmethod = \"css\"\n[run]\nt_end = 1.0\n";
    const Scene scene = test::scene_from_text("diameter", text.str());
    const HostFields state = test::after_setup<2>(scene, make_initial_state(scene));
    const auto& a = find_field(state, "a")->real;
    const auto& x = find_field(state, "x")->real;
    const auto& m = find_field(state, "m")->real;
    double pull = 0.0;
    for (int i = 0; i < static_cast<int>(m.size()); ++i)
      if (x[2 * static_cast<std::size_t>(i) + 1] > 0.0)
        pull += m[i] * a[2 * static_cast<std::size_t>(i) + 1];
    const double moment =
        1.0 / lattice_gradient_scale(smoothing::Kernel<smoothing::Spiky3, 2>(scene.h), dx);
    RecordProperty("ratio_dx_" + scientific(dx), scientific(-pull / (2.0 * moment * 0.072)));
    EXPECT_NEAR(-pull / (2.0 * moment * 0.072), 1.0, 0.02) << "R/dx " << 1.7e-3 / dx;
  }
}

// A flat free surface: the stress is uniform along it and tangential, so the particles of the
// upper surface's middle feel no surface force (to 1e-9 of sigma / dx^2 per unit mass) while the
// slab's corners do.
TEST(SurfaceStress, AFlatSurfaceFeelsNoForce) {
  const Scene scene = test::scene_from_text(
      "flat_css", "[case]\nreference = \"laplace\"\n[geometry]\nshape = \"rectangle\"\nsize = "
                  "[4.0e-3, 2.0e-3]\ndx = 1.0e-4\n[fluid]\nsigma = 0.072\nc0 = 4.0\n"
                  "[surface_tension]\nmethod = \"css\"\n[run]\nt_end = 1.0\n");
  const HostFields state = test::after_setup<2>(scene, make_initial_state(scene));
  const auto& a = find_field(state, "a")->real;
  const auto& x = find_field(state, "x")->real;
  const double scale = 0.072 / (1000.0 * 1e-4 * 1e-4);
  double middle = 0.0, corner = 0.0;
  int counted = 0;
  for (int i = 0; i < static_cast<int>(x.size() / 2); ++i) {
    const double ax = a[2 * static_cast<std::size_t>(i)],
                 ay = a[2 * static_cast<std::size_t>(i) + 1];
    const double xi = x[2 * static_cast<std::size_t>(i)],
                 yi = x[2 * static_cast<std::size_t>(i) + 1];
    if (std::fabs(xi) < 1.0e-3 && yi > 0.5e-3) {
      middle = std::max(middle, std::hypot(ax, ay));
      ++counted;
    }
    if (std::fabs(xi) > 1.9e-3 && yi > 0.9e-3)
      corner = std::max(corner, std::hypot(ax, ay));
  }
  EXPECT_GT(counted, 50);
  EXPECT_LT(middle, 1e-9 * scale);
  EXPECT_GT(corner, 1e-3 * scale);
}

} // namespace
