// Running gnuplot on a script written beside its data, the PNGs renamed into place only when it
// succeeded.
#include "experiment/gnuplot.h"

#include <cstdlib>
#include <filesystem>

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// Single-quoted shell word.
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

FigureOutcome run_gnuplot(const std::string& dir, const std::string& script_name,
                          const std::vector<std::string>& names) {
  // Run gnuplot in the folder; rename the PNGs only when it succeeded.
  FigureOutcome out;
  const fs::path d(dir);
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    out.message = "gnuplot not found (Debian package gnuplot-nox); the script is " +
                  (d / script_name).string();
    return out;
  }
  const std::string cmd = "cd " + shell_quoted(fs::absolute(d).string()) + " && gnuplot " +
                          shell_quoted(script_name) + " > gnuplot.log 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::error_code ec;  // A part left behind is harmless: the message says what failed.
    for (const auto& n : names) fs::remove(d / (n + ".png.part"), ec);
    out.message = "gnuplot failed, see " + (d / "gnuplot.log").string();
    return out;
  }
  for (const auto& n : names) {
    const fs::path part = d / (n + ".png.part"), png = d / (n + ".png");
    if (!fs::exists(part)) {
      out.message = "gnuplot did not write " + png.string() + ", see " + (d / "gnuplot.log").string();
      return out;
    }
    std::error_code ec;
    fs::rename(part, png, ec);
    if (ec) {
      out.message = "cannot rename " + part.string() + " to " + png.string() + ": " + ec.message();
      return out;
    }
    out.files.push_back(png.string());
  }
  out.drawn = true;
  return out;
}

}  // namespace swarmsim
