// The rules a scene must meet, however it was made.
#pragma once

#include "scene/scene.h"

namespace swarmsim {

// Checks the scene's rules (bounds, radii, starts and goals inside the space and outside every
// obstacle, D >= 3, N >= 2, T >= 1, finite numbers). Throws InputError.
void validate_scene(const Scene& scene);

// The wind, turbulence and gusts act on a drone only through the drag model: with it off
// (flight.drag = false, or --no-drag after the scene was read) they would do nothing, so they
// are refused, naming the first one set. Throws InputError.
void check_air_needs_drag(const Scene& scene);

}  // namespace swarmsim
