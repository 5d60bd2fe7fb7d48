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
  VectorXd tc(coarse), yc(coarse);
  for (Index i = 0; i < coarse; ++i) {
    tc[i] = t[i * stride];
    yc[i] = y[i * stride];
  }

  // the grid of the variable projection: the linear part's columns 1, exp(-g t) cos(w t) and
  // exp(-g t) sin(w t), whose factors are taken once for each decay and each frequency, not at
  // each of the grid's points (0.3 s of an oscillating drop's run,
  // bench/results/cpu/pair_kernel_simd.md)
  constexpr int frequencies = 101, decays = 61;
  const double w_lo = 0.5 * guess, w_hi = 1.5 * guess, g_lo = -0.2 * guess, g_hi = guess;
  const auto frequency = [&](int iw) { return w_lo + (w_hi - w_lo) * iw / (frequencies - 1); };
  const auto decay = [&](int ig) { return g_lo + (g_hi - g_lo) * ig / (decays - 1); };
  MatrixXd decaying(coarse, decays), cosine(coarse, frequencies), sine(coarse, frequencies);
  for (Index i = 0; i < coarse; ++i) {
    for (int ig = 0; ig < decays; ++ig)
      decaying(i, ig) = std::exp(-decay(ig) * tc[i]);
    for (int iw = 0; iw < frequencies; ++iw) {
      cosine(i, iw) = std::cos(frequency(iw) * tc[i]);
      sine(i, iw) = std::sin(frequency(iw) * tc[i]);
    }
  }
  double best = INFINITY;
  int best_w = 0, best_g = 0;
  VectorXd p = VectorXd::Zero(5);
  MatrixXd m(coarse, 3);
  m.col(0).setOnes();
  for (int iw = 0; iw < frequencies; ++iw)
    for (int ig = 0; ig < decays; ++ig) {
      const double w = frequency(iw), g = decay(ig);
      m.col(1) = decaying.col(ig).cwiseProduct(cosine.col(iw));
      m.col(2) = decaying.col(ig).cwiseProduct(sine.col(iw));
      const VectorXd c = m.colPivHouseholderQr().solve(yc);
      const double r = (yc - m * c).squaredNorm();
      if (r < best) {
        best = r;
        best_w = iw;
        best_g = ig;
        p << c[0], c[1], c[2], g, w;
      }
    }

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
  fit.converged = settled && std::isfinite(cost) && best_w > 0 && best_w < frequencies - 1 &&
                  best_g > 0 && best_g < decays - 1 && fit.amplitude > 0.0 &&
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
