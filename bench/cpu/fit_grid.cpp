// The damped-cosine fit alone (src/fits/fits.cpp, fit_damped_cosine) on a signal like an
// oscillating drop's deformation: 1602 samples over 3.8 periods, decaying, with Gaussian noise of
// a given fraction of the amplitude. Prints the least of five fits' times and the fit's
// parameters to all their digits, to compare two builds' values as well as their times. Built by
// hand, against this checkout's fits or another's (bench/results/cpu/fit_grid.md):
//   g++ -O3 -DNDEBUG -std=c++17 -Isrc -I/usr/include/eigen3 bench/cpu/fit_grid.cpp \
//     src/fits/fits.cpp -o /tmp/fit_grid
//   /tmp/fit_grid [noise_over_amplitude 0.05]
#include "fits/fits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

int main(int argc, char** argv) {
  const double noise_level = argc > 1 ? std::atof(argv[1]) : 0.05;
  const double pi = 3.141592653589793;
  const double w = 2.0 * pi / 0.021, g = 4.2, amplitude = 2e-7, mean = 1e-8;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, noise_level * amplitude);
  std::vector<double> t, y;
  for (int i = 0; i < 1602; ++i) {
    t.push_back(5e-5 * i);
    y.push_back(mean + amplitude * std::exp(-g * t.back()) * std::cos(w * t.back() + 0.7) +
                noise(rng));
  }
  double least = INFINITY;
  tensio::DampedCosine fit;
  for (int round = 0; round < 5; ++round) {
    const auto start = std::chrono::steady_clock::now();
    fit = tensio::fit_damped_cosine(t, y, 1.2 * w); // a guess 20 % off
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    least = std::min(least, took.count());
  }
  std::printf("%.4f s; w %.17g, decay %.17g, amplitude %.17g, phase %.17g, mean %.17g, rms "
              "%.17g, converged %d\n",
              least, fit.angular_frequency, fit.decay_rate, fit.amplitude, fit.phase, fit.mean,
              fit.rms_residual, fit.converged ? 1 : 0);
}
