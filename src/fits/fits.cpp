#include "fits/fits.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tensio {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// The parameters (mean, a, b, g, w) of mean + exp(-g t) (a cos w t + b sin w t).
VectorXd residuals(const VectorXd& p, const VectorXd& t, const VectorXd& y) {
  VectorXd r(t.size());
  for (Index i = 0; i < t.size(); ++i) {
    const double e = std::exp(-p[3] * t[i]);
    r[i] = y[i] - (p[0] + e * (p[1] * std::cos(p[4] * t[i]) + p[2] * std::sin(p[4] * t[i])));
  }
  return r;
}

// d(model)/d(parameters), row by row.
MatrixXd jacobian(const VectorXd& p, const VectorXd& t) {
  MatrixXd j(t.size(), 5);
  for (Index i = 0; i < t.size(); ++i) {
    const double e = std::exp(-p[3] * t[i]);
    const double c = std::cos(p[4] * t[i]), s = std::sin(p[4] * t[i]);
    const double oscillation = p[1] * c + p[2] * s;
    j(i, 0) = 1.0;
    j(i, 1) = e * c;
    j(i, 2) = e * s;
    j(i, 3) = -t[i] * e * oscillation;
    j(i, 4) = t[i] * e * (-p[1] * s + p[2] * c);
  }
  return j;
}

} // namespace

LineFit fit_line(const std::vector<double>& t, const std::vector<double>& y) {
  LineFit fit;
  const Index n = static_cast<Index>(t.size());
  if (n < 3 || y.size() != t.size())
    return fit;
  MatrixXd a(n, 2);
  VectorXd b(n);
  for (Index i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = t[static_cast<std::size_t>(i)];
    b[i] = y[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<MatrixXd> qr(a);
  if (qr.rank() < 2)
    return fit;
  const VectorXd c = qr.solve(b);
  fit.intercept = c[0];
  fit.slope = c[1];
  fit.valid = true;
  return fit;
}

namespace detail {

double grid_frequency(double guess, int iw) {
  const double w_lo = grid_frequency_low * guess, w_hi = grid_frequency_high * guess;
  return w_lo + (w_hi - w_lo) * iw / (grid_frequencies - 1);
}

double grid_decay(double guess, int ig) {
  const double g_lo = grid_decay_low * guess, g_hi = grid_decay_high * guess;
  return g_lo + (g_hi - g_lo) * ig / (grid_decays - 1);
}

// At each (g, w) the linear part (c0, a, b) solves the normal equations of the columns 1,
// C = exp(-g t) cos(w t) and S = exp(-g t) sin(w t) with the signal less its mean, z. Their sums
// over the points are sums of a factor of the decay times a factor of the frequency:
// sum_i C_i = sum_i E_i(g) cos_i(w), sum_i C_i S_i = sum_i E_i(g)^2 cos_i(w) sin_i(w), ..., so
// that the whole grid's sums are seven matrix products of tables (a QR of the points at each grid
// point took 0.085 to 0.136 s for 1602 points, this 0.016 to 0.028 s:
// bench/results/cpu/fit_grid.md). The residual |z - M c|^2 = z.z - 2 c.(M^T z) + c.(M^T M) c
// ranks the grid.
GridPoint damped_cosine_grid(const std::vector<double>& t_in, const std::vector<double>& y_in,
                             double guess) {
  GridPoint best;
  const Index n = static_cast<Index>(t_in.size());
  if (n == 0 || y_in.size() != t_in.size())
    return best;
  const VectorXd t = Eigen::Map<const VectorXd>(t_in.data(), n);
  const VectorXd y = Eigen::Map<const VectorXd>(y_in.data(), n);
  const double y_mean = y.mean();
  const VectorXd z = y.array() - y_mean;
  MatrixXd decaying(n, grid_decays), cosine(n, grid_frequencies), sine(n, grid_frequencies);
  for (Index i = 0; i < n; ++i) {
    for (int ig = 0; ig < grid_decays; ++ig)
      decaying(i, ig) = std::exp(-grid_decay(guess, ig) * t[i]);
    for (int iw = 0; iw < grid_frequencies; ++iw) {
      cosine(i, iw) = std::cos(grid_frequency(guess, iw) * t[i]);
      sine(i, iw) = std::sin(grid_frequency(guess, iw) * t[i]);
    }
  }
  const MatrixXd decaying2 = decaying.cwiseProduct(decaying);
  const MatrixXd decaying_z = decaying.array().colwise() * z.array();
  const MatrixXd sum_c = decaying.transpose() * cosine, sum_s = decaying.transpose() * sine;
  const MatrixXd sum_cc = decaying2.transpose() * cosine.cwiseProduct(cosine);
  const MatrixXd sum_ss = decaying2.transpose() * sine.cwiseProduct(sine);
  const MatrixXd sum_cs = decaying2.transpose() * cosine.cwiseProduct(sine);
  const MatrixXd sum_cz = decaying_z.transpose() * cosine, sum_sz = decaying_z.transpose() * sine;
  const double sum_z = z.sum(), sum_zz = z.squaredNorm();
  for (int iw = 0; iw < grid_frequencies; ++iw)
    for (int ig = 0; ig < grid_decays; ++ig) {
      Eigen::Matrix3d normal;
      normal << static_cast<double>(n), sum_c(ig, iw), sum_s(ig, iw), sum_c(ig, iw), sum_cc(ig, iw),
          sum_cs(ig, iw), sum_s(ig, iw), sum_cs(ig, iw), sum_ss(ig, iw);
      const Eigen::Vector3d projection(sum_z, sum_cz(ig, iw), sum_sz(ig, iw));
      const Eigen::Vector3d c = normal.colPivHouseholderQr().solve(projection);
      const double r = sum_zz - 2.0 * c.dot(projection) + c.dot(normal * c);
      if (r < best.residual) {
        best.residual = r;
        best.frequency_index = iw;
        best.decay_index = ig;
        best.mean = c[0] + y_mean;
        best.a = c[1];
        best.b = c[2];
      }
    }
  return best;
}

} // namespace detail

DampedCosine fit_damped_cosine(const std::vector<double>& t_in, const std::vector<double>& y_in,
                               double guess) {
  DampedCosine fit;
  const Index n = static_cast<Index>(t_in.size());
  if (n < 8 || y_in.size() != t_in.size() || !(guess > 0.0))
    return fit;
  const VectorXd t = Eigen::Map<const VectorXd>(t_in.data(), n);
  const VectorXd y = Eigen::Map<const VectorXd>(y_in.data(), n);
  // the grid sees at most about 4000 of the points (every stride-th), the refinement all of them
  const Index stride = std::max<Index>(1, n / 4000);
  const Index coarse = (n + stride - 1) / stride;
  std::vector<double> tc(static_cast<std::size_t>(coarse)), yc(tc.size());
  for (Index i = 0; i < coarse; ++i) {
    tc[static_cast<std::size_t>(i)] = t[i * stride];
    yc[static_cast<std::size_t>(i)] = y[i * stride];
  }
  const detail::GridPoint grid = detail::damped_cosine_grid(tc, yc, guess);
  const int best_w = grid.frequency_index, best_g = grid.decay_index;
  VectorXd p(5);
  p << grid.mean, grid.a, grid.b, detail::grid_decay(guess, best_g),
      detail::grid_frequency(guess, best_w);
  const double w_lo = detail::grid_frequency_low * guess;
  const double w_hi = detail::grid_frequency_high * guess;

  // Levenberg-Marquardt from the grid's best point
  double lambda = 1e-3, cost = residuals(p, t, y).squaredNorm();
  bool settled = false; // the last step changed the cost by less than 1e-14 of it
  for (int iteration = 0; iteration < 100 && !settled; ++iteration) {
    const MatrixXd j = jacobian(p, t);
    const VectorXd r = residuals(p, t, y);
    MatrixXd normal = j.transpose() * j;
    const VectorXd gradient = j.transpose() * r;
    for (Index k = 0; k < 5; ++k)
      normal(k, k) *= 1.0 + lambda;
    const VectorXd step = normal.ldlt().solve(gradient);
    const VectorXd trial = p + step;
    const double trial_cost = residuals(trial, t, y).squaredNorm();
    if (trial_cost < cost) {
      settled = cost - trial_cost <= 1e-14 * cost;
      p = trial;
      cost = trial_cost;
      lambda = std::max(lambda / 10.0, 1e-12);
    } else {
      lambda *= 10.0;
      settled = lambda > 1e12; // no step lowers the cost: a minimum to round-off
    }
  }
  fit.mean = p[0];
  fit.amplitude = std::hypot(p[1], p[2]);
  fit.decay_rate = p[3];
  fit.angular_frequency = p[4];
  fit.phase = std::atan2(-p[2], p[1]);
  fit.rms_residual = std::sqrt(cost / static_cast<double>(n));
  fit.converged = settled && std::isfinite(cost) && best_w > 0 &&
                  best_w < detail::grid_frequencies - 1 && best_g > 0 &&
                  best_g < detail::grid_decays - 1 && fit.amplitude > 0.0 &&
                  fit.angular_frequency > w_lo && fit.angular_frequency < w_hi;
  return fit;
}

SphereFit fit_sphere(const std::vector<double>& points, int dimension) {
  SphereFit fit;
  const Index n = static_cast<Index>(points.size()) / dimension;
  if (n < dimension + 2)
    return fit;
  MatrixXd a(n, dimension + 1);
  VectorXd b(n);
  for (Index i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < dimension; ++d) {
      const double u = points[static_cast<std::size_t>(i * dimension + d)];
      a(i, d) = 2.0 * u;
      r2 += u * u;
    }
    a(i, dimension) = 1.0;
    b[i] = r2;
  }
  const Eigen::ColPivHouseholderQR<MatrixXd> qr(a);
  if (qr.rank() < dimension + 1)
    return fit;
  const VectorXd solution = qr.solve(b);
  double c2 = 0.0;
  for (int d = 0; d < dimension; ++d) {
    fit.center[static_cast<std::size_t>(d)] = solution[d];
    c2 += solution[d] * solution[d];
  }
  const double r2 = solution[dimension] + c2;
  if (!(r2 > 0.0))
    return fit;
  fit.radius = std::sqrt(r2);
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) {
    double distance2 = 0.0;
    for (int d = 0; d < dimension; ++d) {
      const double u = points[static_cast<std::size_t>(i * dimension + d)] - solution[d];
      distance2 += u * u;
    }
    const double residual = std::sqrt(distance2) - fit.radius;
    sum += residual * residual;
  }
  fit.rms_residual = std::sqrt(sum / static_cast<double>(n));
  fit.valid = true;
  return fit;
}

} // namespace tensio
