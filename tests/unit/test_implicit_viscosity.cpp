// Implicit viscosity: a sinusoidal shear layer decays as the analytic exp(-nu k^2 t) with a
// step 20 times the explicit limit; the backward-Euler step conserves momentum, does not add
// kinetic energy, and leaves a uniform motion alone.
#include "core/host_fields.hpp"
#include "core/neighbor_grid.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/implicit_viscosity.hpp"
#include "ranks_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace tensio;

constexpr double rho0 = 1000.0;

// A lattice block of nx x ny particles of spacing dx, lower corner at the origin, with
// v = velocity(position); m = rho0 dx^2, rho = rho0.
template <class Velocity>
Particles<2> lattice(int nx, int ny, double dx, Velocity velocity) {
  std::vector<double> x, v, rho, m;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double px = (i + 0.5) * dx, py = (j + 0.5) * dx;
      const Vec<2> u = velocity(px, py);
      x.insert(x.end(), {px, py});
      v.insert(v.end(), {u[0], u[1]});
      rho.push_back(rho0);
      m.push_back(rho0 * dx * dx);
    }
  Particles<2> p;
  p.allocate_state(nx * ny);
  from_host(HostField{"x", 2, false, x, {}}, p.x);
  from_host(HostField{"v", 2, false, v, {}}, p.v);
  from_host(HostField{"rho", 1, false, rho, {}}, p.rho);
  from_host(HostField{"m", 1, false, m, {}}, p.m);
  p.allocate_derived({{"p", FieldKind::scalar}, {"volume", FieldKind::scalar}});
  return p;
}

template <class Shape>
struct Block {
  double dx = 1e-4;
  smoothing::Kernel<Shape, 2> kernel;
  NeighborGrid<2> grid;
  Block(double dx_, double h_over_dx, double extent)
      : dx(dx_), kernel(h_over_dx * dx_),
        grid({-2 * dx_, -2 * dx_}, {extent, extent}, kernel.support_radius) {}
  void bin_and_volumes(Particles<2>& p) {
    grid.bin(p);
    equation_of_state::pressure({rho0, 10.0, 7.0}, p.m, p.rho, p.scalar("p"), p.scalar("volume"),
                                p.n);
  }
};

// v_x = U cos(k y) on 0 < y < L = lambda / 2: the free edges of the block are where the mode's
// gradient is zero, so the block's own decay is the analytic one away from the edges, where the
// kernel lacks support. Measured on the central half in x and y, where the edges' slower decay
// has not arrived in the time of the test (sqrt(nu t) ~ lambda / 9).
template <class Shape>
void shear_wave_decays_at_twenty_times_the_explicit_step(double h_over_dx) {
  const int n = 128;
  const double dx = 1e-4, length = n * dx, k = tensio::pi / length;
  const double eta = 1.0, nu = eta / rho0, amplitude = 0.01;
  Block<Shape> s(dx, h_over_dx, length + 2 * dx);
  Particles<2> p = lattice(n, n, dx, [&](double, double y) {
    return Vec<2>{amplitude * std::cos(k * y), 0.0};
  });
  s.bin_and_volumes(p);
  const double explicit_limit = 0.125 * s.kernel.h * s.kernel.h * rho0 / eta;
  const double dt = 20.0 * explicit_limit;
  const int steps = static_cast<int>(std::ceil(0.5 / (nu * k * k * dt)));
  implicit_viscosity::ViscousSystem<2, Shape> system;
  int most_iterations = 0;
  for (int step = 0; step < steps; ++step) {
    system.assemble(s.grid.neighbors(), s.kernel, eta, dt, p.x, p.m, p.scalar("volume"), p.n, p.n);
    const auto report = system.solve(p.v, p.m, 1e-10, 1000);
    ASSERT_TRUE(report.converged) << "step " << step << ": residual " << report.residual;
    most_iterations = std::max(most_iterations, report.iterations);
  }
  const auto x = to_host("x", p.x).real;
  const auto v = to_host("v", p.v).real;
  double projection = 0.0, norm = 0.0, cross = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const double px = x[2 * i], py = x[2 * i + 1];
    if (px < 0.25 * length || px > 0.75 * length || py < 0.25 * length || py > 0.75 * length)
      continue;
    const double mode = std::cos(k * py);
    projection += v[2 * i] * mode;
    norm += mode * mode;
    cross = std::max(cross, std::abs(v[2 * i + 1]));
  }
  const double measured = projection / norm;
  const double exact = amplitude * std::exp(-nu * k * k * steps * dt);
  EXPECT_NEAR(measured / exact, 1.0, 0.01)
      << steps << " steps of " << dt << " s (20 x the explicit " << explicit_limit
      << " s), at most " << most_iterations << " CG iterations";
  EXPECT_LT(cross, 1e-3 * amplitude); // the layer drives no v_y in the interior
  // the decay is a decay, not the initial amplitude: the test would fail without the solve
  EXPECT_LT(measured, 0.7 * amplitude);
}

// Measured (ratio to the analytic amplitude, at the explicit limit / at 20 times it): Spiky3 at
// h = 3 dx (the default) 1.0047 / 1.0079, cubic spline at 1.3 dx 0.9957 / 0.9963, Wendland C2 at
// 2 dx 1.0020 / 1.0035, at 1.3 dx 1.0140 / 1.0146. The time error of the 20-times step is below
// 0.4 %; Wendland C2 at 1.3 dx misses 1 % at any step, by its lattice Laplacian alone.
TEST(ImplicitViscosity, ShearWaveDecaysAnalyticallySpiky3) {
  shear_wave_decays_at_twenty_times_the_explicit_step<smoothing::Spiky3>(3.0);
}

TEST(ImplicitViscosity, ShearWaveDecaysAnalyticallyCubicSpline) {
  shear_wave_decays_at_twenty_times_the_explicit_step<smoothing::CubicSpline>(1.3);
}

TEST(ImplicitViscosity, ShearWaveDecaysAnalyticallyWendlandC2) {
  shear_wave_decays_at_twenty_times_the_explicit_step<smoothing::WendlandC2>(2.0);
}

// Random velocities on a jittered block: A's columns sum to m_j (K's pair terms are equal and
// opposite), so sum_i m_i v_i is kept; backward Euler only dissipates kinetic energy; and a
// uniform velocity is an exact solution (K annihilates it).
TEST(ImplicitViscosity, ConservesMomentumAndDissipatesEnergy) {
  const double dx = 1e-4;
  Block<smoothing::WendlandC2> s(dx, 1.3, 22 * dx);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  Particles<2> p = lattice(20, 20, dx, [&](double, double) {
    return Vec<2>{speed(gen), speed(gen)};
  });
  s.bin_and_volumes(p);
  const auto momentum_and_energy = [&]() {
    const auto v = to_host("v", p.v).real;
    const auto m = to_host("m", p.m).real;
    double px = 0.0, py = 0.0, energy = 0.0, scale = 0.0;
    for (int i = 0; i < p.n; ++i) {
      px += m[i] * v[2 * i];
      py += m[i] * v[2 * i + 1];
      energy += 0.5 * m[i] * (v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1]);
      scale += m[i] * (std::abs(v[2 * i]) + std::abs(v[2 * i + 1]));
    }
    return std::array<double, 4>{px, py, energy, scale};
  };
  const auto before = momentum_and_energy();
  implicit_viscosity::ViscousSystem<2, smoothing::WendlandC2> system;
  system.assemble(s.grid.neighbors(), s.kernel, 1.0, 1e-4, p.x, p.m, p.scalar("volume"), p.n, p.n);
  Particles<2> copy = lattice(20, 20, dx, [](double, double) { return Vec<2>{0.0, 0.0}; });
  Kokkos::deep_copy(copy.v, p.v);
  const auto cut_short = system.solve(copy.v, p.m, 1e-12, 2); // a run stops on this
  EXPECT_FALSE(cut_short.converged);
  EXPECT_EQ(cut_short.iterations, 2);
  EXPECT_GT(cut_short.residual, 1e-12);
  const auto report = system.solve(p.v, p.m, 1e-12, 1000);
  ASSERT_TRUE(report.converged);
  EXPECT_GT(report.iterations, 1);
  const auto after = momentum_and_energy();
  EXPECT_NEAR(after[0], before[0], 1e-9 * before[3]);
  EXPECT_NEAR(after[1], before[1], 1e-9 * before[3]);
  EXPECT_LT(after[2], 0.5 * before[2]); // random motion at this dt is strongly damped

  Particles<2> uniform = lattice(20, 20, dx, [](double, double) { return Vec<2>{0.3, -0.2}; });
  s.bin_and_volumes(uniform);
  system.assemble(s.grid.neighbors(), s.kernel, 1.0, 1e-4, uniform.x, uniform.m,
                  uniform.scalar("volume"), uniform.n, uniform.n);
  system.solve(uniform.v, uniform.m, 1e-12, 1000);
  const auto v = to_host("v", uniform.v).real;
  for (int i = 0; i < uniform.n; ++i) {
    EXPECT_NEAR(v[2 * i], 0.3, 1e-10);
    EXPECT_NEAR(v[2 * i + 1], -0.2, 1e-10);
  }
}

// The reproducible dot product (kernels/reproducible_dot.hpp) covers every entry once: exact on
// integers.
TEST(ImplicitViscosity, DotIsExactOnIntegers) {
  const int n = 1000;
  std::vector<double> ramp(n), twos(n, 2.0);
  for (int i = 0; i < n; ++i)
    ramp[i] = i;
  ScalarField a("a", n), b("b", n);
  from_host(HostField{"a", 1, false, ramp, {}}, a);
  from_host(HostField{"b", 1, false, twos, {}}, b);
  EXPECT_EQ(implicit_viscosity::dot(a, b, n, n), static_cast<double>(n) * (n - 1));
}

// Terms of both signs over twelve decades, with cancellation: the same bits for the terms in any
// order and for any split of them into parts summed apart (as ranks do), and within 2 ulps of the
// sum in long double (the exact one to far more than a double's digits here), where a plain sum
// in another order differs in its last bits.
TEST(ImplicitViscosity, DotIsTheSameInAnyOrderAndSplit) {
  const int n = 5000;
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decade(-6.0, 6.0);
  std::vector<double> x(n), ones(n, 1.0);
  for (auto& t : x)
    t = unit(gen) * std::pow(10.0, decade(gen));
  const auto device = [](const std::vector<double>& values) {
    ScalarField f("f", values.size());
    from_host(HostField{"f", 1, false, values, {}}, f);
    return f;
  };
  const double whole = implicit_viscosity::dot(device(x), device(ones), n, n);
  std::vector<double> shuffled = x;
  std::shuffle(shuffled.begin(), shuffled.end(), gen);
  EXPECT_EQ(implicit_viscosity::dot(device(shuffled), device(ones), n, n), whole);

  // three "ranks", each with a part, whose collectives are played in rounds (ranks_fixture.hpp)
  const std::vector<int> cuts{0, 1234, 3000, n};
  test::PlayedRanks played;
  for (int round = 0; round < test::PlayedRanks::rounds; ++round) {
    for (int r = 0; r < 3; ++r) {
      const std::vector<double> mine(shuffled.begin() + cuts[r], shuffled.begin() + cuts[r + 1]);
      const int m = static_cast<int>(mine.size());
      const double split =
          implicit_viscosity::dot(device(mine), device(std::vector<double>(m, 1.0)), m, n,
                                  played.collectives<implicit_viscosity::Ranks>());
      if (round == test::PlayedRanks::rounds - 1) {
        EXPECT_EQ(split, whole) << "rank " << r;
      }
    }
    played.next_round();
  }

  long double exact = 0.0L;
  double plain = 0.0, reversed = 0.0;
  for (int i = 0; i < n; ++i) {
    exact += x[i];
    plain += x[i];
    reversed += x[n - 1 - i];
  }
  EXPECT_NE(plain, reversed); // what an ordered sum does, and why the dot is not one
  EXPECT_LE(std::abs(whole - static_cast<double>(exact)),
            2.0 * std::abs(std::nextafter(whole, 0.0) - whole));
}

} // namespace
