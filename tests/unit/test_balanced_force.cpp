// The balanced surface force (surface_tension.force = "balanced", kernels/surface_force.hpp): a
// uniform pressure sigma kappa meets it with its exact opposite at every particle of a jittered
// drop of uneven masses and densities, whatever the reference pressure; its curvature is the
// band's Shepard average; the scene reader and the plan give it no delta; the equation of state's
// background pressure is its reference pressure.
#include "core/host_fields.hpp"
#include "core/plan.hpp"
#include "core/reference_pressure.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/surface_force.hpp"
#include "momentum_fixture.hpp"
#include "scene/initial_state.hpp"
#include "scene/resolved.hpp"
#include "scene_fixture.hpp"
#include "setup_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace tensio;

constexpr double sigma = 0.072;

// A disk (sphere) of radius 6 dx (4 dx) from the lattice, jittered by 0.2 dx, with masses within
// 10 % of rho0 dx^d and densities from `density` to `density` + `spread` (seeded).
template <int Dim>
Particles<Dim> jittered_drop(double dx, double density, double spread) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), unit(0.0, 1.0);
  const int per_radius = Dim == 2 ? 6 : 4;
  std::vector<double> x, v, rho, m;
  for (const auto& c : test::lattice_ball<Dim>(per_radius)) {
    for (int d = 0; d < Dim; ++d) {
      x.push_back(c[d] * dx + jitter(gen));
      v.push_back(0.0);
    }
    rho.push_back(density + spread * unit(gen));
    m.push_back(1000.0 * std::pow(dx, Dim) * (0.9 + 0.2 * unit(gen)));
  }
  Particles<Dim> p = test::particles_from<Dim>(x, v, rho, m);
  p.allocate_derived({{"p", FieldKind::scalar},
                      {"volume", FieldKind::scalar},
                      {"curvature", FieldKind::scalar},
                      {"band", FieldKind::index}});
  return p;
}

struct Accelerations {
  std::vector<double> pressure_only; // the pressure term alone
  std::vector<double> total;         // with the balanced force
};

// The pressure term with p_ref, then the balanced force with the curvature `kappa` on the particles
// that `band` marks, averaged over the band particles that `averaged` marks (every band particle
// where it is empty; host arrays by particle index after binning).
template <int Dim>
Accelerations accelerations(Particles<Dim>& p, double dx, double p_ref,
                            const std::vector<double>& kappa, const std::vector<int>& band,
                            const std::vector<int>& averaged = {}) {
  const smoothing::Kernel<smoothing::Spiky3, Dim> kernel(dx); // r_c = 3 dx
  momentum::Terms<Dim> terms;
  terms.reference_pressure = p_ref;
  const NeighborGrid<Dim> grid = test::accelerate(p, kernel, terms, 20 * dx);
  Accelerations out;
  out.pressure_only = to_host("a", p.a).real;
  from_host(HostField{"curvature", 1, false, kappa, {}}, p.scalar("curvature"));
  from_host(HostField{"band", 1, true, {}, band}, p.index("band"));
  IndexField averaged_set = p.index("band");
  if (!averaged.empty()) {
    averaged_set = IndexField("averaged", p.n);
    from_host(HostField{"averaged", 1, true, {}, averaged}, averaged_set);
  }
  surface_force::add_balanced_csf_acceleration(grid.neighbors(), kernel, sigma, p_ref, p.x,
                                               p.scalar("curvature"), p.index("band"), averaged_set,
                                               p.m, p.scalar("volume"), p.a, p.n);
  out.total = to_host("a", p.a).real;
  return out;
}

// rho uniform, so that p is one value P; kappa = P / sigma on every particle: the pressure term,
// large where the support is cut and on the jittered interior, is cancelled at every particle.
template <int Dim>
void expect_uniform_pressure_balanced(double p_ref_over_p) {
  const double dx = 1e-4;
  Particles<Dim> p = jittered_drop<Dim>(dx, 1010.0, 0.0);
  const double P = 1000.0 * 25.0 / 7.0 * (std::pow(1.010, 7.0) - 1.0); // Tait, c0 = 5, gamma 7
  const std::vector<double> kappa(p.n, P / sigma);
  const std::vector<int> band(p.n, 1);
  const Accelerations a = accelerations(p, dx, p_ref_over_p * P, kappa, band);
  double largest = 0.0, residual = 0.0;
  for (std::size_t k = 0; k < a.total.size(); ++k) {
    largest = std::max(largest, std::fabs(a.pressure_only[k]));
    residual = std::max(residual, std::fabs(a.total[k]));
  }
  EXPECT_GT(largest, 1.0) << "the pressure term alone accelerates the drop's edge (m/s^2)";
  EXPECT_LT(residual, 1e-12 * P / (1000.0 * dx)) << "of the pressure term's " << largest;
}

TEST(BalancedForce, UniformLaplacePressureIsInBalanceAtEveryParticle2D) {
  expect_uniform_pressure_balanced<2>(0.0);
  expect_uniform_pressure_balanced<2>(0.8);
}
TEST(BalancedForce, UniformLaplacePressureIsInBalanceAtEveryParticle3D) {
  expect_uniform_pressure_balanced<3>(0.0);
  expect_uniform_pressure_balanced<3>(1.3);
}

// With a curvature that varies, the force on band particle i is (sigma kappa_bar_i - p_ref)
// sum_j (V_i^2 + V_j^2) grad W_ij / m_i, kappa_bar_i = sum_{j in band and S, j = i too} V_j W_ij
// kappa_j / sum V_j W_ij (kernels/surface_force.hpp), S the band itself or a set of surface
// particles, and kappa_i itself where S has no band particle in i's support: checked against
// the same sums on the host; particles outside the band get nothing.
void expect_shepard_averaged_curvature(bool surface_set) {
  constexpr int Dim = 2;
  const double dx = 1e-4, p_ref = 30.0;
  Particles<Dim> p = jittered_drop<Dim>(dx, 1000.0, 40.0);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> spread(0.5, 1.5);
  std::vector<double> kappa(p.n);
  std::vector<int> band(p.n), averaged(p.n);
  for (int i = 0; i < p.n; ++i) {
    kappa[i] = 588.0 * spread(gen);
    band[i] = i % 3 != 0;
    averaged[i] = surface_set ? i % 7 == 1 || i == 0 : band[i];
  }
  // kappa, band and S are indexed after binning; the draws above are as good in any order.
  // Particle 0 is in S but not in the band, so it must not be averaged.
  const Accelerations a = accelerations(p, dx, p_ref, kappa, band, averaged);
  const auto x = to_host("x", p.x).real;
  const auto m = to_host("m", p.m).real;
  const auto rho = to_host("rho", p.rho).real;
  const smoothing::Kernel<smoothing::Spiky3, Dim> kernel(dx);
  int checked = 0, own = 0;
  for (int i = 0; i < p.n; ++i) {
    double sum[Dim] = {0.0, 0.0};
    const double vi = m[i] / rho[i];
    const bool in_s = band[i] != 0 && averaged[i] != 0;
    double weighted = in_s ? kernel.value(0.0) * vi * kappa[i] : 0.0;
    double weight = in_s ? kernel.value(0.0) * vi : 0.0;
    for (int j = 0; j < p.n; ++j) {
      if (j == i)
        continue;
      const double rx = x[2 * i] - x[2 * j], ry = x[2 * i + 1] - x[2 * j + 1];
      const double r = std::hypot(rx, ry);
      if (!(r < kernel.support_radius))
        continue;
      const double vj = m[j] / rho[j];
      const double f = (vi * vi + vj * vj) * kernel.derivative(r) / r;
      sum[0] += f * rx;
      sum[1] += f * ry;
      if (band[j] != 0 && averaged[j] != 0) {
        weighted += kernel.value(r) * vj * kappa[j];
        weight += kernel.value(r) * vj;
      }
    }
    const double kappa_bar = weight > 0.0 ? weighted / weight : kappa[i];
    const double scale = band[i] != 0 ? (sigma * kappa_bar - p_ref) / m[i] : 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double force = a.total[2 * i + d] - a.pressure_only[2 * i + d];
      EXPECT_NEAR(force, scale * sum[d],
                  1e-9 * std::fabs(scale) * (std::fabs(sum[0]) + std::fabs(sum[1])) + 1e-12)
          << "particle " << i << " component " << d;
    }
    checked += band[i] != 0;
    own += band[i] != 0 && weight == 0.0;
  }
  EXPECT_GT(checked, 50);
  if (surface_set) {
    EXPECT_GT(checked - own, 50) << "most band particles average a set S that is not the band";
    EXPECT_GT(own, 0) << "some band particles have no particle of S in their support";
  }
}

TEST(BalancedForce, TakesTheBandsShepardAveragedCurvature) {
  expect_shepard_averaged_curvature(false);
}
TEST(BalancedForce, TakesTheSurfaceParticlesShepardAveragedCurvature) {
  expect_shepard_averaged_curvature(true);
}

const std::string disk = "[case]\ndimension = 2\nreference = \"laplace\"\n[geometry]\nshape = "
                         "\"disk\"\nradius = 1.0e-3\ndx = 1.0e-4\n[run]\nt_end = 1.0\n";
const std::string custom = "[fluid]\nsigma = 0.072\n[surface_tension]\nmethod = \"custom\"\n"
                           "normals = \"color_gradient_corrected\"\ncurvature = \"sirotkin\"\n"
                           "band = \"transition\"\nforce = \"balanced\"\n";

// The balanced force takes the pressure operator's sum in place of a delta: the plan has no delta
// stage or field and keeps the curvature; a delta, lambda or its normalisation, or walls (whose
// contact angle acts on a delta), are refused, naming the keys.
TEST(BalancedForce, RunsNoDeltaStageAndRefusesTheDeltasKeys) {
  const Scene s = test::scene_from_text("balanced", disk + custom);
  EXPECT_EQ(s.surface_tension.force, "balanced");
  const Plan plan = make_plan(s);
  EXPECT_FALSE(plan.has_stage(StageId::surface_delta));
  EXPECT_FALSE(plan.has_field("delta"));
  EXPECT_TRUE(plan.has_stage(StageId::curvature));
  EXPECT_NE(plan.describe().find("balanced CSF"), std::string::npos) << plan.describe();
  for (const char* key : {"surface_tension.delta=gradient", "surface_tension.coefficient=3",
                          "surface_tension.normalise_delta=true"}) {
    const std::string k = std::string(key).substr(0, std::string(key).find('='));
    test::expect_refused("balanced_delta", disk + custom, {key}, k + " and surface_tension.force");
  }
  test::expect_refused("balanced_walls", disk + custom,
                       {"walls.type=box", "walls.min=[-2e-3, -2e-3]", "walls.max=[2e-3, 2e-3]",
                        "walls.contact_angle=90"},
                       "walls.type and surface_tension.force");
}

// surface_tension.balanced_curvature = "surface": the plan's force reads the surface flags (so that
// several ranks refresh them in the halo) and says whose average it takes; the key is refused
// with another force, and with a band not made from the surface set, naming the keys.
TEST(BalancedForce, AveragesTheSurfaceParticlesCurvatureWhereAsked) {
  const auto force_stage = [](const Plan& plan) {
    return *std::find_if(plan.step.begin(), plan.step.end(),
                         [](const Stage& s) { return s.id == StageId::surface_force; });
  };
  const Stage band = force_stage(make_plan(test::scene_from_text("balanced", disk + custom)));
  EXPECT_EQ(band.reads, (std::vector<std::string>{"curvature", "volume", "band"}));
  EXPECT_NE(band.detail.find("the band's Shepard average"), std::string::npos) << band.detail;
  const Scene s = test::scene_from_text("balanced_surface", disk + custom,
                                        {"surface_tension.balanced_curvature=surface"});
  EXPECT_EQ(s.surface_tension.balanced_curvature, "surface");
  const Stage surface = force_stage(make_plan(s));
  EXPECT_EQ(surface.reads, (std::vector<std::string>{"curvature", "volume", "band", "surface"}));
  EXPECT_NE(surface.detail.find("the surface particles' Shepard average"), std::string::npos)
      << surface.detail;
  EXPECT_NE(to_text(state_keys(s)).find("surface_tension.balanced_curvature = surface"),
            std::string::npos);
  test::expect_refused("balanced_curvature_csf", disk + custom,
                       {"surface_tension.force=csf", "surface_tension.delta=gradient",
                        "surface_tension.balanced_curvature=band"},
                       "surface_tension.balanced_curvature and surface_tension.force");
  for (const char* band : {"surface_tension.band=filter", "surface_tension.band=surface"})
    test::expect_refused("balanced_curvature_band", disk + custom,
                         {band, "surface_tension.balanced_curvature=surface"},
                         "surface_tension.balanced_curvature and surface_tension.band");
  test::expect_refused(
      "balanced_curvature_no_detection", disk + custom,
      {"surface_tension.detection=none", "surface_tension.balanced_curvature=surface"},
      "surface_tension.balanced_curvature and surface_tension.detection");
}

// The simulation hands the force the set the scene names: on a drop at its Laplace pressure the
// surface particles' average and the band's give the band different accelerations after the
// setup's forces.
TEST(BalancedForce, TheSimulationAveragesTheSetTheSceneNames) {
  const std::vector<std::string> laplace = {"geometry.lattice=concentric",
                                            "geometry.initial_pressure=laplace", "fluid.c0=2.0"};
  std::vector<std::string> surface = laplace;
  surface.push_back("surface_tension.balanced_curvature=surface");
  const auto accelerations = [](const std::vector<std::string>& keys) {
    const Scene scene = test::scene_from_text("balanced_set", disk + custom, keys);
    return find_field(test::after_setup<2>(scene, make_initial_state(scene)), "a")->real;
  };
  const std::vector<double> band = accelerations(laplace), by_surface = accelerations(surface);
  ASSERT_EQ(band.size(), by_surface.size());
  double largest = 0.0, difference = 0.0;
  for (std::size_t k = 0; k < band.size(); ++k) {
    largest = std::max(largest, std::fabs(band[k]));
    difference = std::max(difference, std::fabs(by_surface[k] - band[k]));
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_GT(difference, 1e-3 * largest);
}

// The equation of state with a background pressure p_b: p = p_b at rho0, its density inverts its
// pressure, and the floor of a liquid without tension holds p >= p_b.
TEST(BalancedForce, TaitWithABackgroundPressure) {
  equation_of_state::Tait eos{1000.0, 2.0, 7.0, -1e300, 42.0};
  EXPECT_EQ(eos.pressure(1000.0), 42.0);
  EXPECT_EQ(eos.density(42.0), 1000.0);
  for (double p : {-10.0, 0.0, 60.0, 400.0})
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (1.0 + std::fabs(p)));
  eos.p_min = 0.0;
  EXPECT_EQ(eos.pressure(990.0), 42.0);
  EXPECT_GT(eos.pressure(1001.0), 42.0);
}

// The first density of every particle (host arrays of the state after set-up).
std::vector<double> start_densities(const Scene& scene) {
  return find_field(test::after_setup<2>(scene, make_initial_state(scene)), "rho")->real;
}

// The liquid is at rho0 at its reference pressure: a drop started at its Laplace pressure under
// the balanced force starts at rho0, so that its volumes m / rho0 fill the disk, while with
// method A's force (no background) the same start compresses it to the Tait density of sigma / R.
TEST(BalancedForce, ADropAtItsLaplacePressureIsAtRho0) {
  const std::vector<std::string> laplace = {"geometry.lattice=concentric",
                                            "geometry.initial_pressure=laplace", "fluid.c0=2.0"};
  const Scene balanced = test::scene_from_text("balanced_start", disk + custom, laplace);
  const double p_ref = laplace_reference_pressure(balanced);
  EXPECT_NEAR(p_ref, 0.072 / 1.0e-3, 1e-12 * p_ref);
  for (double rho : start_densities(balanced))
    ASSERT_NEAR(rho, 1000.0, 1e-12 * 1000.0);
  std::vector<std::string> method_a = laplace;
  method_a.push_back("surface_tension.force=csf");
  method_a.push_back("surface_tension.delta=gradient");
  const Scene a = test::scene_from_text("csf_start", disk + custom, method_a);
  const equation_of_state::Tait tait{1000.0, 2.0, 7.0};
  for (double rho : start_densities(a))
    ASSERT_EQ(rho, tait.density(0.072 / 1.0e-3));
  EXPECT_GT(tait.density(0.072 / 1.0e-3), 1000.0 * (1.0 + 0.5 * 72.0 / 4000.0));
}

} // namespace
