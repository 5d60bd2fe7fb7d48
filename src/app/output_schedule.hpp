#pragma once
// When a run writes its periodic outputs (snapshots, diagnostics rows, checkpoints): at the first
// step with t >= next, after which next is the first multiple of the interval after t. The next
// time is computed by index, not by repeated addition, so the schedule advances whatever the
// interval's size against t (an interval below t's rounding gives one output a step, never a
// loop that cannot end).
#include <cmath>
#include <limits>

namespace tensio {

class OutputSchedule {
public:
  OutputSchedule(double next, double interval) : next_(next), interval_(interval) {}

  double next() const { return next_; }
  double interval() const { return interval_; }

  // Whether an output is due at t; if it is, the schedule moves past t.
  bool due(double t) {
    if (t < next_)
      return false;
    next_ = first_after(t, interval_);
    return true;
  }

  // The first multiple of interval strictly after t.
  static double first_after(double t, double interval) {
    const double next = (std::floor(t / interval) + 1.0) * interval;
    return next > t ? next : std::nextafter(t, std::numeric_limits<double>::infinity());
  }

private:
  double next_;
  double interval_;
};

} // namespace tensio
