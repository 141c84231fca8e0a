// swarmsim plan SCENE [--algo NAME] [--seed S] [--out DIR]
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "common/atomic_file.h"
#include "common/number_format.h"
#include "common/numbering.h"
#include "plan/paths_io.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"

namespace swarmsim {

int run_plan(int argc, char** argv) {
  // Every name the registry knows, in its order.
  std::string names;
  for (const auto* list : {&algorithm_names(), &extra_algorithm_names()})
    for (const std::string& n : *list) names += n + ", ";
  std::vector<OptionSpec> specs = {
      {"--algo", true, names.substr(0, names.size() - 2) + " (default isca)"},
      {"--out", true, "output directory (default renders/plan-SCENE-ALGO)"},
      {"--help", false, "this text"}};
  for (auto& s : scene_option_specs()) specs.push_back(s);
  const Args args(argc, argv, 2, specs);
  if (args.has("--help")) {
    std::fputs(usage("swarmsim plan SCENE [options]", specs).c_str(), stdout);
    return 0;
  }
  // 1 - Everything is checked before anything is written.
  const Scene scene = load_scene_with_overrides(args);
  const std::string algo_name = args.get("--algo", "isca");
  const auto algorithm = make_algorithm(algo_name, scene.planner);
  const std::uint64_t seed = seed_of(args, scene);
  const std::string out = args.get("--out", "renders/plan-" + file_safe(scene.name) + "-" + algo_name);
  ensure_output_dir(out);

  // 2 - Plan, one drone after another.
  const PlannerSettings& p = scene.planner;
  std::printf("swarmsim plan: scene %s, algorithm %s, seed %s, %s, cost %s\n", scene.name.c_str(),
              algo_name.c_str(), seed_text(seed).c_str(), budget_text(algo_name, p).c_str(),
              to_string(p.cost));
  if (args.has("--shift"))
    std::printf("  scene translated by (%s) m\n", args.get("--shift", "").c_str());
  if (scene.flight.asked_cruise_speed > 0)
    std::printf("  schedule: %s\n", headroom_note(scene).c_str());
  // FV < failure_threshold is the paper's criterion (1.13 on its scene), labelled as such; the
  // certificate below says whether the flight can fly a path.
  char paper_column[32];
  std::snprintf(paper_column, sizeof paper_column, "paper FV<%.2f", p.failure_threshold);
  std::printf("  drone        FV       F_pl       F_oc       F_mc  %13s  evaluations  time\n",
              paper_column);
  // F_oc, F_mc and F read "-" where they were not computed (planner.paper_cost = "skip").
  auto figure = [](const char* format, double v) {
    return std::isnan(v) ? std::string("-") : format_text(format, v);
  };
  const SwarmPlan plan = plan_swarm(scene, *algorithm, seed, [&](int d, const DronePlan& dp) {
    std::printf("  %5d  %8s  %9.5f  %9s  %9s  %13s  %11lld  %.3f s\n", number_of(d),
                figure("%.5f", dp.cost.total).c_str(), dp.cost.pl,
                figure("%.3e", dp.cost.oc).c_str(), figure("%.3e", dp.cost.mc).c_str(),
                std::isnan(dp.cost.total) ? "-" : dp.cost.total < p.failure_threshold ? "yes" : "NO",
                dp.evaluations, dp.seconds);
    std::fflush(stdout);
  });
  double formation = 0;
  int below = 0;
  for (const auto& dp : plan.drones) {
    formation += dp.cost.total;
    below += dp.cost.total < p.failure_threshold;
  }
  // The certificate first (plan/feasibility.h): segments against obstacles (plus the drone
  // radius), the ground, the space and each other; then the paper's criterion.
  const std::vector<DroneFeasibility>& feas = plan.feasibility;
  int certified = 0;
  std::string uncertified;
  for (std::size_t d = 0; d < feas.size(); ++d) {
    certified += feas[d].certified;
    if (!feas[d].certified)
      uncertified += "\n    drone " + std::to_string(number_of(d)) + ": " + feas[d].why;
  }
  if (std::isnan(formation))
    std::printf("  certified %d of %zu; paper's criterion not computed (planner.paper_cost = "
                "\"skip\")\n", certified, feas.size());
  else
    std::printf("  certified %d of %zu; paper's criterion FV < %g: %d of %zu\n", certified,
                feas.size(), p.failure_threshold, below, plan.drones.size());
  const CertificateRules rules = certificate_rules(scene);
  char apart[160];
  if (plan.scheduled)
    std::snprintf(apart, sizeof apart, "scheduled positions >= %.1f m apart at every instant",
                  plan.schedule.rules.separation);
  else
    std::snprintf(apart, sizeof apart, "paths >= %.1f m apart", rules.separation);
  std::printf("  certificate: segments >= %.2f m from obstacles, >= %.2f m above the ground, inside "
              "the space, %s%s\n",
              rules.obstacle_margin, rules.ground_margin, apart, uncertified.c_str());
  if (plan.scheduled) {
    const ScheduleReport& r = plan.schedule;
    std::printf("  schedule (deconfliction \"time\"): %d delayed, total delay %.2f s, largest %.2f s; "
                "makespan %.2f s (%.2f s undelayed); %d moved aside, %d unresolved\n",
                r.delayed, r.total_delay, r.max_delay, r.makespan, r.undelayed_makespan, r.offset,
                r.unresolved);
  }
  std::printf("  formation FV %s, %lld evaluations, wall time %.3f s\n",
              figure("%.5f", formation).c_str(), plan.evaluations(), plan.seconds);

  // 3 - Outputs, each written whole or not at all.
  namespace fs = std::filesystem;
  write_file_atomic((fs::path(out) / "paths.json").string(), paths_json(plan, scene));
  write_file_atomic((fs::path(out) / "convergence.csv").string(), convergence_csv(plan));
  std::printf("  wrote %s/paths.json and %s/convergence.csv\n", out.c_str(), out.c_str());
  return 0;
}

}  // namespace swarmsim
