// The interface models pinned by exact properties: the corrected gradient, detection on a
// lattice disk (with and without an interior hole), curvature with prescribed normals and the
// sign convention, the kernel delta across a flat surface, Ordoubadi images on a flat surface.
#include "core/host_fields.hpp"
#include "core/interface_stages.hpp"
#include "core/neighbor_grid.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/shifting.hpp"
#include "scene/initial_state.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace tensio;
using Spiky = smoothing::Spiky3;

// Lattice particles of a scene, binned, with m = rho0 dx^d and rho = rho0.
template <int Dim>
struct Body {
  Scene scene;
  Particles<Dim> p;
  smoothing::Kernel<Spiky, Dim> kernel;
  NeighborGrid<Dim> grid;
  PairKernel pairs;
  InterfaceModel model;

  static Vec<Dim> corner(const Scene& s, bool upper) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d)
      v[d] = upper ? s.domain_max[d] : s.domain_min[d];
    return v;
  }
  explicit Body(const Scene& s)
      : scene(s), kernel(s.h), grid(corner(s, false), corner(s, true), s.support_radius),
        model(interface_parameters(s)) {
    const InitialState initial = make_initial_state(s);
    p.allocate_state(initial.count);
    from_host(HostField{"x", Dim, false, initial.x, {}}, p.x);
    Kokkos::deep_copy(p.m, s.rho0 * std::pow(s.dx, Dim));
    Kokkos::deep_copy(p.rho, s.rho0);
    number_particles(p.id, p.n);
    bin();
    p.allocate_derived({{"volume", FieldKind::scalar},
                        {"colour", FieldKind::scalar},
                        {"surface", FieldKind::index},
                        {"candidate", FieldKind::index},
                        {"near_surface", FieldKind::index},
                        {"cover", FieldKind::vector},
                        {"correction", FieldKind::matrix},
                        {"normal", FieldKind::vector},
                        {"nhat", FieldKind::vector},
                        {"band", FieldKind::index},
                        {"curvature", FieldKind::scalar},
                        {"delta", FieldKind::scalar}});
    equation_of_state::volumes(p.m, p.rho, p.scalar("volume"), p.n);
    colour::smoothed_colour(grid.neighbors(), pairs, kernel, p.scalar("volume"), p.scalar("colour"),
                            p.n);
  }
  // sorts the particles, builds their list and its pairs' kernel
  void bin() {
    grid.bin(p);
    pair_kernel::values(grid.neighbors(), kernel, p.x, true, pairs, p.n);
  }
  std::vector<double> positions() { return to_host("x", p.x).real; }
  std::vector<int> detect(DetectionMethod method) {
    detect_surface<Dim>(method, model, grid.neighbors(), p.x, walls::WallSet<Dim>(),
                        p.scalar("colour"), p.index("candidate"), p.index("surface"),
                        p.vector("cover"), p.n);
    return to_host("surface", p.index("surface")).integer;
  }
  // on the particles of where (every particle where it is empty)
  void correct(const IndexField& where = IndexField()) {
    EXPECT_EQ(correction::inverse_correction_matrix(grid.neighbors(), pairs, p.x,
                                                    p.scalar("volume"), p.matrix("correction"),
                                                    model.min_det, where, p.n),
              0);
  }
  void normals(normals::Scheme scheme, double epsilon, const IndexField& where = IndexField()) {
    compute_normals(scheme, grid.neighbors(), pairs, kernel,
                    normals::Inputs<Dim>{p.x, p.scalar("volume"), p.scalar("colour"),
                                         p.matrix("correction"), p.index("surface"),
                                         p.vector("cover"), where},
                    epsilon, {p.vector("normal"), p.vector("nhat")}, p.n);
  }
};

std::string disk_scene(int dim, double radius, double dx, double support,
                       double hole_radius = 0.0) {
  std::ostringstream s;
  s << "[case]\ndimension = " << dim << "\nreference = \"static_disk\"\n[geometry]\nshape = \""
    << (dim == 2 ? "disk" : "sphere") << "\"\nradius = " << radius << "\ndx = " << dx << "\n";
  if (hole_radius > 0.0)
    s << "hole_radius = " << hole_radius << "\n";
  s << "[kernel]\nsupport_over_dx = " << support << "\n[run]\nintegrate = false\n";
  return s.str();
}

double radius_of(const std::vector<double>& x, int i, int dim) {
  double r2 = 0.0;
  for (int d = 0; d < dim; ++d)
    r2 += x[static_cast<std::size_t>(i) * dim + d] * x[static_cast<std::size_t>(i) * dim + d];
  return std::sqrt(r2);
}

// sum_j V_j (f_j - f_i) L_i^-1 grad W_ij = g for f = a + g . r, at every particle: the
// corrected colour gradient of a linear "colour" with no filter.
template <int Dim>
void expect_exact_corrected_gradient(double support) {
  Body<Dim> body(test::scene_from_text("linear", disk_scene(Dim, 1.2e-3, 1e-4, support)));
  auto& p = body.p;
  const double g[3] = {3.0e3, -1.7e3, 0.9e3}, a = 0.25;
  const auto x = p.x;
  const auto f = p.scalar("colour");
  Kokkos::parallel_for(
      "test::linear_field", each_particle(p.n), KOKKOS_LAMBDA(const int i) {
        double v = a;
        for (int d = 0; d < Dim; ++d)
          v += g[d] * x(i, d);
        f(i) = v;
      });
  body.correct();
  body.normals(normals::Scheme::color_gradient_corrected, 0.0);
  const auto n = to_host("normal", p.vector("normal")).real;
  double scale = 0.0;
  for (int d = 0; d < Dim; ++d)
    scale += g[d] * g[d];
  scale = std::sqrt(scale);
  for (int i = 0; i < p.n; ++i)
    for (int d = 0; d < Dim; ++d)
      ASSERT_NEAR(n[static_cast<std::size_t>(i) * Dim + d], g[d], 1e-10 * scale)
          << "particle " << i << ", component " << d;
}

TEST(CorrectionMatrix, LinearFieldGradientIsExactEverywhere2D) {
  expect_exact_corrected_gradient<2>(3.0);
  expect_exact_corrected_gradient<2>(4.5);
}
TEST(CorrectionMatrix, LinearFieldGradientIsExactEverywhere3D) {
  expect_exact_corrected_gradient<3>(3.0);
}

// Every method flags the outer ring of the lattice disk (the particles with a face neighbour
// site outside the disk) and nothing deeper than r_c. (Kernel summation at r_c = 3 dx leaves the
// particles whose only empty neighbour site is diagonal: their colour is 0.99, above 0.9,
// because the bulk colour of spiky3 on the lattice is 1.08.)
template <int Dim>
void expect_outer_ring(double support) {
  const double R = Dim == 2 ? 3e-3 : 1.2e-3, dx = 1e-4;
  Body<Dim> body(test::scene_from_text("ring", disk_scene(Dim, R, dx, support)));
  const auto x = body.positions();
  std::vector<bool> ring(body.p.n);
  for (int i = 0; i < body.p.n; ++i)
    for (int d = 0; d < Dim; ++d) {
      // the face neighbour site outward along d (positions are (k + 1/2) dx)
      double r2 = 0.0;
      for (int c = 0; c < Dim; ++c) {
        double u = x[static_cast<std::size_t>(i) * Dim + c];
        if (c == d)
          u += u > 0.0 ? dx : -dx;
        r2 += u * u;
      }
      ring[i] = ring[i] || r2 >= R * R;
    }
  for (auto method : {DetectionMethod::kernel_summation, DetectionMethod::cover_vector,
                      DetectionMethod::disk_sectors, DetectionMethod::combined}) {
    const auto surface = body.detect(method);
    int outer = 0;
    for (int i = 0; i < body.p.n; ++i) {
      const double r = radius_of(x, i, Dim);
      if (ring[i]) {
        ++outer;
        EXPECT_EQ(surface[i], 1) << "method " << static_cast<int>(method) << ", r/R " << r / R;
      }
      if (r < R - support * dx) {
        EXPECT_EQ(surface[i], 0) << "method " << static_cast<int>(method) << ", r/R " << r / R;
      }
    }
    EXPECT_GT(outer, 10);
  }
}

TEST(Detection, EveryMethodFlagsTheOuterRing2D) {
  expect_outer_ring<2>(3.0);
  expect_outer_ring<2>(4.5);
}
TEST(Detection, EveryMethodFlagsTheOuterRing3D) {
  expect_outer_ring<3>(3.0);
}

// Surface flags within 1.5 mm of the centre of a 3 mm disk with a hole of hole_dx * dx.
std::vector<int> flags_near_hole(double support, double hole_dx) {
  Body<2> body(test::scene_from_text("hole", disk_scene(2, 3e-3, 1e-4, support, hole_dx * 1e-4)));
  const auto x = body.positions();
  std::vector<int> counts;
  for (auto method : {DetectionMethod::kernel_summation, DetectionMethod::cover_vector,
                      DetectionMethod::disk_sectors}) {
    const auto surface = body.detect(method);
    int near = 0;
    for (int i = 0; i < body.p.n; ++i)
      near += radius_of(x, i, 2) < 1.5e-3 && surface[i] == 1;
    counts.push_back(near);
  }
  return counts;
}

// The paper's figure 1: kernel summation flags an interior cavity as free surface, the cover
// vector and the disk sectors do not. That holds at r_c = 4.5 dx for a hole of 4 particles. At
// r_c = 3 dx it is the other way round: the bulk colour of spiky3 on the lattice is 1.08, so the
// hole's neighbours keep c > 0.9, while the far side of the hole lies 3 dx = r_c away, outside
// the support, so cones and sectors towards the hole are empty.
TEST(Detection, InteriorHoleOfFourParticles) {
  const auto wide = flags_near_hole(4.5, 0.8);
  EXPECT_GT(wide[0], 0) << "kernel summation flags the hole at r_c = 4.5 dx";
  EXPECT_EQ(wide[1], 0) << "cover vector ignores the hole at r_c = 4.5 dx";
  EXPECT_EQ(wide[2], 0) << "disk sectors ignore the hole at r_c = 4.5 dx";
  const auto narrow = flags_near_hole(3.0, 0.8);
  EXPECT_EQ(narrow[0], 0) << "kernel summation misses the hole at r_c = 3 dx";
  EXPECT_GT(narrow[1], 0) << "cover vector flags the hole at r_c = 3 dx";
  EXPECT_GT(narrow[2], 0) << "disk sectors flag the hole at r_c = 3 dx";
  // a hole wider than the support is a free surface for every method
  for (int count : flags_near_hole(3.0, 2.2))
    EXPECT_GE(count, 12);
}

// Prescribed outward normals on a large disk (R = 100 dx): in the bulk every formula gives
// 1/r. Sirotkin's and Adami's are consistent on the lattice at any support; Morris's
// normalisation sum_j V_j W_ij is itself a lattice sum (1.08 for spiky3 at h = dx), so it is
// consistent only once the support holds enough neighbours: measured bias 11 % at r_c = 3 dx,
// 1.5 % at 6 dx; at 9 dx it is within 1 %.
double bulk_curvature_error(curvature::Formula formula, double support) {
  const double R = 1e-2, dx = 1e-4;
  Body<2> body(test::scene_from_text("bulk", disk_scene(2, R, dx, support)));
  auto& p = body.p;
  const auto x = p.x;
  const auto nhat = p.vector("nhat");
  const auto band = p.index("band");
  Kokkos::parallel_for(
      "test::prescribed", each_particle(p.n), KOKKOS_LAMBDA(const int i) {
        const double r = compat::sqrt(x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1));
        nhat(i, 0) = x(i, 0) / r;
        nhat(i, 1) = x(i, 1) / r;
        band(i) = 1;
      });
  body.correct();
  compute_curvature(formula, body.grid.neighbors(), body.pairs, body.kernel, p.x,
                    p.scalar("volume"), nhat, band, p.matrix("correction"), p.index("surface"),
                    body.scene.dx, p.scalar("curvature"), body.model.min_det, p.n);
  const auto k = to_host("curvature", p.scalar("curvature")).real;
  const auto xs = body.positions();
  double worst = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const double r = radius_of(xs, i, 2);
    if (r > 0.5 * R && r < 0.8 * R) {
      EXPECT_GT(k[i], 0.0) << "kappa > 0 on a convex drop";
      worst = std::max(worst, std::fabs(k[i] * r - 1.0));
    }
  }
  return worst;
}

TEST(Curvature, PrescribedNormalsGiveOneOverRInTheBulk) {
  using F = curvature::Formula;
  for (double support : {3.0, 4.5, 9.0}) {
    EXPECT_LT(bulk_curvature_error(F::sirotkin, support), 0.01) << "r_c/dx " << support;
    EXPECT_LT(bulk_curvature_error(F::adami, support), 0.01) << "r_c/dx " << support;
  }
  EXPECT_LT(bulk_curvature_error(F::morris, 9.0), 0.01);
  EXPECT_GT(bulk_curvature_error(F::morris, 3.0), 0.05) << "the documented bias at 3 dx";
}

// nhat = r_hat (outward) and n = -r_hat / dx on every particle of a disk about the origin.
void prescribe_radial_normals(const VectorField<2>& x, const VectorField<2>& nhat,
                              const VectorField<2>& normal, double dx, int n) {
  Kokkos::parallel_for(
      "test::prescribed", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const double r = compat::sqrt(x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1));
        for (int d = 0; d < 2; ++d) {
          nhat(i, d) = x(i, d) / r;
          normal(i, d) = -nhat(i, d) / dx;
        }
      });
}

// nhat = A r + b (not a unit field: the formulas take any vector field) on a band that ends
// inside the liquid, the particles with x > 0. sirotkin_band's divergence is trace A at every
// band particle, those at the band's edge included; eq. 18's L_i, built over every neighbour,
// is not consistent with a sum over the band only, and misses it at the edge.
constexpr double linear_A[2][2] = {{2.0e3, 0.7e3}, {-0.4e3, 1.1e3}}, linear_b[2] = {0.3, -0.2};

// nhat = A r + b everywhere, the band x > 0.
void linear_normal_on_a_half_band(const VectorField<2>& x, const VectorField<2>& nhat,
                                  const IndexField& band, int n) {
  // scalars, captured by value (device code does not read the host's arrays)
  const double a00 = linear_A[0][0], a01 = linear_A[0][1], a10 = linear_A[1][0],
               a11 = linear_A[1][1], b0 = linear_b[0], b1 = linear_b[1];
  Kokkos::parallel_for(
      "test::linear_normal", each_particle(n), KOKKOS_LAMBDA(const int i) {
        nhat(i, 0) = b0 + a00 * x(i, 0) + a01 * x(i, 1);
        nhat(i, 1) = b1 + a10 * x(i, 0) + a11 * x(i, 1);
        band(i) = x(i, 0) > 0.0 ? 1 : 0;
      });
}

// kappa_i = 1 / r_i, the curvature of the circle about the origin through each particle.
void circle_curvature(const VectorField<2>& x, const ScalarField& kappa, int n) {
  Kokkos::parallel_for(
      "test::exact_curvature", each_particle(n), KOKKOS_LAMBDA(const int i) {
        kappa(i) = 1.0 / compat::sqrt(x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1));
      });
}

TEST(Curvature, BandCorrectionMatrixIsExactForALinearNormalUpToTheBandsEdge) {
  const double dx = 1e-4, support = 3.0;
  Body<2> body(test::scene_from_text("band_edge", disk_scene(2, 2e-3, dx, support)));
  auto& p = body.p;
  const auto nhat = p.vector("nhat");
  const auto band = p.index("band");
  linear_normal_on_a_half_band(p.x, nhat, band, p.n);
  body.correct();
  const auto curvature_of = [&](curvature::Formula formula) {
    compute_curvature(formula, body.grid.neighbors(), body.pairs, body.kernel, p.x,
                      p.scalar("volume"), nhat, band, p.matrix("correction"), p.index("surface"),
                      body.scene.dx, p.scalar("curvature"), body.model.min_det, p.n);
    return to_host("curvature", p.scalar("curvature")).real;
  };
  const auto band_corrected = curvature_of(curvature::Formula::sirotkin_band);
  const auto eq18 = curvature_of(curvature::Formula::sirotkin);
  const auto xs = body.positions();
  const double trace = linear_A[0][0] + linear_A[1][1];
  double worst_band = 0.0, worst_eq18_edge = 0.0;
  int edge = 0;
  for (int i = 0; i < p.n; ++i) {
    if (xs[2 * i] <= 0.0 || radius_of(xs, i, 2) > 2e-3 - support * dx)
      continue; // outside the band, or near the drop's own surface
    worst_band = std::max(worst_band, std::fabs(band_corrected[i] / trace - 1.0));
    if (xs[2 * i] < dx) {
      worst_eq18_edge = std::max(worst_eq18_edge, std::fabs(eq18[i] / trace - 1.0));
      ++edge;
    }
  }
  EXPECT_GT(edge, 10);
  EXPECT_LT(worst_band, 1e-10);
  EXPECT_GT(worst_eq18_edge, 0.2) << "eq. 18 at the band's edge";
}

// near_surface flags the particles within r_c of a surface particle (checked against every pair).
// The correction matrix and the normals computed on those only are those computed everywhere, bit
// for bit, there, and they give the same band; elsewhere the normals are zero and the matrix is
// the identity. Without the filter (epsilon 0) the deeper particles have normals too, which the
// band never held: the colour's deficit reaches 2 r_c in. (With the paper's epsilon, on this
// lattice, they are filtered out.)
template <int Dim>
void expect_the_band_from_its_candidates_only(double radius) {
  Body<Dim> body(test::scene_from_text("candidates", disk_scene(Dim, radius, 1e-4, 3.0),
                                       {"geometry.lattice=concentric"}));
  auto& p = body.p;
  const auto surface = body.detect(DetectionMethod::kernel_summation);
  const auto near = p.index("near_surface");
  normals::near_surface<Dim>(body.grid.neighbors(), p.x, p.index("surface"), near, p.n);
  const auto band_of_normals = [&]() {
    normals::band<Dim>(p.vector("nhat"), near, p.index("band"), p.n);
    return to_host("band", p.index("band")).integer;
  };
  const auto correction_on_host = [&]() {
    const auto mirror = Kokkos::create_mirror_view(p.matrix("correction"));
    Kokkos::deep_copy(mirror, p.matrix("correction"));
    std::vector<double> flat;
    for (int i = 0; i < p.n; ++i)
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b)
          flat.push_back(mirror(i, a, b));
    return flat;
  };
  const auto scheme = normals::Scheme::color_gradient_corrected;
  body.correct();
  const auto all_correction = correction_on_host();
  body.normals(scheme, 0.0);
  const auto all_normal = to_host("normal", p.vector("normal")).real;
  const auto all_band = band_of_normals();
  body.correct(near);
  const auto correction = correction_on_host();
  body.normals(scheme, 0.0, near);
  const auto normal = to_host("normal", p.vector("normal")).real;
  const auto is_near = to_host("near_surface", near).integer;
  EXPECT_EQ(band_of_normals(), all_band);
  // near_surface against every pair: a surface particle closer than r_c
  const auto xs = body.positions();
  const double rc2 = body.scene.support_radius * body.scene.support_radius;
  for (int i = 0; i < p.n; ++i) {
    bool expected = false;
    for (int j = 0; j < p.n && !expected; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double dd =
            xs[static_cast<std::size_t>(i) * Dim + d] - xs[static_cast<std::size_t>(j) * Dim + d];
        r2 += dd * dd;
      }
      expected = surface[static_cast<std::size_t>(j)] != 0 && r2 < rc2;
    }
    ASSERT_EQ(is_near[static_cast<std::size_t>(i)], expected ? 1 : 0) << "particle " << i;
  }
  int candidates = 0, kept_deeper = 0;
  for (int i = 0; i < p.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (surface[k] != 0) {
      ASSERT_EQ(is_near[k], 1) << "surface particle " << i;
    }
    candidates += is_near[k];
    bool kept = false;
    for (int d = 0; d < Dim; ++d) {
      const double full = all_normal[k * Dim + d];
      kept = kept || full != 0.0;
      ASSERT_EQ(normal[k * Dim + d], is_near[k] != 0 ? full : 0.0) << "particle " << i;
    }
    kept_deeper += kept && is_near[k] == 0 ? 1 : 0;
    for (int e = 0; e < Dim * Dim; ++e) {
      const double identity = e % (Dim + 1) == 0 ? 1.0 : 0.0;
      ASSERT_EQ(correction[k * Dim * Dim + e],
                is_near[k] != 0 ? all_correction[k * Dim * Dim + e] : identity)
          << "particle " << i;
    }
  }
  EXPECT_LT(candidates, p.n);
  EXPECT_GT(kept_deeper, 0);
}

TEST(Band, FromItsCandidatesOnlyAsFromEveryParticle2D) {
  expect_the_band_from_its_candidates_only<2>(3.0e-3);
}
TEST(Band, FromItsCandidatesOnlyAsFromEveryParticle3D) {
  expect_the_band_from_its_candidates_only<3>(1.2e-3);
}

// On the concentric lattice (rings of spacing dx, the outermost at R - dx / 2) with the exact
// kappa_i = 1 / r_i of the circle through each particle, curvature_at_interface gives the
// surface ring 1 / (r_i + dx / 2) = 1 / R exactly and every band particle 1 / R to the spread of
// the rings' depths (within 1 %).
TEST(Curvature, AtTheInterfaceTheBandReadsOneOverR) {
  const double R = 2e-3, dx = 1e-4;
  Body<2> body(test::scene_from_text("at_interface", disk_scene(2, R, dx, 3.0),
                                     {"geometry.lattice=concentric"}));
  auto& p = body.p;
  const auto surface_flags = body.detect(DetectionMethod::kernel_summation);
  prescribe_radial_normals(p.x, p.vector("nhat"), p.vector("normal"), dx, p.n);
  normals::near_surface<2>(body.grid.neighbors(), p.x, p.index("surface"), p.index("near_surface"),
                           p.n);
  normals::band<2>(p.vector("nhat"), p.index("near_surface"), p.index("band"), p.n);
  const auto kappa = p.scalar("curvature");
  circle_curvature(p.x, kappa, p.n);
  curvature::curvature_at_interface<2>(body.grid.neighbors(), p.x, p.vector("nhat"),
                                       p.index("surface"), p.index("band"), dx, kappa, p.n);
  const auto k = to_host("curvature", kappa).real;
  const auto in_band = to_host("band", p.index("band")).integer;
  const auto xs = body.positions();
  int surface = 0, inner = 0;
  double worst_surface = 0.0, worst_inner = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const double r = radius_of(xs, i, 2);
    if (surface_flags[i] != 0) {
      ++surface;
      worst_surface = std::max(worst_surface, std::fabs(k[i] * (r + 0.5 * dx) - 1.0));
    } else if (in_band[i] != 0) {
      ++inner;
      worst_inner = std::max(worst_inner, std::fabs(k[i] * R - 1.0));
    } else {
      EXPECT_DOUBLE_EQ(k[i], 1.0 / r) << "outside the band, kappa is left alone";
    }
  }
  EXPECT_GT(surface, 100);
  EXPECT_GT(inner, 100);
  EXPECT_LT(worst_surface, 1e-12);
  EXPECT_LT(worst_inner, 0.01);
}

// The CSF force points into the liquid on a convex drop (f = -sigma kappa nhat delta): at every
// surface particle with prescribed normals, and in total with computed (corrected) normals,
// whose curvature at r_c = 3 dx is noisy enough to change sign at a few lattice corners.
TEST(SurfaceForce, PointsIntoTheDrop) {
  Body<2> body(test::scene_from_text("force", disk_scene(2, 2e-3, 1e-4, 3.0)));
  auto& p = body.p;
  const auto surface = body.detect(DetectionMethod::kernel_summation);
  body.correct();
  const auto x = body.positions();
  const auto radial_force = [&](bool prescribed) {
    if (prescribed) {
      prescribe_radial_normals(p.x, p.vector("nhat"), p.vector("normal"), 1e-4, p.n);
    } else {
      body.normals(normals::Scheme::color_gradient_corrected, body.model.epsilon);
    }
    normals::band<2>(p.vector("nhat"), p.index("surface"), p.index("band"), p.n);
    compute_curvature(curvature::Formula::sirotkin, body.grid.neighbors(), body.pairs, body.kernel,
                      p.x, p.scalar("volume"), p.vector("nhat"), p.index("band"),
                      p.matrix("correction"), p.index("surface"), body.scene.dx,
                      p.scalar("curvature"), body.model.min_det, p.n);
    compute_delta(surface_force::Delta::inverse_dx, body.grid.neighbors(), body.pairs, body.kernel,
                  p.x, p.vector("normal"), p.index("surface"), 1.0, 1e-4, p.scalar("delta"), p.n);
    Kokkos::deep_copy(p.a, 0.0);
    surface_force::add_csf_acceleration<2>(0.072, p.scalar("curvature"), p.vector("nhat"),
                                           p.scalar("delta"), p.index("band"), p.rho, p.a, p.n);
    const auto a = to_host("a", p.a).real;
    std::vector<double> radial;
    for (int i = 0; i < p.n; ++i)
      if (surface[i])
        radial.push_back(a[2 * i] * x[2 * i] + a[2 * i + 1] * x[2 * i + 1]);
    return radial;
  };
  const auto prescribed = radial_force(true);
  EXPECT_EQ(prescribed.size(),
            static_cast<std::size_t>(std::count(surface.begin(), surface.end(), 1)));
  for (double f : prescribed)
    EXPECT_LT(f, 0.0) << "every surface particle is pushed inwards";
  double total = 0.0;
  for (double f : radial_force(false))
    total += f;
  EXPECT_LT(total, 0.0);
}

// A flat free surface: the top of a 6 mm x 3 mm rectangle.
std::string slab_scene(double support) {
  std::ostringstream s;
  s << "[geometry]\nshape = \"rectangle\"\nsize = [6.0e-3, 3.0e-3]\ndx = 1.0e-4\n"
    << "[kernel]\nsupport_over_dx = " << support << "\n[run]\nt_end = 1.0\n";
  return s.str();
}

// The kernel delta with lambda = 1 across a flat interface: along the normal through the middle
// of the top surface, delta is symmetric about the surface row, so its integral over both sides
// is 2 sum_(k >= 0) delta_k dx - delta_0 dx over the liquid rows k. That is the lattice sum of
// the kernel, sum_j dx^2 W_ij, i.e. the bulk colour: 1.081 at r_c = 3 dx, 1.024 at 4.5 dx,
// 1.010 at 6 dx for spiky3. So the integral is 1 to 2 % from r_c = 6 dx on, and 8 % high at the
// paper's 3 dx (reported, not hidden).
TEST(SurfaceDelta, KernelDeltaIntegratesToOneAcrossAFlatSurface) {
  for (double support : {3.0, 4.5, 6.0}) {
    Body<2> body(test::scene_from_text("slab", slab_scene(support)));
    auto& p = body.p;
    body.detect(DetectionMethod::cover_vector);
    compute_delta(surface_force::Delta::kernel, body.grid.neighbors(), body.pairs, body.kernel, p.x,
                  p.vector("normal"), p.index("surface"), 1.0, 1e-4, p.scalar("delta"), p.n);
    const auto delta = to_host("delta", p.scalar("delta")).real;
    const auto colour = to_host("colour", p.scalar("colour")).real;
    const auto x = body.positions();
    double top = -1.0;
    for (int i = 0; i < p.n; ++i)
      top = std::max(top, x[2 * i + 1]);
    double liquid = 0.0, surface_row = 0.0, bulk_colour = 0.0;
    for (int i = 0; i < p.n; ++i) {
      if (std::fabs(x[2 * i] - 0.5e-4) < 1e-9 && x[2 * i + 1] > top - 1e-3) {
        // the column at x = dx / 2, within 1 mm of the top (the bottom is a surface too)
        liquid += delta[i] * 1e-4;
        if (std::fabs(x[2 * i + 1] - top) < 1e-9)
          surface_row = delta[i] * 1e-4;
      }
      if (std::fabs(x[2 * i]) < 1e-4 && std::fabs(x[2 * i + 1]) < 1e-4)
        bulk_colour = colour[i];
    }
    const double integral = 2.0 * liquid - surface_row;
    EXPECT_NEAR(integral, bulk_colour, 1e-12) << "r_c/dx " << support;
    if (support >= 6.0) {
      EXPECT_NEAR(integral, 1.0, 0.02) << "r_c/dx " << support;
    }
  }
}

// Ordoubadi's images on a flat surface: the normals agree with the corrected colour gradient's
// to 1 degree on the surface particles away from the corners.
TEST(Normals, OrdoubadiImagesAgreeWithCorrectedNormalsOnAFlatSurface) {
  Body<2> body(test::scene_from_text("flat", slab_scene(3.0)));
  auto& p = body.p;
  const auto surface = body.detect(DetectionMethod::kernel_summation);
  body.correct();
  body.normals(normals::Scheme::color_gradient_corrected, body.model.epsilon);
  const auto corrected = to_host("nhat", p.vector("nhat")).real;
  body.normals(normals::Scheme::ordoubadi, body.model.epsilon);
  const auto images = to_host("nhat", p.vector("nhat")).real;
  const auto x = body.positions();
  int compared = 0;
  for (int i = 0; i < p.n; ++i) {
    if (!surface[i] || std::fabs(x[2 * i]) > 2.0e-3 || x[2 * i + 1] < 1.0e-3)
      continue; // the top surface, more than 1 mm from the corners
    const double cosine =
        corrected[2 * i] * images[2 * i] + corrected[2 * i + 1] * images[2 * i + 1];
    EXPECT_GT(cosine, std::cos(tensio::pi / 180.0)) << "x = " << x[2 * i];
    EXPECT_GT(images[2 * i + 1], 0.99) << "outward is +y";
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

} // namespace

namespace {

// Standard deviation of the colour over the particles deeper than depth below the surface.
double bulk_colour_spread(Body<2>& body, double radius, double depth) {
  const auto x = body.positions();
  const auto c = to_host("colour", body.p.scalar("colour")).real;
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  for (int i = 0; i < body.p.n; ++i)
    if (radius_of(x, i, 2) < radius - depth) {
      sum += c[i];
      sum2 += c[i] * c[i];
      ++count;
    }
  const double mean = sum / count;
  return std::sqrt(std::max(sum2 / count - mean * mean, 0.0));
}

// Fickian shifting (Lind 2012, Sun 2017 at the surface) on a disk whose bulk is disordered: surface
// particles move only along the surface, no particle crosses the initial outer radius, the count is
// kept, and the bulk becomes more uniform.
TEST(Shifting, MovesNoParticleAcrossTheSurfaceAndEvensOutTheBulk) {
  const double radius = 2e-3, dx = 1e-4;
  Body<2> body(test::scene_from_text("shifting", disk_scene(2, radius, dx, 3.0)));
  auto& p = body.p;
  {
    auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.15 * dx, 0.15 * dx);
    for (int i = 0; i < p.n; ++i)
      if (std::hypot(x(i, 0), x(i, 1)) < radius - 4.0 * dx)
        for (int d = 0; d < 2; ++d)
          x(i, d) += jitter(random);
    Kokkos::deep_copy(p.x, x);
  }
  const int count = p.n;
  const auto refresh = [&]() {
    body.bin();
    equation_of_state::volumes(p.m, p.rho, p.scalar("volume"), p.n);
    colour::smoothed_colour(body.grid.neighbors(), body.pairs, body.kernel, p.scalar("volume"),
                            p.scalar("colour"), p.n);
    body.detect(DetectionMethod::kernel_summation);
    body.correct();
    body.normals(normals::Scheme::color_gradient_corrected, body.model.epsilon);
  };
  const auto largest_radius = [&]() {
    const auto x = body.positions();
    double r = 0.0;
    for (int i = 0; i < p.n; ++i)
      r = std::max(r, radius_of(x, i, 2));
    return r;
  };
  refresh();
  const double spread_before = bulk_colour_spread(body, radius, 5.0 * dx);
  const double outer = largest_radius();
  VectorField<2> shift("shift", p.n);
  Kokkos::deep_copy(p.v, 0.1);                      // |v| = 0.14 m/s everywhere
  const double scale = 2.0 * body.scene.h * 1.6e-4; // A h dt with A = 2, dt = 0.16 ms
  for (int iteration = 0; iteration < 40; ++iteration) {
    shifting::shift_particles(body.grid.neighbors(), body.kernel, p.x, p.v, p.scalar("volume"),
                              p.index("surface"), p.vector("nhat"), shift, scale, dx, 0.1 * dx,
                              walls::WallSet<2>(), p.n);
    const auto dr = to_host("shift", shift).real, n = to_host("nhat", p.vector("nhat")).real;
    const auto surface = to_host("surface", p.index("surface")).integer;
    double largest = 0.0;
    for (int i = 0; i < p.n; ++i) {
      const double along = dr[2 * i] * n[2 * i] + dr[2 * i + 1] * n[2 * i + 1];
      largest = std::max(largest, std::hypot(dr[2 * i], dr[2 * i + 1]));
      if (surface[i]) {
        ASSERT_LT(std::abs(along), 1e-12 * dx) << "surface particle " << i << " moved along n";
      }
    }
    EXPECT_LE(largest, 0.1 * dx * (1.0 + 1e-12));
    refresh();
  }
  EXPECT_EQ(p.n, count);
  // A tangential step on a circle of radius R moves outwards by |dr|^2 / 2R at second order:
  // 40 capped steps allow 40 (0.1 dx)^2 / 2R = 0.01 dx here; a particle pushed through the
  // surface would stand out by a fraction of dx.
  EXPECT_LE(largest_radius(), outer + 40.0 * 0.01 * dx * dx / (2.0 * (radius - dx)));
  const double spread_after = bulk_colour_spread(body, radius, 5.0 * dx);
  EXPECT_LT(spread_after, 0.5 * spread_before) << spread_before << " -> " << spread_after;
  std::printf("bulk colour spread %.3e -> %.3e, outer radius %.6e -> %.6e m\n", spread_before,
              spread_after, outer, largest_radius());
}

} // namespace

namespace {

// nhat = r_hat (outward) on every particle of a disk or sphere about the origin.
template <int Dim>
void radial_normals(const VectorField<Dim>& x, const VectorField<Dim>& nhat, int n) {
  Kokkos::parallel_for(
      "test::radial_normals", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> r = load<Dim>(x, i);
        store<Dim>(nhat, i, (1.0 / norm(r)) * r);
      });
}

// The mean and the largest |kappa R / (d - 1) - 1| over the surface particles of the concentric
// lattice at R / dx = per_radius (r_c = 3 dx, radial normals, the kernel summation's surface):
// with surface_fit, or with eq. 18 moved to the interface (curvature_at = "interface").
template <int Dim>
std::pair<double, double> surface_curvature_error(double per_radius, bool fit,
                                                  const char* lattice = "concentric") {
  const double R = 2e-3, dx = R / per_radius;
  Body<Dim> body(test::scene_from_text("surface_fit", disk_scene(Dim, R, dx, 3.0),
                                       {std::string("geometry.lattice=") + lattice}));
  auto& p = body.p;
  const auto surface = body.detect(DetectionMethod::kernel_summation);
  radial_normals<Dim>(p.x, p.vector("nhat"), p.n);
  normals::near_surface<Dim>(body.grid.neighbors(), p.x, p.index("surface"),
                             p.index("near_surface"), p.n);
  normals::band<Dim>(p.vector("nhat"), p.index("near_surface"), p.index("band"), p.n);
  const auto kappa = p.scalar("curvature");
  if (fit) {
    curvature::surface_fit<Dim, Spiky>(body.grid.neighbors(), body.pairs, body.kernel, p.x,
                                       p.vector("nhat"), p.index("surface"), p.index("band"), dx,
                                       kappa, p.n);
  } else {
    body.correct();
    compute_curvature(curvature::Formula::sirotkin, body.grid.neighbors(), body.pairs, body.kernel,
                      p.x, p.scalar("volume"), p.vector("nhat"), p.index("band"),
                      p.matrix("correction"), p.index("surface"), dx, kappa, body.model.min_det,
                      p.n);
    curvature::curvature_at_interface<Dim>(body.grid.neighbors(), p.x, p.vector("nhat"),
                                           p.index("surface"), p.index("band"), dx, kappa, p.n);
  }
  const auto k = to_host("curvature", kappa).real;
  double sum = 0.0, worst = 0.0;
  int count = 0;
  for (int i = 0; i < p.n; ++i)
    if (surface[i] != 0) {
      const double e = std::fabs(k[i] * R / (Dim - 1) - 1.0);
      sum += e;
      worst = std::max(worst, e);
      ++count;
    }
  EXPECT_GT(count, 20);
  return {sum / count, worst};
}

// With exact normals the surface fit is exact on the concentric lattice's rings (a circle's
// nhat . t is linear in u), and on the Cartesian lattice's stepped surface it converges at order
// 1, a quarter of eq. 18's error at the interface: measured mean errors 1.18, 0.58, 0.27 % at
// R / dx = 10, 20, 40 in 2D and 1.10, 0.39 % at 6, 12 in 3D, against eq. 18's 4.73, 1.90, 1.07 %
// and 7.17, 3.12 % (on the rings eq. 18 reads 7.54, 3.53, 1.71 %: its one-sided support on the
// surface layer reads the curvature of the layers below).
TEST(Curvature, SurfaceFitIsExactOnRingsAndConvergesOnASteppedSurface) {
  for (double q : {10.0, 20.0, 40.0}) {
    const auto rings = surface_curvature_error<2>(q, true);
    EXPECT_LT(rings.second, 1e-12) << "2D rings, R/dx " << q;
  }
  double previous = 0.0;
  for (double q : {10.0, 20.0, 40.0}) {
    const auto fit = surface_curvature_error<2>(q, true, "cartesian"),
               eq18 = surface_curvature_error<2>(q, false, "cartesian");
    EXPECT_LT(fit.first, 0.4 * eq18.first) << "2D, R/dx " << q;
    if (previous > 0.0) {
      EXPECT_LT(fit.first, 0.6 * previous) << "2D, R/dx " << q;
    }
    previous = fit.first;
  }
  const auto coarse = surface_curvature_error<3>(6.0, true, "cartesian"),
             fine = surface_curvature_error<3>(12.0, true, "cartesian");
  EXPECT_LT(coarse.first, 0.4 * surface_curvature_error<3>(6.0, false, "cartesian").first);
  EXPECT_LT(fine.first, 0.4 * surface_curvature_error<3>(12.0, false, "cartesian").first);
  EXPECT_LT(fine.first, 0.6 * coarse.first);
  EXPECT_LT(surface_curvature_error<3>(6.0, true).second, 1e-12) << "3D shells";
}

} // namespace
