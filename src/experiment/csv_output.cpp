#include "experiment/csv_output.h"

#include <cstdio>

#include "common/numbering.h"

namespace swarmsim {

std::string runs_csv(const Scene& scene, const ProtocolConfig& config,
                     const ProtocolResult& result) {
  std::string o =
      "algorithm,run,seed,drone,certified,fv,pl,oc,mc,evaluations,paper_fv_below_threshold,"
      "segment_crossings,seconds\n";
  char buf[512];
  for (const RunRecord& rec : result.records) {
    if (!rec.done) continue;
    const std::string& name = config.algorithms[rec.algorithm];
    for (std::size_t d = 0; d < rec.plan.drones.size(); ++d) {
      const DronePlan& dp = rec.plan.drones[d];
      const bool certified = d < rec.certified.size() && rec.certified[d];
      std::snprintf(buf, sizeof buf, "%s,%d,%s,%d,%d,%.10f,%.10f,%.10e,%.10e,%lld,%d,%d,%.6f\n",
                    name.c_str(), rec.run, seed_text(rec.plan.seed).c_str(), number_of(d),
                    certified ? 1 : 0, dp.cost.total, dp.cost.pl, dp.cost.oc, dp.cost.mc,
                    dp.evaluations, dp.cost.total < scene.planner.failure_threshold ? 1 : 0,
                    rec.crossings[d], dp.seconds);
      o += buf;
    }
  }
  return o;
}

std::string curves_csv(const std::vector<AlgorithmSummary>& summaries) {
  std::string o = "algorithm,drone,iteration,fv_run1,afv\n";
  char buf[256];
  for (const auto& s : summaries)
    for (int d = 0; d < s.drones; ++d)
      for (std::size_t t = 0; t < s.afv_curve[d].size(); ++t) {
        const double run1 = t < s.run1_curve[d].size() ? s.run1_curve[d][t] : s.run1_curve[d].back();
        std::snprintf(buf, sizeof buf, "%s,%d,%zu,%.10f,%.10f\n", s.name.c_str(), number_of(d),
                      t, run1, s.afv_curve[d][t]);
        o += buf;
      }
  return o;
}

}  // namespace swarmsim
