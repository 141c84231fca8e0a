// MuJoCo's renderer in an off-screen OSMesa context, dressed for a 16 km flying space: the
// overview camera frames the whole space, the chase camera follows one drone; drones are drawn
// larger than life in their own colours with their planned paths, flown trails and goals;
// obstacles are translucent; a text overlay tells the simulated time and the speed-up.
//
// The renderer keeps its own copy of the flight's model (with the visual settings it needs:
// offscreen size, clip planes, headlight, translucent obstacles) and of its data, so it never
// changes the flight. It reads the model's names: bodies "drone<n>" and geoms "obstacle<k>",
// numbered from 1 (src/fly/flight.h).
//
// Files: renderer.cpp (the context, the model's copy, the cameras, render()),
// renderer_decorations.cpp (what is drawn beyond the model), renderer_text.cpp (the overlay).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "plan/cost.h"
#include "record/camera_framing.h"
#include "record/offscreen_context.h"
#include "record/trails.h"

namespace swarmsim {

// What is drawn beyond the model.
struct FlyingSpace {
  Vec3 lower, upper;        // Bounds of the flying space (m).
  std::vector<Path> plans;  // Planned path of each drone, start and goal included (m).
  // Each drone's departure (s; empty: all at 0, the schedule's, paths.json's "departure"): until
  // then it is drawn waiting at its start, and the frame's text counts the drones waiting.
  std::vector<double> departures;
  bool waiting(std::size_t drone, double t) const {
    return drone < departures.size() && t < departures[drone];
  }
};

enum class CameraKind { kOverview, kChase };

struct CameraChoice {
  CameraKind kind = CameraKind::kOverview;
  int drone = 0;  // Drone followed by the chase camera (0-based).
};

// Text drawn on a frame: a two-column table at the top left (labels, values; lines separated by
// '\n') and one at the top right; and, when `heading` is set, a banner at the top left instead of
// the left table: the heading in the big font and `banner_lines` under it in `banner_colour`
// (a compared flight's planner and verdict).
struct FrameText {
  std::string labels, values;
  std::string right_labels, right_values;
  int right_corner = mjGRID_TOPRIGHT;  // Where the right table goes (mjtGridPos).
  std::string heading;
  std::vector<std::string> banner_lines;
  float banner_colour[3] = {1, 1, 1};  // RGB in [0, 1].
};

// Wall time spent in each phase of render() since the renderer was made (s).
struct RenderTimes {
  int frames = 0;
  double scene = 0;     // mjv_updateScene and the decorations.
  double draw = 0;      // mjr_render and the text overlay (GL commands queued, rasterised).
  double readback = 0;  // mjr_readPixels (waits for the rasteriser to finish) and the flip.
};

class Renderer {
 public:
  // Creates the GL context and MuJoCo's render context for width x height frames (even sizes).
  // Returns nullptr and sets `why` (one line) when off-screen rendering is unavailable.
  static std::unique_ptr<Renderer> create(const mjModel* m, const FlyingSpace& space, int width,
                                          int height, std::string* why);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Copies the state `d` of the flight's model: the state the next render() draws.
  void capture(const mjData* d);

  // Draws the captured state: RGB, rows top first, width * height * 3 bytes.
  const std::vector<unsigned char>& render(const Trails& trails, CameraChoice camera,
                                           const FrameText& text);

  // Positions of the drones' bodies in the captured state (m), drone 0 first.
  std::vector<Vec3> drone_positions() const;
  int drones() const { return static_cast<int>(drone_body_.size()); }

  int width() const { return width_; }
  int height() const { return height_; }
  double fovy() const { return fovy_; }
  // The camera of the last rendered frame, and MuJoCo's OpenGL camera for it.
  const FreeCamera& camera() const { return camera_; }
  const mjvGLCamera& gl_camera() const { return scene_.camera[0]; }
  // The fixed overview camera.
  const FreeCamera& overview() const { return overview_; }
  // Makes the overview frame `points` (m) too, e.g. another flight's waypoints, so that two
  // panes side by side share one camera.
  void frame_also(const std::vector<Vec3>& points);
  // Obstacles as labelled in the frame: centre and bounding radius (m), number (the k of geom
  // "obstacle<k>"). The label sits just above the obstacle's top as seen by the camera.
  struct Obstacle {
    Vec3 centre;
    double radius;
    int number;
  };
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  // Where obstacle o's label is centred in the last frame's camera (pixels from the top left);
  // false when it is behind the camera or its plate would leave the frame (not drawn then).
  bool obstacle_label_centre(const Obstacle& o, double* col, double* row) const;
  const RenderTimes& times() const { return times_; }

 private:
  Renderer() = default;
  // The steps of create(): the model's visual settings, its parts, MuJoCo's render context.
  void set_visual_settings();
  void find_model_parts();
  bool make_render_context(std::string* why);
  FreeCamera chase_camera(int drone, Vec3 position);
  void add_decorations(const Trails& trails, double metres_per_pixel);
  void draw_text(const FrameText& text);
  void draw_obstacle_labels();

  std::unique_ptr<OffscreenContext> gl_;
  mjModel* model_ = nullptr;  // Copy of the flight's model with the renderer's visual settings.
  mjData* data_ = nullptr;    // Copy of the flight's state of the frame being drawn.
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  bool have_scene_ = false, have_context_ = false;

  FlyingSpace space_;
  std::vector<int> drone_body_;  // Body id of each drone.
  std::vector<Obstacle> obstacles_;
  bool model_has_ground_ = false;
  int width_ = 0, height_ = 0;   // Frame size (pixels).
  double fovy_ = 45;             // Vertical field of view (deg).
  FreeCamera overview_, camera_;
  int chase_drone_ = -1;         // Drone the chase state below belongs to.
  double chase_azimuth_ = 0;     // Smoothed heading of the chase camera (deg).
  Vec3 chase_last_;              // Position of the chased drone at the last heading update (m).
  std::vector<unsigned char> flipped_, pixels_;
  RenderTimes times_;
};

}  // namespace swarmsim
