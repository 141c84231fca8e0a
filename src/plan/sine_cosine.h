// The Sine Cosine Algorithm family, one update rule with three switches:
//   SCA:  Mirjalili, "SCA: A Sine Cosine Algorithm for solving optimization problems",
//         Knowledge-Based Systems 96 (2016) 120-133: uniform initialisation, linear r1 (eq. 19),
//         update with |r3 G - X| (eq. 18).
//   iSCA: Pachung, Pandya, Nagar, Bansal, "Efficient 3D Path Planning for Drone Swarm Using
//         Improved Sine Cosine Algorithm", SN Computer Science (2024): logistic-map initialisation
//         (eqs 20-23), r1new = gamma exp(-t^2 / (beta T)^2) (eq. 24), convergence factor
//         CF = beta (1 - t/T) (eq. 25), update CF X + r1new sin|cos(r2) (r3 G - X) (eq. 26).
//   RCN:  the same paper's Fig. 3: uniform initialisation + eqs 24-26.
//   CL:   the same paper's Fig. 4: chaotic initialisation + SCA's r1 and update.
//   iSCA-origin-free (ours, not the paper's): iSCA's chaotic initialisation, eq. 24 and CF of
//         eq. 25, with eq. 26 applied to the offset from the destination instead of to the
//         position: X <- G + CF (X - G) + r1new sin|cos(r2) r3 (G - X). Its moves, and so its
//         results, do not depend on where the coordinate origin is (eq. 26 and SCA's r3 G do);
//         docs/results.md, "iSCA without the origin bias (ours)".
// Readings (docs/paper-reading.md): r3 is drawn in (0, 2) as in Mirjalili's code (the paper
// prints (0, 1)); iteration 0 is the initial population and t = 1..T are T update iterations,
// so a run costs N (T + 1) evaluations; SCA's a is the scene's beta (both are 2).
#pragma once

#include "plan/algorithm.h"

namespace swarmsim {

class SineCosine final : public Algorithm {
 public:
  enum class Variant { kSCA, kISCA, kRCN, kCL, kISCAOriginFree };

  SineCosine(Variant variant, const PlannerSettings& settings);
  std::string name() const override;
  OptimizeResult optimize(const Problem& problem, Rng& rng) const override;

 private:
  Variant variant_;
  bool chaotic_init_;        // eqs 20-23 instead of uniform.
  bool exponential_r1_;      // eq. 24 instead of eq. 19.
  bool convergence_factor_;  // eq. 26 (CF X, no absolute value) instead of eq. 18.
  bool origin_free_;         // eq. 26 on offsets from the destination G (with CF).
  PlannerSettings s_;
};

}  // namespace swarmsim
