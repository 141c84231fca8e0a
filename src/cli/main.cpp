// swarmsim: plan drone-swarm paths with the paper's metaheuristics, fly them in MuJoCo, record
// and compare.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "common/error.h"

namespace {

const char* kUsage =
    "usage: swarmsim COMMAND SCENE [options]\n"
    "  plan   plan every drone of the scene with one algorithm (paths.json, convergence.csv)\n"
    "  fly    fly the planned paths in MuJoCo (scene.xml, flight.csv, summary.json, video)\n"
    "  bench  the paper's Monte-Carlo comparison (runs.csv, curves.csv, tables.md, figures)\n"
    "  validate  fly one plan many times under the scene's disturbances (trials.csv,\n"
    "         validation.json, figures): the odds of a safe flight\n"
    "Run 'swarmsim COMMAND --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "plan") return swarmsim::run_plan(argc, argv);
    if (cmd == "fly") return swarmsim::run_fly(argc, argv);
    if (cmd == "bench") return swarmsim::run_bench(argc, argv);
    if (cmd == "validate") return swarmsim::run_validate(argc, argv);
    std::fprintf(stderr, "swarmsim: unknown command '%s' (plan, fly, bench, validate)\n", cmd.c_str());
    return 2;
  } catch (const swarmsim::InputError& e) {
    std::fprintf(stderr, "swarmsim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim: internal error: %s\n", e.what());
    return 1;
  }
}
