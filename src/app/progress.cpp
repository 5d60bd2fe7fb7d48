#include "app/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace tensio {

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7)
    return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof(text), "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

Progress::Progress(double t_start, double t_end, int particles, bool quiet)
    : t_start_(t_start), t_end_(t_end), particles_(particles), quiet_(quiet),
      terminal_(isatty(fileno(stderr)) != 0), started_(std::chrono::steady_clock::now()) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::string Progress::line(long step, double time, double dt) const {
  const double wall = elapsed();
  const double done = (time - t_start_) / (t_end_ - t_start_);
  const double rate =
      wall > 0.0 ? static_cast<double>(step - first_step_) * particles_ / wall : 0.0;
  const double eta = done > 0.0 ? wall * (1.0 - done) / done : -1.0;
  char text[200];
  std::snprintf(text, sizeof(text),
                "step %ld  t = %.4e s (%3.0f %%)  dt = %.3e s  %.3e particle-steps/s  ETA %s", step,
                time, 100.0 * done, dt, rate, format_duration(eta).c_str());
  return text;
}

void Progress::update(long step, double time, double dt) {
  if (quiet_)
    return;
  if (first_step_ < 0) {
    first_step_ = step - 1;
    started_ = std::chrono::steady_clock::now();
  }
  const double wall = elapsed();
  if (terminal_) {
    if (wall - last_print_ < 0.25)
      return;
    last_print_ = wall;
    std::fprintf(stderr, "\r\033[K%s", line(step, time, dt).c_str());
    live_line_ = true;
    return;
  }
  const int decile = static_cast<int>(10.0 * (time - t_start_) / (t_end_ - t_start_));
  if (decile > last_decile_ || wall - last_print_ >= 30.0) {
    last_decile_ = decile;
    last_print_ = wall;
    std::fprintf(stderr, "%s\n", line(step, time, dt).c_str());
  }
}

void Progress::finish() {
  if (live_line_)
    std::fprintf(stderr, "\n");
  live_line_ = false;
}

} // namespace tensio
