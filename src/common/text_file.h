// Reading an input file whole, with the one-line errors every command gives: a path that is a
// directory says so (an open directory reads as empty text, which would be reported as an empty
// file), one that cannot be opened says that.
#pragma once

#include <string>

namespace swarmsim {

// The bytes of the file at `path`; `what` names its kind in errors ("scene", "campaign").
// Throws InputError "PATH: is a directory, not a WHAT file" or "PATH: cannot open WHAT file".
std::string read_input_file(const std::string& path, const std::string& what);

}  // namespace swarmsim
