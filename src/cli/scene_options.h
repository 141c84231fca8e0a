// Options shared by the commands that read a scene: the scene path and the overrides of N, T and
// the seed the CLI allows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/args.h"
#include "fly/flight.h"
#include "scene/scene.h"

namespace swarmsim {

// --population, --iterations, --seed, --shift.
std::vector<OptionSpec> scene_option_specs();

// Loads the one positional SCENE argument and applies the overrides (a --shift translates the
// whole scene: bounds, obstacles, starts, goals). Throws InputError.
Scene load_scene_with_overrides(const Args& args);

// "X,Y,Z" as a vector (m). Throws InputError naming --shift.
Vec3 parse_shift(const std::string& text);

// The run's seed: --seed, else the scene's planner.seed.
std::uint64_t seed_of(const Args& args, const Scene& scene);

// The flight commands' disturbance options: --turbulence (a named level over the scene's
// disturbance.turbulence) and --disturbance-seed (the seed of one flight's disturbances).
OptionSpec turbulence_option();
OptionSpec disturbance_seed_option();
// Applies --turbulence to the scene, when given (InputError for an unknown level).
void apply_turbulence_option(const Args& args, Scene& scene);
// --disturbance-seed, else the scene's disturbance.seed.
std::uint64_t disturbance_seed_of(const Args& args, const Scene& scene);

// The options of the commands that plan and fly a scene (fly, compare): --no-drag, --max-time,
// --disturbance-seed and --turbulence.
std::vector<OptionSpec> flight_option_specs();
// The scene to fly: load_scene_with_overrides, then --no-drag and --turbulence, checked for an
// airframe that can fly it. Throws InputError.
Scene load_scene_to_fly(const Args& args);
// --max-time (s, 0 = the flight's own limit) and the disturbance seed.
FlightOptions flight_options_of(const Args& args, const Scene& scene);

}  // namespace swarmsim
