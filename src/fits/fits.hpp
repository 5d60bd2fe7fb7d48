#pragma once
// Least-squares fits of the references' time series and shapes, on the host with Eigen.
#include <array>
#include <cmath>
#include <vector>

namespace tensio {

// y = intercept + slope t over the points given.
struct LineFit {
  double intercept = 0.0;
  double slope = 0.0;
  bool valid = false; // at least 3 points of distinct t
};
LineFit fit_line(const std::vector<double>& t, const std::vector<double>& y);

// y(t) = mean + amplitude exp(-decay_rate t) cos(angular_frequency t + phase), by least squares
// over every point. Variable projection: for each (decay_rate, angular_frequency) of a grid the
// model is linear in (mean, a, b) of mean + exp(-decay t) (a cos w t + b sin w t), solved by its
// 3 x 3 normal equations, whose sums over the points the whole grid takes in matrix products; the
// best point of the grid then starts Levenberg-Marquardt on all five parameters. The grid
// spans angular frequencies of 0.5 to 1.5 times the guess, and decay rates from -0.2 to 1 times
// it: a best fit on the grid's edge is reported as not converged.
struct DampedCosine {
  double mean = 0.0;
  double amplitude = 0.0;
  double decay_rate = 0.0;
  double angular_frequency = 0.0;
  double phase = 0.0;
  double rms_residual = 0.0;
  bool converged = false;
};
DampedCosine fit_damped_cosine(const std::vector<double>& t, const std::vector<double>& y,
                               double angular_frequency_guess);

namespace detail {
// The variable projection's grid of fit_damped_cosine: grid_frequencies angular frequencies from
// 0.5 to 1.5 times the guess, grid_decays decay rates from -0.2 to 1 times it, evenly spaced.
constexpr int grid_frequencies = 101, grid_decays = 61;
constexpr double grid_frequency_low = 0.5, grid_frequency_high = 1.5; // times the guess
constexpr double grid_decay_low = -0.2, grid_decay_high = 1.0;        // times the guess
double grid_frequency(double guess, int frequency_index);
double grid_decay(double guess, int decay_index);
// The grid point of least residual over the points (t, y), with the linear part there: y is
// fitted by mean + exp(-g t) (a cos w t + b sin w t) at g = grid_decay(guess, decay_index) and
// w = grid_frequency(guess, frequency_index).
struct GridPoint {
  int decay_index = 0;
  int frequency_index = 0;
  double mean = 0.0;
  double a = 0.0;
  double b = 0.0;
  double residual = INFINITY; // the sum of the squared residuals
};
GridPoint damped_cosine_grid(const std::vector<double>& t, const std::vector<double>& y,
                             double guess);
} // namespace detail

// The circle (dimension 2) or sphere (3) through points (x, y[, z] of each, packed), by Kasa's
// algebraic least squares: |p|^2 = 2 c . p + (r^2 - |c|^2) is linear in c and r^2 - |c|^2,
// solved by QR. Exact for points on a circle; for noisy points it is the geometric fit to
// first order in the noise over the radius.
struct SphereFit {
  std::array<double, 3> center{};
  double radius = 0.0;
  double rms_residual = 0.0; // of |p - c| - r
  bool valid = false;        // at least dimension + 2 points, not all on a line (plane)
};
SphereFit fit_sphere(const std::vector<double>& points, int dimension);

} // namespace tensio
