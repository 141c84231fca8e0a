#include "experiment/tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/number_format.h"
#include "common/numbering.h"
#include "experiment/paper_values.h"
#include "experiment/statistics.h"

namespace swarmsim {
namespace {

// A number or "n/a" (NaN), the tables' spelling of a value the paper's table has lost; the
// formats are src/common/number_format.h's.
std::string num(double v, const char* f = "%.4f") { return std::isnan(v) ? "n/a" : format_doubles(f, v); }
std::string pct(double v) { return std::isnan(v) ? "n/a" : format_doubles("%+.3f", v); }

// Percent change of a against b: 100 (a - b) / b.
double change(double a, double b) { return 100.0 * (a - b) / b; }

const AlgorithmSummary* find(const std::vector<AlgorithmSummary>& s, const std::string& name) {
  for (const auto& a : s)
    if (a.name == name) return &a;
  return nullptr;
}

std::string drone_header(int drones, const char* prefix) {
  std::string h;
  for (int d = 1; d <= drones; ++d) h += format_text(" %s%d |", prefix, d);
  return h;
}

// The paper's stated setting (its Table 1 and eq. 1): a 16 km cube and five drones at these
// starts and goals (m, from the space's lower corner, so --shift keeps it).
bool same(Vec3 a, Vec3 b) { return distance(a, b) <= 1e-6; }

std::string rule(int columns) {
  std::string r = "|";
  for (int i = 0; i < columns; ++i) r += " --- |";
  return r + "\n";
}

// Certified paths and the formation's length (not in the paper), the first table: whether the
// planners' paths can be flown.
std::string certified_table(const std::vector<AlgorithmSummary>& s) {
  std::string o;
  o += "## Certified paths and formation length (not in the paper)\n\n";
  o += "Certified (check_feasibility, docs/flight.md): every segment at least the corridor plus "
       "the drone radius from every obstacle surface and above the ground, every waypoint inside "
       "the flying space, every other path at least max(sd, twice that margin) away. A certified "
       "success is a run whose every path is certified and below the paper's failure threshold. "
       "Length ratio: the formation's summed path length over its summed start-goal "
       "distances.\n\n";
  o += "| algorithm | certified paths | certified runs | certified successes | length ratio "
       "mean | length ratio max | mean time (s) |\n";
  o += rule(7);
  for (const auto& a : s) {
    double worst = 0;
    for (double r : a.length_ratio) worst = std::isnan(r) ? r : std::max(worst, r);
    o += format_text("| %s | %d of %d | %d of %d | %d of %d | %.5f | %.5f | %.3f |\n", a.name.c_str(),
             a.certified_paths, a.runs * a.drones, a.certified_runs, a.runs,
             a.certified_success_runs, a.runs, a.mean_length_ratio, worst, a.mean_seconds);
  }
  return o + "\n";
}

}  // namespace

bool is_paper_scene(const Scene& scene) {
  if (scene.drones.size() != 5 || !same(scene.upper - scene.lower, {16000, 16000, 16000}))
    return false;
  for (int d = 0; d < 5; ++d) {
    const Vec3 start{200, 800.0 + 3000 * d, 350}, goal{16000, 4000.0 + 3000 * d, 350};
    if (!same(scene.drones[d].start - scene.lower, start) ||
        !same(scene.drones[d].goal - scene.lower, goal))
      return false;
  }
  return true;
}

namespace {

// What every table reads: the run, the scene's planner settings, SCA and iSCA (the paper's
// references, when run) and whether the paper's values are shown (on its scene only).
struct TableInput {
  const Scene& scene;
  const ProtocolConfig& config;
  const std::vector<AlgorithmSummary>& s;
  const BenchInfo& info;
  const PlannerSettings& p;
  int drones;
  const AlgorithmSummary* sca;
  const AlgorithmSummary* isca;
  bool paper;
};

// 1 - What was run.
std::string what_was_run(const TableInput& in) {
  const Scene& scene = in.scene;
  const ProtocolConfig& config = in.config;
  const std::vector<AlgorithmSummary>& s = in.s;
  const PlannerSettings& p = in.p;
  const int drones = in.drones;
  const bool paper = in.paper;
  std::string o;
  long long evaluations = 0;
  for (const auto& a : s) evaluations += static_cast<long long>(a.mean_evaluations * a.runs);
  o += "# Monte-Carlo comparison: scene " + scene.name + "\n\n";
  o += "Command: `" + in.info.command + "`\n\n";
  o += format_text("%d runs per algorithm, base seed %s (run r uses derive_seed(seed, r), the same for "
           "every algorithm), %d drone(s), N = %d, T = %d, D = %d, alpha = %g, sd = %g m, cost %s, "
           "boundary %s, the paper's failure criterion FV >= %g.\n\n",
           config.runs, seed_text(config.seed).c_str(), drones, p.population, p.iterations,
           p.waypoints, p.alpha, p.safety_distance, to_string(p.cost), to_string(p.boundary),
           p.failure_threshold);
  o += format_text("Whole protocol: %lld cost evaluations, wall time %.2f s on %d threads.\n\n",
           evaluations, in.info.seconds, in.info.threads);
  if (paper) {
    o += "Paper values are those that survive in its text and Tables 6, 8, 11 "
         "(src/experiment/paper_values.h, docs/paper-reading.md); n/a where the paper's table is "
         "lost. Formation FV is the sum of the drones' FV.\n\n";
    if (p.population != 300 || p.iterations != 150)
      o += "The paper ran N = 300, T = 150: with this budget its values are a loose guide.\n\n";
  } else {
    o += format_text("Not the paper's scene (its 16 km cube and the five drones of its Table 1): no paper "
             "values are shown, and FV >= %g (planner.failure_threshold) is the paper's failure "
             "criterion, not a measure of this scene. Whether a path can be flown is the "
             "certificate's (first table). Formation FV is the sum of the drones' FV.\n\n",
             p.failure_threshold);
  }
  o += certified_table(s);
  return o;
}

// 2 - Tables 5, 9: AFV (the paper's columns on its scene only).
std::string afv_table(const TableInput& in) {
  const std::vector<AlgorithmSummary>& s = in.s;
  const PlannerSettings& p = in.p;
  const int drones = in.drones;
  const AlgorithmSummary* sca = in.sca;
  const AlgorithmSummary* isca = in.isca;
  const bool paper = in.paper;
  std::string o;
  o += "## AFV per drone and of the formation (Tables 5, 9)\n\n";
  o += format_text("FV: cost %s of the path each algorithm returns, for every algorithm (cmaes-shortcut "
           "optimises the segment-aware cost and is scored in this one too); AFV: its "
           "mean over the runs, the last point of the AFV curve (curves.csv). ",
           to_string(p.cost));
  o += "Change vs SCA = 100 (AFV - AFV_SCA) / AFV_SCA; iSCA vs it = 100 (AFV_iSCA - AFV) / AFV "
       "(negative: iSCA lower, the paper's \"x % lower than\").\n\n";
  o += "| algorithm |" + drone_header(drones, "drone ") + " formation | vs SCA (%) |" +
       (paper ? " paper vs SCA (%) |" : "") + " iSCA vs it (%) |" +
       (paper ? " paper iSCA vs it (%) |" : "") + "\n";
  o += rule(drones + (paper ? 6 : 4));
  for (const auto& a : s) {
    const PaperValues pv = paper_values(a.name);
    o += "| " + a.name + " |";
    for (int d = 0; d < drones; ++d) o += " " + num(a.afv[d]) + " |";
    o += " " + num(a.formation_afv) + " |";
    o += " " + (sca ? pct(change(a.formation_afv, sca->formation_afv)) : "n/a") + " |";
    if (paper) o += " " + pct(pv.afv_vs_sca) + " |";
    o += " " + (isca ? pct(change(isca->formation_afv, a.formation_afv)) : "n/a") + " |";
    if (paper) o += " " + pct(pv.isca_afv_vs) + " |";
    o += "\n";
  }
  return o;
}

// 3 - Tables 6, 11: AMI.
std::string ami_table(const TableInput& in) {
  const std::vector<AlgorithmSummary>& s = in.s;
  const int drones = in.drones;
  const bool paper = in.paper;
  std::string o;
  o += "\n## Average minimum iterations (Tables 6, 11)\n\n";
  o += "AMI of a drone: the first t >= 20 with |AFV(t-20) - AFV(t)| < 0.001, where AFV(t) is the "
       "mean over the runs of the FV of the path the algorithm would return after iteration t "
       "(its best FV so far; for cmaes-shortcut, its shortcut path's, which can rise) "
       "and AFV(0) is the initial population's; FAMI: the mean over the drones. \">T\" marks a drone whose AFV never met the "
       "criterion (counted as T in FAMI, which is then a lower bound, marked >=).\n\n";
  o += "| algorithm |" + drone_header(drones, "drone ") + " FAMI |" +
       (paper ? " paper FAMI | paper per drone |" : "") + "\n";
  o += rule(drones + (paper ? 4 : 2));
  for (const auto& a : s) {
    const PaperValues pv = paper_values(a.name);
    o += "| " + a.name + " |";
    for (int d = 0; d < drones; ++d)
      o += a.ami[d] >= 0 ? format_text(" %d |", a.ami[d]) : format_text(" >%d |", a.last_iteration);
    o += format_text(" %s%.1f |", a.formation_ami_censored ? ">=" : "", a.formation_ami);
    if (paper) {
      o += " " + num(pv.formation_ami, "%.1f") + " |";
      std::string per;
      for (int v : pv.drone_ami) per += (per.empty() ? "" : "/") + std::to_string(v);
      o += " " + (per.empty() ? "n/a" : per) + " |";
    }
    o += "\n";
  }
  return o;
}

// 4 - Tables 7, 10: failures by the paper's criterion.
std::string failure_table(const TableInput& in) {
  const std::vector<AlgorithmSummary>& s = in.s;
  const PlannerSettings& p = in.p;
  const int drones = in.drones;
  const AlgorithmSummary* sca = in.sca;
  const AlgorithmSummary* isca = in.isca;
  const bool paper = in.paper;
  std::string o;
  o += "\n## Failure number and rate by the paper's criterion, FV >= " +
       format_text("%g", p.failure_threshold) + " (Tables 7, 10)\n\n";
  o += "FN per drone: runs in which that drone's FV reached the paper's threshold; AFN: failures "
       "per formation (FN / runs); FR: FN / (runs x drones). Improvement vs SCA = 100 (FR_SCA - "
       "FR) / FR_SCA; iSCA vs it = 100 (FR - FR_iSCA) / FR.\n\n";
  o += "| algorithm |" + drone_header(drones, "FN ") + " FN | AFN | FR (%) | vs SCA (%) |" +
       (paper ? " paper vs SCA (%) |" : "") + " iSCA vs it (%) |" +
       (paper ? " paper iSCA vs it (%) |" : "") + "\n";
  o += rule(drones + (paper ? 8 : 6));
  for (const auto& a : s) {
    const PaperValues pv = paper_values(a.name);
    o += "| " + a.name + " |";
    for (int d = 0; d < drones; ++d) o += format_text(" %d |", a.failures[d]);
    o += format_text(" %d | %.3f | %.2f |", a.failure_total, static_cast<double>(a.failure_total) / a.runs,
             100 * a.failure_rate);
    auto improvement = [](double base, double x) {
      return base > 0 ? 100 * (base - x) / base : NAN;
    };
    o += " " + (sca ? pct(improvement(sca->failure_rate, a.failure_rate)) : "n/a") + " |";
    if (paper) o += " " + pct(pv.failure_vs_sca) + " |";
    o += " " + (isca ? pct(improvement(a.failure_rate, isca->failure_rate)) : "n/a") + " |";
    if (paper) o += " " + pct(pv.isca_failure_vs) + " |";
    o += "\n";
  }
  return o;
}

// 5 - Tables 8, 12: running time.
std::string time_table(const TableInput& in) {
  const std::vector<AlgorithmSummary>& s = in.s;
  const int drones = in.drones;
  const AlgorithmSummary* sca = in.sca;
  const AlgorithmSummary* isca = in.isca;
  const bool paper = in.paper;
  std::string o;
  o += "\n## Formation running time (Tables 8, 12)\n\n";
  o += format_text("Mean over the runs of one formation's wall time (%d drone%s planned in order, one "
           "thread; runs in parallel share the machine). Improvement vs SCA = 100 (t_SCA - t) / "
           "t_SCA; iSCA vs it = 100 (t - t_iSCA) / t.",
           drones, drones == 1 ? "" : "s");
  o += paper ? " The paper's times are MATLAB on a 3.7 GHz machine.\n\n" : "\n\n";
  o += std::string("| algorithm | time (s) | evaluations | vs SCA (%) | iSCA vs it (%) |") +
       (paper ? " paper time (s) | paper vs SCA (%) | paper iSCA vs it (%) |" : "") + "\n";
  o += rule(paper ? 8 : 5);
  for (const auto& a : s) {
    const PaperValues pv = paper_values(a.name);
    o += format_text("| %s | %.4f | %.0f |", a.name.c_str(), a.mean_seconds, a.mean_evaluations);
    o += " " + (sca ? pct(100 * (sca->mean_seconds - a.mean_seconds) / sca->mean_seconds) : "n/a") +
         " |";
    o += " " + (isca ? pct(100 * (a.mean_seconds - isca->mean_seconds) / a.mean_seconds) : "n/a") +
         " |";
    if (paper)
      o += " " + num(pv.formation_seconds, "%.4f") + " | " + pct(pv.seconds_vs_sca) + " | " +
           pct(pv.isca_seconds_vs) + " |";
    o += "\n";
  }
  return o;
}

// 6 - Beyond the paper: distribution and tests.
std::string distribution_table(const TableInput& in) {
  const std::vector<AlgorithmSummary>& s = in.s;
  const AlgorithmSummary* isca = in.isca;
  std::string o;
  o += "\n## Formation FV distribution and rank-sum test vs iSCA (not in the paper)\n\n";
  o += "Median and interquartile range (type-7 quantiles) of the formation FV over the runs. "
       "Wilcoxon rank-sum (Mann-Whitney U) of each algorithm's formation FV against iSCA's: "
       "midranks, normal approximation with tie and continuity correction, two-sided; p adjusted "
       "by Holm over the algorithms compared. A = U / (n n'): the probability that the "
       "algorithm's formation FV exceeds iSCA's (ties 1/2); A > 0.5 means iSCA is better.\n\n";
  o += "| algorithm | median | Q1 | Q3 | IQR | U | z | A | p | p (Holm) | significant (0.05) |\n";
  o += rule(11);
  std::vector<RankSumResult> tests(s.size());
  std::vector<double> raw;
  std::vector<std::size_t> tested;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!isca || &s[i] == isca) continue;
    tests[i] = rank_sum_test(s[i].formation_fv, isca->formation_fv);
    raw.push_back(tests[i].p);
    tested.push_back(i);
  }
  const std::vector<double> adjusted = holm_adjust(raw);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& a = s[i];
    const double q1 = quantile(a.formation_fv, 0.25), q3 = quantile(a.formation_fv, 0.75);
    o += format_text("| %s | %.4f | %.4f | %.4f | %.4f |", a.name.c_str(), median(a.formation_fv), q1, q3,
             q3 - q1);
    std::size_t k = 0;
    while (k < tested.size() && tested[k] != i) ++k;
    if (k == tested.size()) {
      o += " - | - | - | - | - | reference |\n";
      continue;
    }
    const RankSumResult& t = tests[i];
    o += format_text(" %.1f | %+.3f | %.3f | %.3g | %.3g | %s |\n", t.u, t.z, t.a12, t.p, adjusted[k],
             adjusted[k] < 0.05 ? "yes" : "no");
  }
  return o;
}

// 7 - Beyond the paper: segment crossings.
std::string crossings_table(const TableInput& in) {
  const std::vector<AlgorithmSummary>& s = in.s;
  const int drones = in.drones;
  std::string o;
  o += "\n## Segments through obstacles (not in the paper)\n\n";
  o += "The cost of eqs 8-9 sees only the waypoints. A segment between consecutive waypoints "
       "crosses an obstacle when its distance to the sphere's centre is below R. Paths: run x "
       "drone.\n\n";
  o += "| algorithm |" + drone_header(drones, "segments ") +
       " paths crossing | crossing rate (%) | crossing yet FV < threshold |\n";
  o += rule(drones + 4);
  for (const auto& a : s) {
    o += "| " + a.name + " |";
    for (int d = 0; d < drones; ++d) o += format_text(" %d |", a.crossing_segments[d]);
    const int paths = a.runs * a.drones;
    o += format_text(" %d of %d | %.2f | %d |\n", a.paths_crossing, paths, 100.0 * a.paths_crossing / paths,
             a.paths_crossing_passed);
  }
  return o;
}

}  // namespace

std::string tables_markdown(const Scene& scene, const ProtocolConfig& config,
                            const std::vector<AlgorithmSummary>& s, const BenchInfo& info) {
  const TableInput in{scene, config, s, info, scene.planner, static_cast<int>(scene.drones.size()),
                      find(s, "sca"), find(s, "isca"), is_paper_scene(scene)};
  return what_was_run(in) + afv_table(in) + ami_table(in) + failure_table(in) + time_table(in) +
         distribution_table(in) + crossings_table(in);
}

}  // namespace swarmsim
