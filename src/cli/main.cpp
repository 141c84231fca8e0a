// swarmsim: plan drone-swarm paths with the paper's metaheuristics, fly them in MuJoCo, record
// and compare.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <mujoco/mujoco.h>

#include "cli/commands.h"
#include "common/error.h"
#include "common/version.h"

namespace {

const char* kUsage =
    "usage: swarmsim COMMAND SCENE [options]\n"
    "  plan   plan every drone of the scene with one algorithm (paths.json, convergence.csv)\n"
    "  fly    fly the planned paths in MuJoCo (scene.xml, flight.csv, summary.json, video)\n"
    "  compare  plan and fly the scene with two planners (default isca, recommended); both\n"
    "         flights side by side in one video and poster, each with its verdict\n"
    "  bench  the paper's Monte-Carlo comparison (runs.csv, curves.csv, tables.md, figures)\n"
    "  validate  fly one plan many times under the scene's disturbances (trials.csv,\n"
    "         validation.json, figures): the odds of a safe flight\n"
    "  campaign  many scenes x planners x seeds, planned and flown, on threads or MPI ranks\n"
    "         (results.csv, summary.md, figures); resumable\n"
    "  scene generate  write a scene of a family (lanes, crossing, converging, dense, urban, hub)\n"
    "  version  print the version of swarmsim and of the MuJoCo it runs with (or --version)\n"
    "Run 'swarmsim COMMAND --help' for a command's options.\n";

// swarmsim version [--help]: the project version (CMake's project(VERSION)), then the MuJoCo
// library loaded at run time and the headers it was built against.
int run_version(int argc, char** argv) {
  if (argc > 2 && (!std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h"))) {
    std::fputs("usage: swarmsim version (or swarmsim --version)\n"
               "  prints 'swarmsim VERSION' and the MuJoCo version it runs with; exit 0\n", stdout);
    return 0;
  }
  if (argc > 2) throw swarmsim::InputError("command line", argv[2], "version takes no arguments");
  std::printf("swarmsim %s\n", swarmsim::kVersion);
  std::printf("MuJoCo %s (built against %d.%d.%d)\n", mj_versionString(), mjVERSION_HEADER / 100,
              mjVERSION_HEADER / 10 % 10, mjVERSION_HEADER % 10);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "version" || cmd == "--version") return run_version(argc, argv);
    if (cmd == "plan") return swarmsim::run_plan(argc, argv);
    if (cmd == "fly") return swarmsim::run_fly(argc, argv);
    if (cmd == "compare") return swarmsim::run_compare(argc, argv);
    if (cmd == "bench") return swarmsim::run_bench(argc, argv);
    if (cmd == "validate") return swarmsim::run_validate(argc, argv);
    if (cmd == "campaign") return swarmsim::run_campaign(argc, argv);
    if (cmd == "scene") return swarmsim::run_scene(argc, argv);
    std::fprintf(stderr, "swarmsim: unknown command '%s' (plan, fly, compare, bench, validate, campaign, scene, version)\n",
                 cmd.c_str());
    return 2;
  } catch (const swarmsim::InputError& e) {
    std::fprintf(stderr, "swarmsim: error: %s\n", e.what());
    return 2;
  } catch (const swarmsim::OutputError& e) {
    std::fprintf(stderr, "swarmsim: error: %s\n", e.what());
    return 6;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim: internal error: %s\n", e.what());
    return 1;
  }
}
