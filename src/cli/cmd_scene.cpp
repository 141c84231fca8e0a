// swarmsim scene generate --family F --drones N --obstacles M --seed S [--space X,Y,Z] --out FILE
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/args.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/numbering.h"
#include "scene/generate.h"

namespace swarmsim {
namespace {

const char* kCli = "command line";

std::string family_list() {
  std::string s;
  for (const std::string& n : scene_family_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// "X,Y,Z" as the sizes of the space (m). Throws InputError naming --space.
Vec3 parse_space(const std::string& text) {
  return parse_vec3_option("--space", text, 100, 100000, "three sizes in [100, 100000] m");
}

int run_generate(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"--family", true, family_list() + " (required)"},
      {"--drones", true, "N, 1-1000 (default 10)"},
      {"--obstacles", true, "M obstacle spheres, 0-400 (default 10; urban: spheres, not buildings)"},
      {"--seed", true, "seed of the generator (default 1); the same seed gives the same file"},
      {"--space", true, "X,Y,Z: size of the flying space from the origin (m, default 2000,2000,400)"},
      {"--levels", true, "crossing: 2 flight levels (default) or 1, the flows crossing at one level"},
      {"--out", true, "the scene file to write (required)"},
      {"--help", false, "this text"}};
  const Args args(argc, argv, 3, specs);
  if (args.has("--help")) {
    std::fputs(usage("swarmsim scene generate --family F [--drones N] [--obstacles M] [--seed S] "
                     "[--space X,Y,Z] --out FILE",
                     specs).c_str(),
               stdout);
    std::fputs("Writes an ordinary, commented scene file (docs in its header) whose starts and goals\n"
               "are inside the space, at least 2 sd from every obstacle surface, and pairwise more\n"
               "than sd apart; exit 2 with one line when the family cannot place the numbers asked.\n",
               stdout);
    return 0;
  }
  // 1 - Everything is checked, and the scene made, before anything is written.
  if (!args.positional().empty())
    throw InputError(kCli, args.positional()[0], "unexpected argument (options are spelled --name)");
  if (!args.has("--family"))
    throw InputError(kCli, "--family", "is required (one of " + family_list() + ")");
  if (!args.has("--out")) throw InputError(kCli, "--out", "is required (the scene file to write)");
  GenerateOptions options;
  options.family = args.get("--family", "");
  options.drones = static_cast<int>(args.get_int("--drones", 10, 1, kMaxGeneratedDrones));
  options.obstacles = static_cast<int>(args.get_int("--obstacles", 10, 0, kMaxGeneratedObstacles));
  options.seed = args.get_seed("--seed", 1);
  if (args.has("--space")) options.space = parse_space(args.get("--space", ""));
  options.levels = static_cast<int>(args.get_int("--levels", 2, 1, 2));
  const std::string out = args.get("--out", "");
  namespace fs = std::filesystem;
  if (out.empty()) throw InputError(kCli, "--out", "must name a file, got ''");
  check_output_file(out, "--out");
  const std::string text = generate_scene_toml(options);

  // 2 - The file, written whole or not at all (its folder made if missing).
  const fs::path dir = fs::path(out).parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec || (!dir.empty() && !fs::is_directory(dir)) ||
      ::access(dir.empty() ? "." : dir.c_str(), W_OK) != 0)
    throw InputError(kCli, "--out", "cannot write '" + out + "': its folder is missing or not writable");
  write_file_atomic(out, text);
  const Scene scene = parse_scene(text, out);
  const SceneMargins m = scene_margins(scene);
  std::printf("swarmsim scene generate: family %s, %d drones, %d obstacles, seed %s, space %g x %g x "
              "%g m, sd %g m\n",
              options.family.c_str(), options.drones, options.obstacles,
              seed_text(options.seed).c_str(), scene.upper.x - scene.lower.x,
              scene.upper.y - scene.lower.y, scene.upper.z - scene.lower.z,
              scene.planner.safety_distance);
  auto margin = [](double v) {
    if (std::isinf(v)) return std::string("none");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f m", v);
    return std::string(buf);
  };
  std::printf("  smallest start separation %s, goal separation %s, start/goal to obstacle surface %s\n",
              margin(m.start_separation).c_str(), margin(m.goal_separation).c_str(),
              margin(m.obstacle_clearance).c_str());
  std::printf("  wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

int run_scene(int argc, char** argv) {
  const std::string sub = argc > 2 ? argv[2] : "";
  if (sub == "generate") return run_generate(argc, argv);
  if (sub == "--help" || sub == "-h") {
    std::printf("usage: swarmsim scene generate [options]   (swarmsim scene generate --help)\n"
                "  generate  write a scene of a family (%s)\n", family_list().c_str());
    return 0;
  }
  throw InputError(kCli, "scene", sub.empty() ? "needs a subcommand: generate"
                                              : "unknown subcommand '" + sub + "' (generate)");
}

}  // namespace swarmsim
