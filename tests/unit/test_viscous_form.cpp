// The two forms of the viscous term (viscosity.form; README.md, "The models") on a drop
// with a free surface, at rest density (p = 0), moving in the uniform strain v = G x of the
// oscillating drop's mode 2 (G symmetric and traceless: irrotational and divergence-free). The
// Navier-Stokes stress dissipates 2 eta G:G per volume; the power of the viscous forces,
// sum_i m_i v_i . a_i, measures what each form dissipates. Inside the drop both forms vanish
// for a linear field; at the free surface the Laplacian form's missing traction halves its
// dissipation, while Monaghan's central form dissipates the whole, and nothing of a rigid
// rotation.
#include "momentum_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace tensio;

// The lattice points of a disk (or sphere) of radius per_radius dx, moving with v = G x, at
// rho0 = 1000 with mass rho0 dx^d.
template <int Dim>
Particles<Dim> strained_drop(int per_radius, double dx, const double (&g)[3][3]) {
  std::vector<double> x, v, rho, m;
  for (const auto& point : test::lattice_ball<Dim>(per_radius)) {
    const double c[3] = {point[0] * dx, point[1] * dx, point[2] * dx};
    for (int a = 0; a < Dim; ++a) {
      x.push_back(c[a]);
      double va = 0.0;
      for (int b = 0; b < Dim; ++b)
        va += g[a][b] * c[b];
      v.push_back(va);
    }
    rho.push_back(1000.0);
    m.push_back(1000.0 * std::pow(dx, Dim));
  }
  return test::particles_from<Dim>(x, v, rho, m);
}

using Strain = double[3][3];

bool symmetric(const Strain& g) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      if (g[i][j] != g[j][i])
        return false;
  return true;
}

// sum_i m_i v_i . a_i of the viscous forces alone (p = 0) over -2 eta G:G times the drop's
// volume, the Navier-Stokes stress's dissipation.
template <int Dim>
double dissipation_ratio(bool central, int per_radius, const Strain& g) {
  const double dx = 1e-4, eta = 0.003;
  Particles<Dim> p = strained_drop<Dim>(per_radius, dx, g);
  const smoothing::Kernel<smoothing::Spiky3, Dim> kernel(dx); // r_c = 3 dx
  momentum::Terms<Dim> terms;
  terms.eta = eta;
  terms.form = central ? pair_terms::ViscousForm::central : pair_terms::ViscousForm::laplacian;
  test::accelerate(p, kernel, terms, (per_radius + 4) * dx);
  const auto x = to_host("x", p.x).real;
  const auto v = to_host("v", p.v).real;
  const auto a = to_host("a", p.a).real;
  const auto m = to_host("m", p.m).real;
  double power = 0.0, volume = 0.0, largest = 0.0, deep = 0.0;
  const double depth = (per_radius - 3.5) * dx;
  for (int i = 0; i < p.n; ++i) {
    double r2 = 0.0, a2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const std::size_t k = static_cast<std::size_t>(i) * Dim + d;
      power += m[i] * v[k] * a[k];
      r2 += x[k] * x[k];
      a2 += a[k] * a[k];
    }
    volume += m[i] / 1000.0;
    largest = std::max(largest, std::sqrt(a2));
    if (std::sqrt(r2) < depth)
      deep = std::max(deep, std::sqrt(a2));
  }
  // A linear strain feels no viscous force deeper than the support: round-off against the
  // surface's.
  if (symmetric(g)) {
    EXPECT_LT(deep, 1e-9 * largest);
  }
  double gg = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      gg += g[i][j] * g[i][j];
  return power / (-2.0 * eta * gg * volume);
}

// The ratio averaged over the orientations of G: the central form's sum of (v_ij . r_ij)^2 is
// a fourth moment of the lattice, which the square (cubic) lattice makes anisotropic; the
// Laplacian form's is a second moment, isotropic on it. G along the lattice's axes and at 45
// degrees to them span the traceless strains with the weights of a uniform average: 1/2 and 1/2
// in 2D; 2/5 (diagonal) and 3/5 (off-diagonal) in 3D.
template <int Dim>
double isotropic_ratio(bool central, int per_radius) {
  const double s = 10.0; // 1/s
  const Strain along2 = {{s, 0, 0}, {0, -s, 0}, {0, 0, 0}};
  const Strain across2 = {{0, s, 0}, {s, 0, 0}, {0, 0, 0}};
  const Strain along3 = {{s, 0, 0}, {0, s, 0}, {0, 0, -2 * s}};
  const Strain across3 = {{0, s, 0}, {s, 0, 0}, {0, 0, 0}};
  const double w = Dim == 2 ? 0.5 : 0.4;
  return w * dissipation_ratio<Dim>(central, per_radius, Dim == 2 ? along2 : along3) +
         (1.0 - w) * dissipation_ratio<Dim>(central, per_radius, Dim == 2 ? across2 : across3);
}

// The central form dissipates the stress's 2 eta G:G, short by the lattice's moment (spiky3's
// gradient sums to 0.963 I on it in 2D, 0.990 I in 3D) and by the surface layer's truncation,
// which falls with R / dx (measured: 0.881, 0.923, 0.943 at R / dx = 12, 24, 48 in 2D; 0.778,
// 0.860, 0.898 at 6, 10, 14 in 3D); the Laplacian form exactly half of that at every size.
template <int Dim>
void expect_central_dissipates_twice_the_laplacian(int per_radius) {
  const double central = isotropic_ratio<Dim>(true, per_radius);
  const double laplacian = isotropic_ratio<Dim>(false, per_radius);
  EXPECT_GT(central, 0.88);
  EXPECT_LT(central, 1.0);
  EXPECT_NEAR(central / laplacian, 2.0, 0.01)
      << "central " << central << ", laplacian " << laplacian;
}

TEST(ViscousForm, CentralDissipatesTheStressOfAStrainedDropLaplacianHalf2D) {
  expect_central_dissipates_twice_the_laplacian<2>(24);
}
TEST(ViscousForm, CentralDissipatesTheStressOfAStrainedDropLaplacianHalf3D) {
  expect_central_dissipates_twice_the_laplacian<3>(14);
}

// A rigid rotation, v = Omega x r, dissipates nothing in the Navier-Stokes stress. The central
// form's pair terms vanish with v_ij . r_ij = 0; the Laplacian form damps the rotation as
// strongly as a strain of the same |G| (and so does not conserve angular momentum).
TEST(ViscousForm, OnlyTheCentralFormLetsARigidRotationBe) {
  const double s = 10.0;
  const Strain rotation = {{0, -s, 0}, {s, 0, 0}, {0, 0, 0}};
  EXPECT_LT(std::fabs(dissipation_ratio<2>(true, 24, rotation)), 1e-12);
  EXPECT_LT(std::fabs(dissipation_ratio<3>(true, 10, rotation)), 1e-12);
  EXPECT_GT(dissipation_ratio<2>(false, 24, rotation), 0.4);
  EXPECT_GT(dissipation_ratio<3>(false, 10, rotation), 0.4);
}

} // namespace
