// Renderer::add_decorations: what a frame draws beyond the model (src/record/renderer.h), sized
// in pixels of the frame: ground and outline, sky, planned paths and goals, trails, drones.
#include <algorithm>
#include <cmath>

#include "record/markers.h"
#include "record/renderer.h"

namespace swarmsim {
namespace {

// Marker sizes in pixels of the frame (converted to metres at the camera's lookat distance).
constexpr double kDronePixels = 7.0;       // Radius of a drone's sphere.
constexpr double kTrailPixels = 1.6;       // Radius of the flown trail.
constexpr double kTrailTolerancePixels = 0.33;  // Simplification tolerance of trails.
constexpr double kPlanPixels = 0.9;        // Radius of the planned path.
constexpr double kGoalPixels = 11.0;       // Radius of a goal disc.
constexpr double kOutlinePixels = 0.8;     // Radius of the flying space's outline.
constexpr double kDropPixels = 0.6;        // Radius of a drone's or waypoint's drop line.
constexpr double kShadowPixels = 6.0;      // Radius of a drone's shadow on the ground.
constexpr double kWaitPadPixels = 12.0;    // Radius of the pad under a drone waiting to depart.
constexpr double kTracePixels = 0.7;       // Radius of a planned path's trace on the ground.
// Height of ground marks above the ground (pixels at the lookat distance): the depth buffer
// resolves about 24 m at 20 km, so a mark must stand clear of the plane to be seen.
constexpr double kGroundLiftPixels = 2.0;

}  // namespace

void Renderer::add_decorations(const Trails& trails, double mpp) {
  const mjvGLCamera& gl = scene_.camera[0];
  const Vec3 eye = {gl.pos[0], gl.pos[1], gl.pos[2]};
  const Vec3 lo = space_.lower, hi = space_.upper;

  // 1 - Ground under the flying space (unless the model has its own plane) and its outline.
  if (!model_has_ground_) {
    const double thick = 0.002 * (hi.x - lo.x);
    add_box(&scene_, {0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), lo.z - thick},
            {0.5 * (hi.x - lo.x), 0.5 * (hi.y - lo.y), thick}, {0.30f, 0.36f, 0.32f, 1}, eye);
  }
  const Rgba outline = {0.85f, 0.85f, 0.85f, 1};
  const double r_outline = kOutlinePixels * mpp;
  const Vec3 c[4] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}};
  for (int i = 0; i < 4; ++i) add_segment(&scene_, c[i], c[(i + 1) % 4], r_outline, outline, eye);

  // 2 - A sky behind everything: a wall across the view just inside the far clip plane.
  {
    const CameraFrame f = camera_frame(camera_);
    const double depth = 0.8 * model_->vis.map.zfar * model_->stat.extent;
    const double half_h = 1.2 * depth * std::tan(0.5 * fovy_ * M_PI / 180);
    const double half_w = half_h * width_ / height_;
    const Vec3 centre = f.eye + depth * f.forward;
    if (add_box(&scene_, centre, {half_w, half_h, 0.01 * depth}, {0.55f, 0.65f, 0.78f, 1}, eye)) {
      mjvGeom& g = scene_.geoms[scene_.ngeom - 1];
      const Vec3 axes[3] = {f.right, f.up, -1.0 * f.forward};  // Columns of the wall's frame.
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) g.mat[3 * row + col] = static_cast<float>(axes[col][row]);
      g.emission = 0;
    }
  }

  // 3 - Planned paths (thin, translucent) and goals; under each path its trace on the ground and
  // a drop line from every waypoint, so that height reads in an oblique view.
  const double ground = lo.z + kGroundLiftPixels * mpp;
  auto on_ground = [&](Vec3 p) { return Vec3{p.x, p.y, ground}; };
  for (size_t i = 0; i < space_.plans.size(); ++i) {
    Rgba colour = drone_colour(static_cast<int>(i));
    colour.a = 0.5f;
    const Path& p = space_.plans[i];
    Rgba trace = {0.5f * colour.r, 0.5f * colour.g, 0.5f * colour.b, 0.45f};
    Rgba drop = colour;
    drop.a = 0.35f;
    for (size_t k = 0; k + 1 < p.size(); ++k) {
      add_segment(&scene_, p[k], p[k + 1], kPlanPixels * mpp, colour, eye);
      add_segment(&scene_, on_ground(p[k]), on_ground(p[k + 1]), kTracePixels * mpp, trace, eye);
    }
    for (const Vec3& w : p) add_segment(&scene_, on_ground(w), w, kDropPixels * mpp, drop, eye);
    if (!p.empty()) {
      colour.a = 0.6f;
      add_disc(&scene_, p.back(), kGoalPixels * mpp, 0.4 * mpp, colour, eye);
    }
  }

  // 4 - Flown trails (opaque, thicker), simplified to within a third of a pixel: a straight leg
  // is one capsule, however many points it was recorded with.
  for (int i = 0; i < trails.drones(); ++i) {
    const std::vector<Vec3> t = simplify_polyline(trails.of(i), kTrailTolerancePixels * mpp);
    const Rgba colour = drone_colour(i);
    for (size_t k = 0; k + 1 < t.size(); ++k)
      add_segment(&scene_, t[k], t[k + 1], kTrailPixels * mpp, colour, eye);
  }

  // 5 - The drones themselves, larger than life; the chased drone's marker scales with its
  // own distance (the camera stands close to it). A drone waiting for its departure is drawn
  // pale on a white pad. Under each, a drop line to the ground and a dark shadow there.
  const std::vector<Vec3> drones = drone_positions();
  for (size_t i = 0; i < drones.size(); ++i) {
    const double scale = std::max(0.2, distance(drones[i], eye) / camera_.distance);
    Rgba colour = drone_colour(static_cast<int>(i));
    if (space_.waiting(i, data_->time)) {
      colour.a = 0.45f;
      add_disc(&scene_, drones[i], kWaitPadPixels * mpp * scale, 0.3 * mpp, {1, 1, 1, 0.7f}, eye);
    }
    add_sphere(&scene_, drones[i], kDronePixels * mpp * scale, colour, eye);
    const Vec3 below = on_ground(drones[i]);
    add_segment(&scene_, below, drones[i], kDropPixels * mpp * scale, {colour.r, colour.g, colour.b, 0.7f},
                eye);
    add_disc(&scene_, below, kShadowPixels * mpp * scale, 0.3 * mpp, {0.05f, 0.05f, 0.05f, 0.6f}, eye);
  }
}

}  // namespace swarmsim
