// Outputs are written to a temporary name beside the target and renamed when complete, so an
// interrupted run never leaves a file that looks complete, and an existing file is never
// half-overwritten.
#pragma once

#include <string>

namespace swarmsim {

// Writes `content` to `path` atomically. Throws InputError naming the path when it cannot, and
// when `path` exists and is not a regular file (check_output_file).
void write_file_atomic(const std::string& path, const std::string& content);

// Refuses an output path that exists and is not a regular file (a device such as /dev/null, a
// directory, a pipe): renaming a finished output over it would replace it. A path that does
// not exist yet, or names a regular file (or a link to one), is fine. Throws InputError naming
// `field` of the command line, or the path itself when `field` is empty.
void check_output_file(const std::string& path, const std::string& field = "");

// Creates `dir` (and parents) if needed, and checks it can be written. Throws InputError.
void ensure_output_dir(const std::string& dir, const std::string& field = "--out");

}  // namespace swarmsim
