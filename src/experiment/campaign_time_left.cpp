// The progress line's time left: each planner's remaining jobs priced by its finished ones.
#include "experiment/campaign_time_left.h"

#include <algorithm>
#include <stdexcept>

namespace swarmsim {

TimeLeft::Class& TimeLeft::of(int planner) {
  if (planner < 0) throw std::invalid_argument("TimeLeft: negative planner index");
  if (planners_.size() <= static_cast<std::size_t>(planner)) planners_.resize(planner + 1);
  return planners_[planner];
}

void TimeLeft::pending(int planner, double weight) { of(planner).left_weight += weight; }

void TimeLeft::finished(int planner, double weight, double seconds) {
  Class& c = of(planner);
  c.done_weight += weight, c.done_seconds += seconds, c.left_weight -= weight;
}

TimeLeft::Class TimeLeft::done() const {
  Class all;
  for (const Class& c : planners_) all.done_weight += c.done_weight, all.done_seconds += c.done_seconds;
  return all;
}

bool TimeLeft::known() const {
  const Class all = done();
  return all.done_weight > 0 && all.done_seconds > 0;
}

double TimeLeft::seconds(double elapsed) const {
  if (!known()) return 0;
  const Class all = done();
  const double weight = all.done_weight, seconds = all.done_seconds;
  double left = 0;  // Job seconds still to run.
  for (const Class& c : planners_)
    left += std::max(0.0, c.left_weight) *
            (c.done_weight > 0 ? c.done_seconds / c.done_weight : seconds / weight);
  return left * elapsed / seconds;
}

}  // namespace swarmsim
