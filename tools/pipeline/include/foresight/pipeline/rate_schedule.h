#pragma once
/// A component that runs at a fixed simulated rate inside a loop stepped at another one (the SSC
/// model inside the camera loop, the evaluator, a study's samples): the one scheduler of them all.

namespace foresight {

class RateSchedule {
 public:
  /// Due first at `first_s`, then every `period_s` (simulated seconds).
  explicit RateSchedule(double period_s, double first_s = 0.0)
      : period_s_(period_s), next_s_(first_s) {}

  /// True once per period: at the first loop time at or past the next due time (with 1 ns of
  /// slack for times computed as k · dt), which then moves one period on.
  bool due(double t_s) {
    if (t_s + 1e-9 < next_s_) return false;
    next_s_ += period_s_;
    return true;
  }

 private:
  double period_s_, next_s_;
};

}  // namespace foresight
