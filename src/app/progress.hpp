#pragma once
// Progress of a long run on stderr: a live line on a terminal (step, t, dt, particle-steps per
// second, ETA), plain lines every 10 % of the run or every 30 s otherwise.
#include <chrono>
#include <string>

namespace tensio {

class Progress {
public:
  Progress(double t_start, double t_end, int particles, bool quiet);
  void update(long step, double time, double dt);
  void finish();

private:
  double elapsed() const;
  std::string line(long step, double time, double dt) const;

  double t_start_, t_end_;
  int particles_;
  bool quiet_, terminal_;
  long first_step_ = -1;
  std::chrono::steady_clock::time_point started_;
  double last_print_ = -1.0;
  int last_decile_ = 0;
  bool live_line_ = false;
};

std::string format_duration(double seconds);

} // namespace tensio
