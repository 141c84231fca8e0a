// The scene reader: a scene file's TOML, every key checked, into a Scene (then validated).
#pragma once

#include <string>

#include "scene/scene.h"

namespace swarmsim {

// Reads and validates a scene file. Throws InputError naming file, field, line and rule; a path
// that is a directory is refused as one ("PATH: is a directory, not a scene file").
Scene load_scene(const std::string& path);

// Parses and validates scene text; `source` names it in errors.
Scene parse_scene(const std::string& text, const std::string& source);

}  // namespace swarmsim
