// oscillating_drop (methods.md, "Analytic references"): the y-extent is the distance from the
// centre of mass to the top particle (the paper's figure 9). The period comes from the zero
// crossings of the y-extent minus its mean, by linear interpolation, counted with a hysteresis
// of a quarter of the signal's standard deviation: T = 2 x the mean time between successive
// crossings. The amplitude of each half-period is its largest |deviation|;
// amplitude_decay is the last half-period's over the first's.
#include "references/oscillation.hpp"

#include <cmath>

namespace tensio {

double Oscillation::period_theory() const {
  const double R = equivalent_radius(scene_);
  const double pi = 3.14159265358979323846;
  if (scene_.dimension == 2)
    return 2.0 * pi * std::sqrt(scene_.rho0 * R * R * R / (6.0 * scene_.sigma));
  return 2.0 * pi / std::sqrt(8.0 * scene_.sigma / (scene_.rho0 * R * R * R));
}

std::vector<double> Oscillation::values(const Observation& o, const std::vector<Observation>&,
                                        const HostFields*) const {
  return {o.upper[1] - o.center_of_mass[1]};
}

nlohmann::json Oscillation::summary(const std::vector<Observation>& series,
                                    const HostFields*) const {
  const double theory = period_theory();
  nlohmann::json m = {{"period_theory", theory}};
  double mean = 0.0, square = 0.0;
  for (const auto& o : series) {
    mean += o.case_values.at(0);
    square += o.case_values.at(0) * o.case_values.at(0);
  }
  mean /= series.size();
  const double spread = std::sqrt(std::max(0.0, square / series.size() - mean * mean));
  // A crossing counts once the signal has gone past the hysteresis band on the other side, so
  // that noise near the mean (particle jitter) adds no crossings.
  const double band = 0.25 * spread;
  std::vector<double> crossings, amplitudes;
  double peak = 0.0, last_cross = series.front().time;
  int side = 0; // -1 below the band, +1 above, 0 not yet known
  for (std::size_t k = 1; k < series.size(); ++k) {
    const double a = series[k - 1].case_values[0] - mean, b = series[k].case_values[0] - mean;
    peak = std::max(peak, std::fabs(b));
    if ((a < 0.0) != (b < 0.0)) {
      const double t0 = series[k - 1].time, t1 = series[k].time;
      last_cross = t0 + (t1 - t0) * a / (a - b);
    }
    const int now = b > band ? 1 : (b < -band ? -1 : 0);
    if (now != 0 && now != side) {
      if (side != 0) {
        crossings.push_back(last_cross);
        amplitudes.push_back(peak);
        peak = 0.0;
      }
      side = now;
    }
  }
  m["zero_crossings"] = crossings.size();
  if (crossings.size() < 3) {
    m["period"] = nullptr;
    m["period_error"] = nullptr;
    return m;
  }
  const double period = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  m["period"] = period;
  m["period_error"] = std::fabs(period - theory) / theory;
  m["periods_observed"] = (crossings.back() - crossings.front()) / period;
  // amplitudes[k] belongs to the half-period ending at crossing k: the first complete one is 1
  m["amplitude_first"] = amplitudes[1];
  m["amplitude_last"] = amplitudes.back();
  m["amplitude_decay"] = amplitudes.back() / amplitudes[1];
  m["mean_y_extent"] = mean;
  return m;
}

} // namespace tensio
