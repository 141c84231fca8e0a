// Options shared by the commands that read a scene: the scene path and the overrides of N, T and
// the seed the CLI allows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/args.h"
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

}  // namespace swarmsim
