// The scene files' lexer: TOML text made pure ASCII before toml++ reads it (toml++ 3.3
// mishandles some non-ASCII code points; scene/toml_lexer.cpp says how and why).
#pragma once

#include <string>

namespace swarmsim {

// TOML text rewritten as pure ASCII of the same meaning on the same lines, for toml++: UTF-8 in
// comments is replaced, in strings escaped; elsewhere, and invalid UTF-8 anywhere, throws
// InputError naming line and column.
std::string ascii_toml(const std::string& text, const std::string& source);

}  // namespace swarmsim
