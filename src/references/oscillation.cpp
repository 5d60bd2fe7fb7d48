// oscillating_drop (methods.md, "Analytic references"). Two signals per observation:
// - y_extent, the distance from the centre of mass to the top particle (the paper's figure 9);
// - deformation, the quadrupole <(y - y_c)^2> - <(x - x_c)^2> over the particles: for a shape
//   R (1 + e cos 2 theta) it is -e R^2 + O(e^2), and in 3D for R (1 + e P2(cos theta)) about the
//   x axis (cases/oscillating_sphere.toml) -(3/5) e R^2: a mode-2 signal without the
//   single-particle noise of the extent.
// The period and the decay rate come from a damped cosine fitted to the deformation over the
// whole run (fits/fits.hpp): T = 2 pi / omega, against eq. 24, and the amplitude's decay rate
// against linear theory, 4 nu / R^2 in 2D (5 nu / R^2 in 3D): Rayleigh's inviscid frequency and
// Lamb's small-viscosity decay rate. The *_normal_mode metrics take instead the viscous normal
// mode (fits/normal_mode.hpp), exact in linear theory at any viscosity: its stress-free surface
// layer lowers the damping by a share of order sqrt(Oh) (4.3 % below Lamb's, and omega 0.065 %
// below omega0, for cases/oscillating_small.toml).
// The zero crossings of the y-extent (T = 2 x the mean time between crossings, with a hysteresis
// of a quarter of its standard deviation) give period_zero_crossings and the half-period
// amplitudes, amplitude_decay being the last one's over the first's.
#include "references/oscillation.hpp"

#include "fits/fits.hpp"
#include "kernels/constants.hpp"

#include <cmath>

namespace tensio {
namespace {

constexpr int mode = 2;

} // namespace

double Oscillation::angular_frequency_theory() const {
  const double R = equivalent_radius(scene_);
  const double n = mode;
  const double shape = scene_.dimension == 2 ? n * (n * n - 1.0) : n * (n - 1.0) * (n + 2.0);
  return std::sqrt(shape * scene_.sigma / (scene_.rho0 * R * R * R));
}

double Oscillation::period_theory() const {
  return 2.0 * pi / angular_frequency_theory();
}

double Oscillation::decay_rate_theory() const {
  const double R = equivalent_radius(scene_);
  const double n = mode, nu = scene_.mu / scene_.rho0;
  return (scene_.dimension == 2 ? 2.0 * n * (n - 1.0) : (n - 1.0) * (2.0 * n + 1.0)) * nu / (R * R);
}

NormalMode Oscillation::normal_mode() const {
  return viscous_normal_mode(scene_.dimension, mode, equivalent_radius(scene_), scene_.rho0,
                             scene_.sigma, scene_.mu);
}

std::vector<double> Oscillation::values(const Observation& o, const std::vector<Observation>&,
                                        const HostFields* fields) const {
  const HostField& x = *find_field(*fields, "x");
  double quadrupole = 0.0;
  const int n = x.count(), c = x.components;
  for (int i = 0; i < n; ++i) {
    const double dx = x.real[static_cast<std::size_t>(c) * i] - o.center_of_mass[0];
    const double dy = x.real[static_cast<std::size_t>(c) * i + 1] - o.center_of_mass[1];
    quadrupole += dy * dy - dx * dx;
  }
  return {o.upper[1] - o.center_of_mass[1], n > 0 ? quadrupole / n : 0.0};
}

namespace {

// The zero crossings of the y-extent and the largest deviation of each half-period.
struct Crossings {
  std::vector<double> times, amplitudes;
  double mean = 0.0;
};

Crossings zero_crossings(const std::vector<Observation>& series) {
  Crossings c;
  double square = 0.0;
  for (const auto& o : series) {
    c.mean += o.case_values.at(0);
    square += o.case_values.at(0) * o.case_values.at(0);
  }
  c.mean /= series.size();
  const double spread = std::sqrt(std::max(0.0, square / series.size() - c.mean * c.mean));
  // A crossing counts once the signal has gone past the hysteresis band on the other side, so
  // that noise near the mean (particle jitter) adds no crossings.
  const double band = 0.25 * spread;
  double peak = 0.0, last_cross = series.front().time;
  int side = 0; // -1 below the band, +1 above, 0 not yet known
  for (std::size_t k = 1; k < series.size(); ++k) {
    const double a = series[k - 1].case_values[0] - c.mean, b = series[k].case_values[0] - c.mean;
    peak = std::max(peak, std::fabs(b));
    if ((a < 0.0) != (b < 0.0)) {
      const double t0 = series[k - 1].time, t1 = series[k].time;
      last_cross = t0 + (t1 - t0) * a / (a - b);
    }
    const int now = b > band ? 1 : (b < -band ? -1 : 0);
    if (now != 0 && now != side) {
      if (side != 0) {
        c.times.push_back(last_cross);
        c.amplitudes.push_back(peak);
        peak = 0.0;
      }
      side = now;
    }
  }
  return c;
}

} // namespace

nlohmann::json Oscillation::summary(const std::vector<Observation>& series,
                                    const HostFields*) const {
  const double theory = period_theory(), decay_theory = decay_rate_theory();
  nlohmann::json m = {{"period_theory", theory}, {"decay_rate_theory", decay_theory}};
  const NormalMode exact = normal_mode();
  if (exact.converged) {
    m["period_normal_mode"] = 2.0 * pi / exact.angular_frequency;
    m["decay_rate_normal_mode"] = exact.decay_rate;
  }
  std::vector<double> t, deformation;
  for (const auto& o : series) {
    t.push_back(o.time);
    deformation.push_back(o.case_values.at(1));
  }
  const DampedCosine fit = fit_damped_cosine(t, deformation, angular_frequency_theory());
  m["fit_converged"] = fit.converged;
  if (fit.converged) {
    const double period = 2.0 * pi / fit.angular_frequency;
    m["period"] = period;
    m["period_error"] = std::fabs(period - theory) / theory;
    m["period_error_signed"] = (period - theory) / theory;
    m["decay_rate"] = fit.decay_rate;
    m["decay_rate_error"] = decay_theory > 0.0
                                ? nlohmann::json((fit.decay_rate - decay_theory) / decay_theory)
                                : nlohmann::json(nullptr);
    if (exact.converged) {
      const double period_exact = 2.0 * pi / exact.angular_frequency;
      m["period_error_normal_mode"] = std::fabs(period - period_exact) / period_exact;
      m["period_error_normal_mode_signed"] = (period - period_exact) / period_exact;
      m["decay_rate_error_normal_mode"] =
          exact.decay_rate > 0.0
              ? nlohmann::json((fit.decay_rate - exact.decay_rate) / exact.decay_rate)
              : nlohmann::json(nullptr);
    }
    m["periods_fitted"] = (t.back() - t.front()) / period;
    m["deformation_amplitude"] = fit.amplitude;
    m["fit_rms_over_amplitude"] = fit.rms_residual / fit.amplitude;
  } else {
    for (const char* k :
         {"period", "period_error", "period_error_signed", "decay_rate", "decay_rate_error"})
      m[k] = nullptr;
  }
  for (const char* k : {"period_normal_mode", "decay_rate_normal_mode", "period_error_normal_mode",
                        "period_error_normal_mode_signed", "decay_rate_error_normal_mode"})
    if (!m.contains(k))
      m[k] = nullptr;
  const Crossings c = zero_crossings(series);
  m["zero_crossings"] = c.times.size();
  m["mean_y_extent"] = c.mean;
  if (c.times.size() >= 3) {
    const double period = 2.0 * (c.times.back() - c.times.front()) / (c.times.size() - 1);
    m["period_zero_crossings"] = period;
    m["periods_observed"] = (c.times.back() - c.times.front()) / period;
    // amplitudes[k] belongs to the half-period ending at crossing k: the first complete one is 1
    m["amplitude_first"] = c.amplitudes[1];
    m["amplitude_last"] = c.amplitudes.back();
    m["amplitude_decay"] = c.amplitudes.back() / c.amplitudes[1];
  }
  return m;
}

} // namespace tensio
