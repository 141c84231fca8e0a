// What the user asked to record: a video, a poster, the camera, the time-lapse and frame size.
#pragma once

#include <string>

#include "record/renderer.h"

namespace swarmsim {

struct RecordOptions {
  std::string video;        // MP4 to write; empty = no video.
  std::string poster;       // PNG to write; empty = no poster.
  CameraChoice camera;      // Camera of the video (the poster always uses the overview).
  double timelapse = 30.0;  // Simulated seconds per second of video (s/s), > 0.
  int width = 1280;         // Frame width (pixels), even.
  int height = 720;         // Frame height (pixels), even.
  int fps = 30;             // Video frames per second.

  bool any() const { return !video.empty() || !poster.empty(); }
  // Simulated time between two frames (s).
  double frame_interval() const { return timelapse / fps; }
};

// Reads --camera: "overview" or "chase:N" with N the drone's number as printed (1-based, 1 to
// `drones`). Throws InputError naming --camera.
CameraChoice parse_camera(const std::string& text, int drones);

// Checks the options (sizes even and in [16, 4096], fps in [1, 240], timelapse in (0, 1e6],
// video ending in .mp4, poster in .png). Throws InputError naming the flag.
void validate_record_options(const RecordOptions& options);

// Refuses a frame interval (timelapse / fps) shorter than the physics step `timestep` (s): its
// frames would repeat states, and their number grows without bound (a time-lapse of 1e-6 s per
// video second at 1 fps asks for 1e6 frames a simulated second). Throws InputError naming
// --timelapse with the smallest time-lapse the frame rate allows.
void check_frame_interval(const RecordOptions& options, double timestep);

// Refuses a video or poster path that exists and is not a regular file, and creates the
// directories they go into. Throws InputError naming the flag.
void prepare_record_outputs(const RecordOptions& options);

}  // namespace swarmsim
