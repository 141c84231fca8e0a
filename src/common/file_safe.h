// A name made safe as part of a file or folder name (scene and campaign names in output paths).
#pragma once

#include <string>

namespace swarmsim {

// Every ASCII character but letters, digits, '.', '_' and '-' becomes '_', a leading '.' too
// ("sub/dir" -> "sub_dir"); printable UTF-8 characters stay ("Zürich"), a C1 control or no-break
// space becomes one '_', and a byte that is not UTF-8 one '_' each. Never empty.
std::string file_safe(const std::string& name);

}  // namespace swarmsim
