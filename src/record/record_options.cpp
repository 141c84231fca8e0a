#include "record/record_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"

namespace swarmsim {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

CameraChoice parse_camera(const std::string& text, int drones) {
  CameraChoice c;
  if (text == "overview") return c;
  const std::string prefix = "chase:";
  if (text.compare(0, prefix.size(), prefix) == 0 && text.size() > prefix.size()) {
    const std::string number = text.substr(prefix.size());
    char* end = nullptr;
    const long n = std::strtol(number.c_str(), &end, 10);
    if (*end == '\0' && n >= 1 && n <= drones) {
      c.kind = CameraKind::kChase;
      c.drone = static_cast<int>(n - 1);
      return c;
    }
    throw InputError("command line", "--camera",
                     "chase:N needs a drone number N from 1 to " + std::to_string(drones) +
                         " (drone 1 is the scene's first [[drone]], as every output numbers "
                         "them), got '" + number + "'");
  }
  throw InputError("command line", "--camera",
                   "must be 'overview' or 'chase:N', got '" + text + "'");
}

void validate_record_options(const RecordOptions& o) {
  auto size_rule = [](const char* flag, int v) {
    if (v < 16 || v > 4096 || v % 2 != 0)
      throw InputError("command line", flag,
                       "must be an even number of pixels from 16 to 4096 (H.264 yuv420p), got " +
                           std::to_string(v));
  };
  size_rule("--width", o.width);
  size_rule("--height", o.height);
  if (o.fps < 1 || o.fps > 240)
    throw InputError("command line", "--fps", "must be from 1 to 240, got " + std::to_string(o.fps));
  if (!(o.timelapse > 0 && o.timelapse <= 1e6) || !std::isfinite(o.timelapse))
    throw InputError("command line", "--timelapse",
                     "must be simulated seconds per video second in (0, 1e6]");
  if (!o.video.empty() && !ends_with(o.video, ".mp4"))
    throw InputError("command line", "--video", "must name an .mp4 file, got '" + o.video + "'");
  if (!o.poster.empty() && !ends_with(o.poster, ".png"))
    throw InputError("command line", "--poster", "must name a .png file, got '" + o.poster + "'");
}

void check_frame_interval(const RecordOptions& o, double timestep) {
  if (o.frame_interval() >= timestep * (1 - 1e-9)) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "%g simulated s per video second at %d fps is a frame every %g s of flight, shorter "
                "than the %g s physics step (frames would repeat): at least %g at %d fps",
                o.timelapse, o.fps, o.frame_interval(), timestep, timestep * o.fps, o.fps);
  throw InputError("command line", "--timelapse", text);
}

void prepare_record_outputs(const RecordOptions& o) {
  for (const auto& [file, flag] : {std::pair{o.video, "--video"}, std::pair{o.poster, "--poster"}}) {
    if (file.empty()) continue;
    check_output_file(file, flag);
    const std::string dir = std::filesystem::path(file).parent_path().string();
    ensure_output_dir(dir.empty() ? "." : dir, flag);
  }
}

}  // namespace swarmsim
