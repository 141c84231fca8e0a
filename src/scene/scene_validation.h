// The rules a scene must meet, however it was made.
#pragma once

#include "scene/scene.h"

namespace swarmsim {

// Checks the scene's rules (bounds, radii, starts and goals inside the space and outside every
// obstacle, D >= 3, N >= 2, T >= 1, finite numbers). Throws InputError.
void validate_scene(const Scene& scene);

}  // namespace swarmsim
