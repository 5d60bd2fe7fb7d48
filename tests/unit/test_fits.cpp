// The least-squares fits of the references (fits/fits.hpp) recover known signals, and the
// oscillating drop's linear theory is the textbook one.
#include "fits/fits.hpp"

#include "kernels/constants.hpp"
#include "references/oscillation.hpp"
#include "scene_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

namespace {

using namespace tensio;

TEST(Fits, LineThroughNoisyPoints) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::vector<double> t, y;
  for (int i = 0; i < 200; ++i) {
    t.push_back(0.01 * i);
    y.push_back(-2.0 + 3.5 * t.back() + noise(rng));
  }
  const LineFit fit = fit_line(t, y);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.slope, 3.5, 1e-3);
  EXPECT_NEAR(fit.intercept, -2.0, 1e-3);
  EXPECT_FALSE(fit_line({1.0, 1.0, 1.0}, {0.0, 1.0, 2.0}).valid);
  EXPECT_FALSE(fit_line({1.0, 2.0}, {0.0, 1.0}).valid);
}

TEST(Fits, DampedCosineRecoversPeriodAndDecay) {
  // a drop-like signal: 4 periods, 5 % noise of the amplitude, a guess 20 % off
  const double w = 2.0 * pi / 0.021, g = 4.2, amplitude = 2e-7, mean = 1e-8;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05 * amplitude);
  std::vector<double> t, y;
  for (int i = 0; i <= 1600; ++i) {
    t.push_back(5e-5 * i);
    y.push_back(mean + amplitude * std::exp(-g * t.back()) * std::cos(w * t.back() + 0.7) +
                noise(rng));
  }
  const DampedCosine fit = fit_damped_cosine(t, y, 1.2 * w);
  ASSERT_TRUE(fit.converged);
  EXPECT_NEAR(fit.angular_frequency, w, 1e-3 * w);
  EXPECT_NEAR(fit.decay_rate, g, 0.05 * g);
  EXPECT_NEAR(fit.amplitude, amplitude, 0.01 * amplitude);
  EXPECT_NEAR(fit.phase, 0.7, 0.01);
  EXPECT_NEAR(fit.rms_residual, 0.05 * amplitude, 0.005 * amplitude);
  // a signal with no oscillation near the guess is not a fit
  std::vector<double> flat(t.size(), 1.0);
  for (std::size_t i = 0; i < flat.size(); ++i)
    flat[i] += 1e-3 * std::cos(10.0 * w * t[i]);
  EXPECT_FALSE(fit_damped_cosine(t, flat, w).converged);
}

// The whole fit, on a signal whose mean is 1e4 times its amplitude (a drop's extent about its
// radius) and that grows, without noise: recovered to round-off (errors of 1e-13 and less
// measured), and with every third sample taken out (uneven times) too.
TEST(Fits, DampedCosineExactOnALargeMean) {
  const double w = 2.0 * pi / 0.013, g = -3.0, amplitude = 3e-7, mean = 3e-3;
  std::vector<double> t, y, t_uneven, y_uneven;
  for (int i = 0; i < 2000; ++i) {
    t.push_back(2e-5 * i);
    y.push_back(mean + amplitude * std::exp(-g * t.back()) * std::cos(w * t.back() - 2.0));
    if (i % 3 != 2) {
      t_uneven.push_back(t.back());
      y_uneven.push_back(y.back());
    }
  }
  for (const auto& [times, values] : {std::pair{t, y}, std::pair{t_uneven, y_uneven}}) {
    const DampedCosine fit = fit_damped_cosine(times, values, 0.7 * w);
    ASSERT_TRUE(fit.converged);
    EXPECT_NEAR(fit.angular_frequency, w, 1e-12 * w);
    EXPECT_NEAR(fit.decay_rate, g, 1e-11 * std::fabs(g));
    EXPECT_NEAR(fit.amplitude, amplitude, 1e-12 * amplitude);
    EXPECT_NEAR(fit.phase, -2.0, 1e-12);
    EXPECT_NEAR(fit.mean, mean, 1e-10 * amplitude);
    EXPECT_LT(fit.rms_residual, 1e-10 * amplitude);
  }
}

// The least squares of y by c0 + c1 C + c2 S over the points, by modified Gram-Schmidt on the
// three columns (as the grid's QR did before it summed normal equations): the coefficients, and
// the residual's sum of squares taken point by point.
struct ThreeColumnFit {
  double c[3] = {0.0, 0.0, 0.0};
  double residual = 0.0;
};
ThreeColumnFit three_column_fit(const std::vector<double> (&columns)[3],
                                const std::vector<double>& y) {
  const std::size_t n = y.size();
  std::vector<double> q[3] = {columns[0], columns[1], columns[2]};
  double r[3][3] = {};
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < k; ++l) {
      double dot = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        dot += q[l][i] * q[k][i];
      r[l][k] = dot;
      for (std::size_t i = 0; i < n; ++i)
        q[k][i] -= dot * q[l][i];
    }
    double norm = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      norm += q[k][i] * q[k][i];
    r[k][k] = std::sqrt(norm);
    for (std::size_t i = 0; i < n; ++i)
      q[k][i] /= r[k][k];
  }
  double qy[3] = {};
  std::vector<double> left = y;
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < n; ++i)
      qy[k] += q[k][i] * left[i];
    for (std::size_t i = 0; i < n; ++i)
      left[i] -= qy[k] * q[k][i];
  }
  ThreeColumnFit fit;
  for (int k = 2; k >= 0; --k) {
    double s = qy[k];
    for (int l = k + 1; l < 3; ++l)
      s -= r[k][l] * fit.c[l];
    fit.c[k] = s / r[k][k];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double e =
        y[i] - fit.c[0] * columns[0][i] - fit.c[1] * columns[1][i] - fit.c[2] * columns[2][i];
    fit.residual += e * e;
  }
  return fit;
}

// The grid of the variable projection picks the point whose least squares, taken point by point
// at every one of its 6161 points, leaves the least residual, with that point's coefficients and
// residual: a noisy signal of 2.5 periods on a mean 500 times its amplitude, the guess 15 % off.
TEST(Fits, DampedCosineGridIsTheLeastResidualOfEveryPoint) {
  const double w = 2.0 * pi / 0.02, g = 6.0, amplitude = 2e-6, mean = 1e-3, guess = 0.85 * w;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3 * amplitude);
  std::vector<double> t, y;
  for (int i = 0; i < 500; ++i) {
    t.push_back(1e-4 * i);
    y.push_back(mean + amplitude * std::exp(-g * t.back()) * std::cos(w * t.back() + 2.5) +
                noise(rng));
  }
  const detail::GridPoint grid = detail::damped_cosine_grid(t, y, guess);
  ThreeColumnFit best;
  best.residual = INFINITY;
  int best_w = -1, best_g = -1;
  for (int iw = 0; iw < detail::grid_frequencies; ++iw)
    for (int ig = 0; ig < detail::grid_decays; ++ig) {
      std::vector<double> columns[3] = {std::vector<double>(t.size(), 1.0),
                                        std::vector<double>(t.size()),
                                        std::vector<double>(t.size())};
      for (std::size_t i = 0; i < t.size(); ++i) {
        const double e = std::exp(-detail::grid_decay(guess, ig) * t[i]);
        columns[1][i] = e * std::cos(detail::grid_frequency(guess, iw) * t[i]);
        columns[2][i] = e * std::sin(detail::grid_frequency(guess, iw) * t[i]);
      }
      const ThreeColumnFit fit = three_column_fit(columns, y);
      if (fit.residual < best.residual) {
        best = fit;
        best_w = iw;
        best_g = ig;
      }
    }
  // an inner point, so that the test sees the grid's sums rather than its edge
  ASSERT_GT(best_w, 0);
  ASSERT_LT(best_w, detail::grid_frequencies - 1);
  ASSERT_GT(best_g, 0);
  ASSERT_LT(best_g, detail::grid_decays - 1);
  EXPECT_EQ(grid.frequency_index, best_w);
  EXPECT_EQ(grid.decay_index, best_g);
  EXPECT_NEAR(grid.residual, best.residual, 1e-8 * best.residual);
  EXPECT_NEAR(grid.mean, best.c[0], 1e-8 * amplitude);
  EXPECT_NEAR(grid.a, best.c[1], 1e-8 * amplitude);
  EXPECT_NEAR(grid.b, best.c[2], 1e-8 * amplitude);
}

TEST(Fits, OscillatingDropTheory) {
  const std::string drop = "[case]\nreference = \"oscillating_drop\"\n[geometry]\nshape = "
                           "\"disk\"\nradius = 1.7e-3\ndx = 1e-4\n[fluid]\nsigma = 0.072\n"
                           "mu = 0.003\n[surface_tension]\nmethod = \"A\"\n[run]\nt_end = 0.08\n";
  const Scene s = test::scene_from_text("oscillation_theory", drop);
  const Oscillation o(s);
  const double R = 1.7e-3;
  // eq. 24: T = 2 pi sqrt(rho R^3 / (6 sigma)) = 21.2 ms; decay 2 n (n - 1) nu / R^2 = 4 nu / R^2
  EXPECT_NEAR(o.period_theory(), 2.0 * pi * std::sqrt(1000.0 * R * R * R / (6.0 * 0.072)),
              1e-12 * o.period_theory());
  EXPECT_NEAR(o.period_theory(), 0.02119, 1e-5);
  EXPECT_NEAR(o.decay_rate_theory(), 4.0 * 3e-6 / (R * R), 1e-12 * o.decay_rate_theory());
  // the viscous normal mode of the scene's drop (tests/unit/test_normal_mode.cpp)
  const NormalMode exact = o.normal_mode();
  ASSERT_TRUE(exact.converged);
  EXPECT_NEAR(exact.decay_rate / o.decay_rate_theory(), 0.957269, 2e-6);
  EXPECT_NEAR(exact.angular_frequency / o.angular_frequency_theory(), 0.999353, 2e-6);
  // 3D (Lamb): omega0^2 = 8 sigma / (rho R^3), decay 5 nu / R^2
  const Scene ball = test::scene_from_text(
      "oscillation_theory_3d",
      "[case]\ndimension = 3\nreference = \"oscillating_drop\"\n[geometry]\nshape = \"sphere\"\n"
      "radius = 1e-3\ndx = 1e-4\n[fluid]\nsigma = 0.072\nmu = 0.001\n[surface_tension]\n"
      "method = \"A\"\n[run]\nt_end = 0.01\n");
  const Oscillation o3(ball);
  const double r3 = 1e-3;
  EXPECT_NEAR(o3.angular_frequency_theory(), std::sqrt(8.0 * 0.072 / (1000.0 * r3 * r3 * r3)),
              1e-12 * o3.angular_frequency_theory());
  EXPECT_NEAR(o3.decay_rate_theory(), 5.0 * 1e-6 / (r3 * r3), 1e-12 * o3.decay_rate_theory());
}

// Kasa's fit: exact through points of a circle and of a sphere, close through noisy points of an
// arc, and not valid through too few points or points on a line.
TEST(Fits, SphereThroughNoisyPoints) {
  std::vector<double> circle, arc, sphere, line;
  std::mt19937 gen(5);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (int k = 0; k < 60; ++k) {
    const double phi = 2.0 * pi * k / 60.0;
    circle.insert(circle.end(), {0.3 + 2.0 * std::cos(phi), -0.1 + 2.0 * std::sin(phi)});
    const double psi = pi * k / 59.0; // the upper half
    arc.insert(arc.end(),
               {2.0 * std::cos(psi) + noise(gen), 1.0 + 2.0 * std::sin(psi) + noise(gen)});
    const double z = 1.0 - 2.0 * (k + 0.5) / 60.0, rho = std::sqrt(1.0 - z * z);
    sphere.insert(sphere.end(), {rho * std::cos(2.4 * k), rho * std::sin(2.4 * k), 0.5 + z});
    line.insert(line.end(), {1.0 * k, 2.0 * k});
  }
  const SphereFit c = fit_sphere(circle, 2);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.center[0], 0.3, 1e-12);
  EXPECT_NEAR(c.center[1], -0.1, 1e-12);
  EXPECT_NEAR(c.radius, 2.0, 1e-12);
  EXPECT_LT(c.rms_residual, 1e-12);
  const SphereFit a = fit_sphere(arc, 2);
  ASSERT_TRUE(a.valid);
  EXPECT_NEAR(a.radius, 2.0, 5e-3);
  EXPECT_NEAR(a.center[1], 1.0, 5e-3);
  EXPECT_NEAR(a.rms_residual, 1e-3, 5e-4);
  const SphereFit s = fit_sphere(sphere, 3);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.center[2], 0.5, 1e-12);
  EXPECT_NEAR(s.radius, 1.0, 1e-12);
  EXPECT_FALSE(fit_sphere(line, 2).valid);
  EXPECT_FALSE(fit_sphere({0.0, 1.0, 1.0, 0.0, -1.0, 0.0}, 2).valid);
}

} // namespace
