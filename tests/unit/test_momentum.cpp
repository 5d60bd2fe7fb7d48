// The momentum equation: internal forces of an isolated blob sum to zero (with the artificial
// viscosity too), which pushes approaching pairs apart and leaves receding ones alone, a blob in
// free fall has centre-of-mass acceleration g, and a lattice block at rest with rho = rho0 stays
// at rest.
#include "core/host_fields.hpp"
#include "core/simulation.hpp"
#include "momentum_fixture.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace tensio;

// A disk (or sphere) of lattice particles, jittered, with random velocities and densities.
template <int Dim>
Particles<Dim> disordered_blob(int per_radius, double dx, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), speed(-1.0, 1.0),
      density(950.0, 1080.0);
  std::vector<double> x, v, rho, m;
  for (const auto& c : test::lattice_ball<Dim>(per_radius)) {
    for (int d = 0; d < Dim; ++d) {
      x.push_back(c[d] * dx + jitter(gen));
      v.push_back(speed(gen));
    }
    rho.push_back(density(gen));
    m.push_back(1000.0 * std::pow(dx, Dim) * (0.9 + 0.2 * (rho.size() % 5) / 4.0));
  }
  return test::particles_from<Dim>(x, v, rho, m);
}

// sum_i m_i a_i and sum_i m_i |a_i - g| (the scale that round-off is measured against)
template <int Dim, class Shape>
std::pair<Vec<Dim>, double> total_force(const Vec<Dim>& g, double eta, double alpha = 0.0) {
  const double dx = 1e-4;
  Particles<Dim> p = disordered_blob<Dim>(Dim == 2 ? 12 : 6, dx, 5);
  const smoothing::Kernel<Shape, Dim> kernel(1.5 * dx);
  momentum::Terms<Dim> terms;
  terms.eta = eta;
  terms.gravity = g;
  terms.h = kernel.support_radius;
  terms.artificial_viscosity = alpha * 5.0 * terms.h; // alpha c0 h, c0 of the fixture
  test::accelerate(p, kernel, terms, 20 * dx);
  const auto a = to_host("a", p.a).real;
  const auto m = to_host("m", p.m).real;
  Vec<Dim> sum = Vec<Dim>::zero();
  double scale = 0.0;
  for (int i = 0; i < p.n; ++i) {
    double internal2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      sum[d] += m[i] * a[static_cast<std::size_t>(i) * Dim + d];
      const double internal = a[static_cast<std::size_t>(i) * Dim + d] - g[d];
      internal2 += internal * internal;
    }
    scale += m[i] * std::sqrt(internal2);
  }
  return {sum, scale};
}

template <int Dim>
void expect_internal_forces_cancel(double alpha = 0.0) {
  const auto [sum, scale] = total_force<Dim, smoothing::Spiky3>(Vec<Dim>::zero(), 0.01, alpha);
  EXPECT_GT(scale, 0.0);
  for (int d = 0; d < Dim; ++d)
    EXPECT_LT(std::fabs(sum[d]), 1e-13 * scale) << "component " << d;
}

TEST(Momentum, InternalForcesSumToZero2D) {
  expect_internal_forces_cancel<2>();
}
TEST(Momentum, InternalForcesSumToZero3D) {
  expect_internal_forces_cancel<3>();
}

TEST(Momentum, InternalForcesSumToZeroWithArtificialViscosity2D) {
  expect_internal_forces_cancel<2>(0.1);
}
TEST(Momentum, InternalForcesSumToZeroWithArtificialViscosity3D) {
  expect_internal_forces_cancel<3>(0.1);
}

// Two particles half a spacing apart at rho0 (p = 0: no pressure force) and no viscosity: the
// artificial viscosity pushes them apart, equal and opposite, when they approach, and does
// nothing when they recede.
std::vector<double> pair_acceleration(double speed) {
  const double dx = 1e-3;
  Particles<2> p = test::particles_from<2>({0.0, 0.0, 0.5 * dx, 0.0}, {speed, 0.0, -speed, 0.0},
                                           {1000.0, 1000.0}, {1.0e-3, 1.0e-3});
  const smoothing::Kernel<smoothing::Spiky3, 2> kernel(3.0 * dx);
  momentum::Terms<2> terms;
  terms.h = kernel.support_radius;
  terms.artificial_viscosity = 0.01 * 5.0 * terms.h;
  test::accelerate(p, kernel, terms, 20 * dx);
  return to_host("a", p.a).real;
}

TEST(Momentum, ArtificialViscosityPushesApproachingPairsApartOnly) {
  const auto approaching = pair_acceleration(0.1);
  EXPECT_LT(approaching[0], 0.0);
  EXPECT_DOUBLE_EQ(approaching[2], -approaching[0]);
  EXPECT_EQ(approaching[1], 0.0);
  EXPECT_EQ(approaching[3], 0.0);
  for (double a : pair_acceleration(-0.1))
    EXPECT_EQ(a, 0.0);
}

template <int Dim>
void expect_free_fall() {
  Vec<Dim> g = Vec<Dim>::zero();
  g[Dim - 1] = -9.81;
  g[0] = 1.5;
  const auto [sum, scale] = total_force<Dim, smoothing::WendlandC2>(g, 0.003);
  double mass = 0.0;
  {
    const auto p = disordered_blob<Dim>(Dim == 2 ? 12 : 6, 1e-4, 5);
    for (double m : to_host("m", p.m).real)
      mass += m;
  }
  for (int d = 0; d < Dim; ++d)
    EXPECT_NEAR(sum[d] / mass, g[d], 1e-13 * scale / mass + 1e-13 * std::fabs(g[d]))
        << "component " << d;
}

TEST(Momentum, FreeFallCentreOfMassAccelerationIsG2D) {
  expect_free_fall<2>();
}
TEST(Momentum, FreeFallCentreOfMassAccelerationIsG3D) {
  expect_free_fall<3>();
}

// With v = 0 and rho = rho0 the pressure is exactly 0 and so is every force: 50 steps later
// every particle is exactly where it started.
template <int Dim>
void expect_block_at_rest() {
  const std::string size = Dim == 2 ? "[2.0e-3, 1.0e-3]" : "[1.0e-3, 1.0e-3, 6.0e-4]";
  const Scene scene = test::scene_from_text(
      "rest_" + std::to_string(Dim),
      "[case]\ndimension = " + std::to_string(Dim) +
          "\nreference = \"rest\"\n[geometry]\nshape = \"" + (Dim == 2 ? "rectangle" : "box") +
          "\"\nsize = " + size +
          "\ndx = 1.0e-4\n[fluid]\nmu = 0.001\nc0 = 10.0\n[run]\nt_end = 1.0\nmax_steps = 50\n");
  const InitialState initial = make_initial_state(scene);
  const Plan plan = make_plan(scene);
  Simulation<Dim, smoothing::Spiky3> sim(scene, plan, 10.0);
  sim.load(initial);
  sim.run_setup();
  for (int s = 0; s < 50; ++s)
    sim.run_step();
  ASSERT_FALSE(sim.failure().failed);
  const HostFields state = sim.state_fields();
  const auto& x = find_field(state, "x")->real;
  const auto& v = find_field(state, "v")->real;
  const auto& id = find_field(state, "id")->integer;
  for (int k = 0; k < sim.count(); ++k)
    for (int d = 0; d < Dim; ++d) {
      ASSERT_EQ(v[static_cast<std::size_t>(k) * Dim + d], 0.0);
      ASSERT_EQ(x[static_cast<std::size_t>(k) * Dim + d],
                initial.x[static_cast<std::size_t>(id[k]) * Dim + d]);
    }
  EXPECT_EQ(sim.steps(), 50);
}

// geometry.initial_pressure = "laplace": every particle starts at the Tait density of sigma / R,
// and the breathing mode that a start at p = 0 excites (the surface force squeezes the drop
// until its pressure holds it) is mostly gone: 300 steps later the fastest particle moves at
// well under half the speed it has after the same steps from p = 0.
double max_speed_after(const Scene& scene, int steps, double* rho_start) {
  const InitialState initial = make_initial_state(scene);
  const Plan plan = make_plan(scene);
  Simulation<2, smoothing::Spiky3> sim(scene, plan, scene.c0);
  sim.load(initial);
  sim.run_setup();
  *rho_start = find_field(sim.state_fields(), "rho")->real.front();
  for (int s = 0; s < steps; ++s)
    sim.run_step();
  EXPECT_FALSE(sim.failure().failed);
  const HostFields state = sim.state_fields();
  const auto& v = find_field(state, "v")->real;
  double fastest = 0.0;
  for (std::size_t k = 0; k + 1 < v.size(); k += 2)
    fastest = std::max(fastest, std::hypot(v[k], v[k + 1]));
  return fastest;
}

TEST(Momentum, LaplaceStartHoldsADropAtRest) {
  const std::string drop =
      "[case]\ndimension = 2\nreference = \"laplace\"\n[geometry]\nshape = \"disk\"\n"
      "radius = 1.7e-3\ndx = 2.0e-4\nlattice = \"concentric\"\n[fluid]\nmu = 0.003\n"
      "sigma = 0.072\nc0 = 4.0\n[surface_tension]\nmethod = \"A\"\n[run]\nt_end = 1.0\n"
      "max_steps = 300\n";
  double rho_zero = 0.0, rho_laplace = 0.0;
  const double zero = max_speed_after(test::scene_from_text("start_zero", drop), 300, &rho_zero);
  const double laplace = max_speed_after(
      test::scene_from_text("start_laplace", drop, {"geometry.initial_pressure=laplace"}), 300,
      &rho_laplace);
  EXPECT_EQ(rho_zero, 1000.0);
  const double p = 1000.0 * 16.0 / 7.0 * (std::pow(rho_laplace / 1000.0, 7.0) - 1.0);
  EXPECT_NEAR(p, 0.072 / 1.7e-3, 1e-9 * p);
  EXPECT_GT(zero, 0.0);
  EXPECT_LT(laplace, 0.5 * zero) << "from p = 0: " << zero << " m/s";
}

TEST(Momentum, LatticeBlockAtRestStaysAtRest2D) {
  expect_block_at_rest<2>();
}
TEST(Momentum, LatticeBlockAtRestStaysAtRest3D) {
  expect_block_at_rest<3>();
}

} // namespace
