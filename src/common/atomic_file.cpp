#include "common/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace swarmsim {

void check_output_file(const std::string& path, const std::string& field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st) || fs::is_regular_file(st)) return;
  const std::string what = fs::is_directory(st) ? "a directory" : "not a regular file (a device, pipe or socket)";
  const std::string rule = "'" + path + "' exists and is " + what +
                           "; outputs are written whole and renamed over their file, which would "
                           "replace it: name a regular file";
  if (field.empty()) throw InputError(path, "", rule);
  throw InputError("command line", field, rule);
}

void write_file_atomic(const std::string& path, const std::string& content) {
  check_output_file(path);
  const std::string tmp = path + ".partial." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "cannot write output file");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path, "", "write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path, "", "cannot rename the finished output into place");
  }
}

void ensure_output_dir(const std::string& dir, const std::string& field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError("command line", field, "cannot create output directory '" + dir + "'");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError("command line", field, "output directory '" + dir + "' is not writable");
}

}  // namespace swarmsim
