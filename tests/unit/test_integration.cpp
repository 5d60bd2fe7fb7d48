// Kick-drift-kick and the state check that stops an unstable run.
#include "core/host_fields.hpp"
#include "kernels/diagnostics.hpp"
#include "kernels/integration.hpp"
#include "kernels/state_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using namespace tensio;

struct State {
  VectorField<2> x, v, a;
  ScalarField rho, drho, m;
  int n;
  explicit State(int count)
      : x("x", count), v("v", count), a("a", count), rho("rho", count), drho("drho", count),
        m("m", count), n(count) {
    Kokkos::deep_copy(rho, 1000.0);
    Kokkos::deep_copy(m, 1.0);
  }
  void set(const VectorField<2>& f, int i, int d, double value) const {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
    h(i, d) = value;
    Kokkos::deep_copy(f, h);
  }
};

TEST(Integration, KickDriftKickIsExactForConstantAcceleration) {
  State s(3);
  Kokkos::deep_copy(s.a, 2.0);
  Kokkos::deep_copy(s.v, 1.0);
  Kokkos::deep_copy(s.drho, -5.0);
  const double dt = 0.125; // exact in binary: x = x0 + v0 dt + a dt^2 / 2 holds to the last bit
  integration::kick<2>(s.v, s.a, 0.5 * dt, s.n);
  integration::drift<2>(s.x, s.v, s.rho, s.drho, dt, 0.0, s.n);
  integration::kick<2>(s.v, s.a, 0.5 * dt, s.n);
  const auto x = to_host("x", s.x).real, v = to_host("v", s.v).real;
  const auto rho = to_host("rho", s.rho).real;
  for (double c : x)
    EXPECT_EQ(c, 1.0 * dt + 0.5 * 2.0 * dt * dt);
  for (double c : v)
    EXPECT_EQ(c, 1.0 + 2.0 * dt);
  for (double r : rho)
    EXPECT_EQ(r, 1000.0 - 5.0 * dt);
}

TEST(StateCheck, FindsTheFirstBadParticle) {
  State s(100);
  const Vec<2> lo{{-1.0, -1.0}}, hi{{1.0, 1.0}};
  EXPECT_EQ(
      state_check::first_bad_particle<2>(s.x, s.v, s.a, s.m, s.rho, lo, hi, 500.0, 2000.0, s.n)
          .index,
      -1);
  s.set(s.x, 70, 1, 1.5); // outside the domain
  auto f =
      state_check::first_bad_particle<2>(s.x, s.v, s.a, s.m, s.rho, lo, hi, 500.0, 2000.0, s.n);
  EXPECT_EQ(f.index, 70);
  EXPECT_EQ(f.reason, state_check::left_domain);
  s.set(s.v, 42, 0, std::numeric_limits<double>::quiet_NaN());
  f = state_check::first_bad_particle<2>(s.x, s.v, s.a, s.m, s.rho, lo, hi, 500.0, 2000.0, s.n);
  EXPECT_EQ(f.index, 42);
  EXPECT_EQ(f.reason, state_check::non_finite);
  s.set(s.x, 7, 0, std::numeric_limits<double>::infinity());
  f = state_check::first_bad_particle<2>(s.x, s.v, s.a, s.m, s.rho, lo, hi, 500.0, 2000.0, s.n);
  EXPECT_EQ(f.index, 7);
  EXPECT_EQ(f.reason, state_check::non_finite);
}

TEST(StateCheck, FlagsADensityRatioOutOfBounds) {
  State s(50);
  const Vec<2> lo{{-1.0, -1.0}}, hi{{1.0, 1.0}};
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.rho);
  rho(30) = 1199.0; // inside [1000 / 1.2, 1200]
  rho(20) = 1201.0;
  Kokkos::deep_copy(s.rho, rho);
  auto f = state_check::first_bad_particle<2>(s.x, s.v, s.a, s.m, s.rho, lo, hi, 1000.0 / 1.2,
                                              1200.0, s.n);
  EXPECT_EQ(f.index, 20);
  EXPECT_EQ(f.reason, state_check::density_ratio);
  rho(20) = 1000.0;
  rho(10) = 830.0; // below 1000 / 1.2 = 833.3
  Kokkos::deep_copy(s.rho, rho);
  f = state_check::first_bad_particle<2>(s.x, s.v, s.a, s.m, s.rho, lo, hi, 1000.0 / 1.2, 1200.0,
                                         s.n);
  EXPECT_EQ(f.index, 10);
}

TEST(StateCheck, SumsTheKineticEnergyAndFindsTheFastestParticle) {
  State s(64);
  Kokkos::deep_copy(s.m, 2.0);
  Kokkos::deep_copy(s.v, 0.5); // each particle: 0.5 * 2 * (0.25 + 0.25) = 0.5
  s.set(s.v, 37, 1, -3.0);     // 0.5 * 2 * (0.25 + 9) = 9.25
  const Vec<2> lo{{-1.0, -1.0}}, hi{{1.0, 1.0}};
  const auto survey = state_check::survey<2>(
      state_check::Classify<2>{s.x, s.v, s.rho, lo, hi, 500.0, 2000.0}, s.a, s.m, s.n);
  EXPECT_DOUBLE_EQ(survey.kinetic_energy, 63 * 0.5 + 9.25);
  EXPECT_EQ(state_check::fastest<2>(s.v, survey.max_speed_squared, s.n), 37);
}

// The state check's one pass also gives the time step's maxima and the kinetic energy: the same
// values as the passes it replaces (a max is exact; the sum is the same reduction, bitwise), and
// the fastest particle is the lowest index among equals.
TEST(StateCheck, OneSurveyGivesTheMaximaAndTheEnergy) {
  State s(1000);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.v);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.a);
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.m);
  double top_v2 = 0.0, top_a2 = 0.0;
  for (int i = 0; i < s.n; ++i) {
    v(i, 0) = std::sin(0.37 * i);
    v(i, 1) = std::cos(1.3 * i);
    a(i, 0) = 100.0 * std::sin(2.1 * i);
    a(i, 1) = -3.0 * i;
    m(i) = 1.0 + 0.01 * i;
    top_v2 = std::max(top_v2, v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1));
    top_a2 = std::max(top_a2, a(i, 0) * a(i, 0) + a(i, 1) * a(i, 1));
  }
  // two particles share the top speed: the lower index is the fastest
  v(400, 0) = v(700, 0) = 3.0;
  v(400, 1) = v(700, 1) = 0.0;
  top_v2 = 9.0;
  Kokkos::deep_copy(s.v, v);
  Kokkos::deep_copy(s.a, a);
  Kokkos::deep_copy(s.m, m);
  const Vec<2> lo{{-1.0, -1.0}}, hi{{1.0, 1.0}};
  const auto survey = state_check::survey<2>(
      state_check::Classify<2>{s.x, s.v, s.rho, lo, hi, 500.0, 2000.0}, s.a, s.m, s.n);
  EXPECT_EQ(survey.first_bad, s.n);
  EXPECT_EQ(survey.max_speed_squared, top_v2);
  EXPECT_EQ(survey.max_acceleration_squared, top_a2);
  // the survey's plain sum against the diagnostics' reproducible one (kernels/diagnostics.hpp)
  const double energy = diagnostics::totals<2>(s.x, s.v, s.m, s.n, s.n).kinetic_energy;
  EXPECT_NEAR(survey.kinetic_energy, energy, 1e-13 * energy);
  EXPECT_EQ(state_check::fastest<2>(s.v, survey.max_speed_squared, s.n), 400);
}

// Given the ids, the first bad particle and the fastest are those of lowest id, not of lowest
// index: the particles a run names are then the same on any number of ranks, whose memory
// orders differ.
TEST(StateCheck, FirstByIdWhereIdsAreGiven) {
  State s(100);
  IndexField id("id", s.n);
  Kokkos::parallel_for(
      each_particle(s.n), KOKKOS_LAMBDA(const int i) { id(i) = 99 - i; });
  s.set(s.x, 10, 0, 5.0); // id 89: out of the domain
  s.set(s.x, 60, 1, 5.0); // id 39: out too
  s.set(s.v, 20, 0, 3.0); // id 79 and id 29: the fastest, tied
  s.set(s.v, 70, 0, -3.0);
  const Vec<2> lo{{-1.0, -1.0}}, hi{{1.0, 1.0}};
  const state_check::Classify<2> why{s.x, s.v, s.rho, lo, hi, 500.0, 2000.0};
  const auto by_id = state_check::survey<2>(why, s.a, s.m, s.n, {}, id);
  EXPECT_EQ(by_id.first_bad, 60);
  EXPECT_EQ(by_id.first_bad_key, 39);
  EXPECT_EQ(state_check::survey<2>(why, s.a, s.m, s.n).first_bad, 10);
  EXPECT_EQ(state_check::fastest<2>(s.v, by_id.max_speed_squared, s.n, id), 70);
  EXPECT_EQ(state_check::fastest<2>(s.v, by_id.max_speed_squared, s.n), 20);
}

} // namespace
