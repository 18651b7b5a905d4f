#include <cmath>
#include <limits>

#include "popsim/core/error.hpp"
#include "popsim/meanfield/detail/step_planner.hpp"

namespace popsim {

UniformGrid::UniformGrid(double step) : step_(step) {
  const double per_unit = std::round(1.0 / step);
  if (per_unit >= 1.0 && per_unit * step == 1.0) per_unit_ = per_unit;
}

StepPlanner::StepPlanner(double step, double output_step, Time horizon, double merge_tolerance)
    : step_grid_(step), output_grid_(output_step), tolerance_(merge_tolerance) {
  if (!(step > 0.0) || !std::isfinite(step))
    throw InputError(InputLocation{"", 0, "meanfield.step"}, "must be a positive number");
  if (!(output_step > 0.0) || !std::isfinite(output_step))
    throw InputError(InputLocation{"", 0, "time.output_step"}, "must be a positive number");
  if (!(horizon >= 0.0) || !std::isfinite(horizon))
    throw InputError(InputLocation{"", 0, "time.horizon"}, "must be a non-negative number");
  // The relative slack lets a horizon of 30 with output step 0.1 have its row at t = 30.
  last_output_ = static_cast<long>(std::floor(horizon / output_step * (1.0 + 1e-12) + 1e-9));
  next_grid_time_ = step_grid_(next_grid_);
  next_output_time_ = output_grid_(next_output_);
  end_time_ = output_grid_(last_output_);
}

Time StepPlanner::planned_end() {
  while (!breakpoints_.empty() && breakpoints_.top() <= now_ + tolerance_) breakpoints_.pop();
  const Time output = next_output_time_;
  const Time grid = next_grid_time_;
  const Time breakpoint =
      breakpoints_.empty() ? std::numeric_limits<Time>::infinity() : breakpoints_.top();
  const Time earliest = std::min({output, grid, breakpoint});
  if (output - earliest <= tolerance_) return output;
  if (grid - earliest <= tolerance_) return grid;
  return breakpoint;
}

bool StepPlanner::advance(Time t, Time& output_time) {
  now_ = t;
  while (next_grid_time_ <= now_ + tolerance_) next_grid_time_ = step_grid_(++next_grid_);
  while (!breakpoints_.empty() && breakpoints_.top() <= now_ + tolerance_) breakpoints_.pop();
  const Time output = next_output_time_;
  if (next_output_ <= last_output_ && std::abs(output - now_) <= tolerance_) {
    output_time = output;
    next_output_time_ = output_grid_(++next_output_);
    return true;
  }
  return false;
}

void StepPlanner::add_breakpoint(Time t) {
  if (t > now_ + tolerance_ && t < end_time() - tolerance_) breakpoints_.push(t);
}

}  // namespace popsim
