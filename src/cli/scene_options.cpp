#include "cli/scene_options.h"

#include <cmath>
#include <cstdlib>

#include "cli/commands.h"
#include "common/error.h"

namespace swarmsim {

std::vector<OptionSpec> scene_option_specs() {
  return {{"--population", true, "override planner.population (N)"},
          {"--iterations", true, "override planner.iterations (T)"},
          {"--seed", true, "random seed (default: the scene's planner.seed)"},
          {"--shift", true, "X,Y,Z: translate the whole scene by this vector (m)"}};
}

Scene load_scene_with_overrides(const Args& args) {
  if (args.positional().size() != 1)
    throw InputError("command line", "SCENE", "exactly one scene file is expected, got " +
                                                  std::to_string(args.positional().size()));
  Scene s = load_scene(args.positional()[0]);
  s.planner.population =
      static_cast<int>(args.get_int("--population", s.planner.population, 2, 1000000));
  s.planner.iterations =
      static_cast<int>(args.get_int("--iterations", s.planner.iterations, 1, 1000000));
  if (args.has("--shift")) s = translated(s, parse_shift(args.get("--shift", "")));
  apply_schedule_speed(s);
  return s;
}

Vec3 parse_shift(const std::string& text) {
  return parse_vec3_option("--shift", text, -1e9, 1e9, "three finite numbers up to 1e9 (m)");
}

std::uint64_t seed_of(const Args& args, const Scene& scene) {
  return args.get_seed("--seed", scene.planner.seed);
}

OptionSpec turbulence_option() {
  return {"--turbulence", true, "none|light|moderate|severe: override disturbance.turbulence"};
}

OptionSpec disturbance_seed_option() {
  return {"--disturbance-seed", true,
          "seed of the scene's random disturbances (default disturbance.seed); validate's "
          "trials.csv gives each trial's"};
}

void apply_turbulence_option(const Args& args, Scene& scene) {
  if (args.has("--turbulence")) apply_turbulence_level(args.get("--turbulence", ""), scene.disturbance);
  apply_schedule_speed(scene);  // The turbulence flown sets the speed of a schedule.
}

std::uint64_t disturbance_seed_of(const Args& args, const Scene& scene) {
  return args.get_seed("--disturbance-seed", scene.disturbance.seed);
}

std::vector<OptionSpec> flight_option_specs() {
  return {{"--no-drag", false, "turn air drag off (overrides flight.drag)"},
          {"--max-time", true,
           "simulated time limit in s (default: 1.25 x the slowest reference plus 60 s)"},
          {"--log-interval", true,
           "simulated time between flight.csv rows in s (default 0.1; large swarms: 1 or more)"},
          disturbance_seed_option(),
          turbulence_option()};
}

Scene load_scene_to_fly(const Args& args) {
  Scene scene = load_scene_with_overrides(args);
  if (args.has("--no-drag")) scene.flight.drag = false;
  apply_turbulence_option(args, scene);
  check_airframe_can_fly(scene);
  return scene;
}

FlightOptions flight_options_of(const Args& args, const Scene& scene) {
  FlightOptions options;
  options.max_time = args.get_double("--max-time", 0, 0, 1e7);
  if (args.has("--max-time") && !(options.max_time > 0))
    throw InputError("command line", "--max-time",
                     "must be more than 0 s (leave it out for the default from the paths)");
  options.log_interval = args.get_double("--log-interval", options.log_interval, 0, 1e6);
  if (args.has("--log-interval") && !(options.log_interval >= scene.flight.timestep))
    throw InputError("command line", "--log-interval",
                     "must be at least one physics step (flight.timestep)");
  options.disturbance_seed = disturbance_seed_of(args, scene);
  return options;
}

}  // namespace swarmsim
