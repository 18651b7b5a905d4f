// Where the mean-field steps end. Every step ends on the nearest of: the next point of the step
// grid k * h, the next output time m * output_step, the next breakpoint (a time where the
// solution loses smoothness: t = d_ji, t_k + d_ji after a rate change, and so on). Grid and
// output times come from integer counters (never t += h); breakpoints are exact sums
// t_event + d. Candidates closer than the merge tolerance are one time, the output time or grid
// point winning, so no step is shorter than that tolerance and no time is visited twice.
#pragma once

#include <functional>
#include <queue>
#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

// The times k * step of a uniform grid, computed as k / (1 / step) when 1 / step is an integer:
// then 3 * 0.1 is 0.3, the number a user wrote, not 0.30000000000000004.
class UniformGrid {
 public:
  explicit UniformGrid(double step);
  Time operator()(long k) const {
    const double kd = static_cast<double>(k);
    return per_unit_ > 0.0 ? kd / per_unit_ : kd * step_;
  }

 private:
  double step_;
  double per_unit_ = 0.0;  // 1 / step when that is an integer, else 0
};

inline Time grid_time(long k, double step) {
  return UniformGrid(step)(k);
}

class StepPlanner {
 public:
  // Outputs at m * output_step for m = 0, 1, ... while m * output_step <= horizon (within
  // rounding); integration ends at the last of them.
  StepPlanner(double step, double output_step, Time horizon, double merge_tolerance);

  Time now() const { return now_; }
  Time end_time() const { return end_time_; }
  bool finished() const { return next_output_ > last_output_; }
  long outputs() const { return last_output_ + 1; }
  double merge_tolerance() const { return tolerance_; }

  // The end of the next planned step.
  Time planned_end();
  // Moves to t (a planned end, or an earlier time where the solution has a kink). Returns true
  // when t is an output time; then `output_time` is that time as the user's grid has it.
  bool advance(Time t, Time& output_time);
  // Ignored when not after now (beyond the merge tolerance) or beyond the end.
  void add_breakpoint(Time t);

 private:
  UniformGrid step_grid_;
  UniformGrid output_grid_;
  double tolerance_;
  long last_output_;
  long next_grid_ = 1;
  long next_output_ = 1;
  // step_grid_(next_grid_), output_grid_(next_output_) and output_grid_(last_output_), kept
  // (each is a division, and the planner asks for them every step).
  Time next_grid_time_ = 0.0;
  Time next_output_time_ = 0.0;
  Time end_time_ = 0.0;
  Time now_ = 0.0;
  std::priority_queue<Time, std::vector<Time>, std::greater<>> breakpoints_;
};

}  // namespace popsim
