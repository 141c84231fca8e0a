// The wall time a campaign has left, for its progress line (docs/campaigns.md).
#pragma once

#include <vector>

namespace swarmsim {

// The weights of the jobs still to run (job_weight), priced per planner by the seconds its
// finished jobs took per unit of weight (a planner with none finished yet at the mean price of
// all finished jobs), then divided by the parallelism seen so far (finished job seconds per
// elapsed second). Weights are a model; the prices correct it for each planner as soon as one
// of its jobs ends.
class TimeLeft {
 public:
  void pending(int planner, double weight);
  void finished(int planner, double weight, double seconds);
  double seconds(double elapsed) const;  // 0 until a job has finished.
  bool known() const;                    // Whether one has (seconds() means something).

 private:
  struct Class {
    double done_weight = 0, done_seconds = 0, left_weight = 0;
  };
  Class& of(int planner);
  Class done() const;  // The finished jobs of every planner: their weights and seconds summed.
  std::vector<Class> planners_;
};

}  // namespace swarmsim
