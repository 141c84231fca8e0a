#include "record/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "model/mjcf.h"
#include "record/markers.h"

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
constexpr double kTracePixels = 0.7;       // Radius of a planned path's trace on the ground.
// Height of ground marks above the ground (pixels at the lookat distance): the depth buffer
// resolves about 24 m at 20 km, so a mark must stand clear of the plane to be seen.
constexpr double kGroundLiftPixels = 2.0;
constexpr float kObstacleAlpha = 0.55f;    // Opacity of obstacles.
constexpr int kDecorationBudget = 20000;   // Geoms reserved for decorations.
constexpr double kChaseDistance = 1500.0;  // Chase camera to its drone (m).
constexpr double kChaseElevation = -25.0;  // Chase camera pitch (deg).
constexpr double kOverviewAzimuth = 90.0;  // Looks along +y, flights go left to right (deg).
constexpr double kOverviewElevation = -55.0;  // Overview pitch (deg).

// MuJoCo reports fatal errors through this handler; thrown so that a failing render context
// costs the video only, never the flight.
void throw_mujoco_error(const char* message) { throw std::runtime_error(message); }

int font_scale(int height) {
  return height <= 600 ? mjFONTSCALE_100 : (height <= 900 ? mjFONTSCALE_150 : mjFONTSCALE_200);
}

// The box the overview frames: the flying space's horizontal extent, and vertically from its
// floor to the highest point of any path or obstacle (a 16 km-tall empty box would shrink all).
void overview_box(const mjModel* m, const FlyingSpace& space, const std::vector<Vec3>& also,
                  Vec3* lower, Vec3* upper) {
  *lower = space.lower;
  *upper = space.upper;
  double top = space.lower.z;
  for (const Path& p : space.plans)
    for (const Vec3& w : p) top = std::max(top, w.z);
  for (const Vec3& w : also) top = std::max(top, w.z);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name && std::strncmp(name, "obstacle", 8) == 0)
      top = std::max(top, m->geom_pos[3 * g + 2] + m->geom_rbound[g]);
  }
  upper->z = std::min(space.upper.z, top + 0.05 * (space.upper.x - space.lower.x));
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const mjModel* m, const FlyingSpace& space, int width,
                                           int height, std::string* why) {
  std::unique_ptr<Renderer> r(new Renderer());
  r->width_ = width;
  r->height_ = height;
  r->space_ = space;

  // 1 - The GL context, current on this thread.
  r->gl_ = OffscreenContext::create(width, height, why);
  if (!r->gl_) return nullptr;

  // 2 - The renderer's own model: offscreen size, clip planes for km-sized scenes, a headlight,
  // no shadows or haze (meaningless at this scale), translucent obstacles.
  r->model_ = mj_copyModel(nullptr, m);
  r->data_ = mj_makeData(r->model_);
  mjModel* own = r->model_;
  own->vis.global.offwidth = width;
  own->vis.global.offheight = height;
  // No multisampling: in llvmpipe 2x or 4x MSAA costs 2.5 times the frame (docs/video.md);
  // markers are drawn at least 2 pixels wide instead.
  own->vis.quality.offsamples = 0;
  // Spheres and capsules with 16 slices and 10 stacks instead of 28 and 16: about half the
  // triangles, still round at the sizes drawn here.
  own->vis.quality.numslices = 16;
  own->vis.quality.numstacks = 10;
  // Ground planes drawn as a coarse grid (their third size is the grid spacing, m): a 16 km plane
  // at 1 m would be millions of quads; lighting is per vertex, the texture unchanged.
  for (int g = 0; g < own->ngeom; ++g) {
    if (own->geom_type[g] == mjGEOM_PLANE) {
      own->geom_size[3 * g + 2] =
          std::max(own->geom_size[3 * g + 2], 0.05 * std::max(own->geom_size[3 * g], own->geom_size[3 * g + 1]));
    }
  }
  const Vec3 size = space.upper - space.lower;
  own->stat.extent = norm(size);
  own->stat.center[0] = 0.5 * (space.lower.x + space.upper.x);
  own->stat.center[1] = 0.5 * (space.lower.y + space.upper.y);
  own->stat.center[2] = 0.5 * (space.lower.z + space.upper.z);
  own->vis.map.znear = static_cast<float>(1.0 / own->stat.extent);  // 1 m.
  own->vis.map.zfar = 5.0f;                                          // 5 extents.
  own->vis.headlight.active = 1;
  for (int i = 0; i < 3; ++i) {
    own->vis.headlight.ambient[i] = 0.35f;  // With diffuse and emission, a lit face <= 1:
    own->vis.headlight.diffuse[i] = 0.5f;   // colours keep their hue instead of clipping.
    own->vis.headlight.specular[i] = 0.1f;
  }
  r->fovy_ = own->vis.global.fovy;
  for (int g = 0; g < own->ngeom; ++g) {
    const char* name = mj_id2name(own, mjOBJ_GEOM, g);
    if (name && std::strncmp(name, "obstacle", 8) == 0) own->geom_rgba[4 * g + 3] = kObstacleAlpha;
    if (own->geom_type[g] == mjGEOM_PLANE) r->model_has_ground_ = true;
    // Obstacles are labelled with the number of their name (obstacle k = the k-th [[obstacle]]).
    if (name && std::strncmp(name, "obstacle", 8) == 0) {
      char* end = nullptr;
      const long k = std::strtol(name + 8, &end, 10);
      if (end != name + 8 && *end == '\0')
        r->obstacles_.push_back({{own->geom_pos[3 * g], own->geom_pos[3 * g + 1],
                                  own->geom_pos[3 * g + 2]},
                                 own->geom_rbound[g], static_cast<int>(k)});
    }
  }
  for (int i = 0;; ++i) {
    const int body = mj_name2id(own, mjOBJ_BODY, drone_name(i).c_str());
    if (body < 0) break;
    r->drone_body_.push_back(body);
  }

  // 3 - MuJoCo's abstract scene and render context, drawing into the offscreen buffer.
  mjv_defaultOption(&r->option_);
  r->option_.sitegroup[2] = 0;  // The model's plan and bounds sites: drawn here, sized to the view.
  mjv_defaultScene(&r->scene_);
  mjr_defaultContext(&r->context_);
  void (*previous)(const char*) = mju_user_error;
  mju_user_error = throw_mujoco_error;
  try {
    mjv_makeScene(own, &r->scene_, own->ngeom + kDecorationBudget);
    r->have_scene_ = true;
    mjr_makeContext(own, &r->context_, font_scale(height));
    r->have_context_ = true;
  } catch (const std::exception& e) {
    mju_user_error = previous;
    if (why) *why = std::string("MuJoCo could not create its render context: ") + e.what();
    return nullptr;
  }
  mju_user_error = previous;
  mjr_setBuffer(mjFB_OFFSCREEN, &r->context_);
  if (r->context_.currentBuffer != mjFB_OFFSCREEN) {
    if (why) *why = "MuJoCo's offscreen framebuffer is not available in this GL context";
    return nullptr;
  }
  r->scene_.flags[mjRND_SHADOW] = 0;
  r->scene_.flags[mjRND_REFLECTION] = 0;
  r->scene_.flags[mjRND_HAZE] = 0;
  r->scene_.flags[mjRND_FOG] = 0;
  r->scene_.flags[mjRND_SKYBOX] = 0;

  // 4 - The overview camera.
  Vec3 lo, hi;
  overview_box(own, space, {}, &lo, &hi);
  r->overview_ = frame_box(lo, hi, r->fovy_, static_cast<double>(width) / height,
                           kOverviewAzimuth, kOverviewElevation, 0.03);
  r->camera_ = r->overview_;
  r->pixels_.resize(static_cast<size_t>(width) * height * 3);
  r->flipped_.resize(r->pixels_.size());
  return r;
}

void Renderer::frame_also(const std::vector<Vec3>& points) {
  Vec3 lo, hi;
  overview_box(model_, space_, points, &lo, &hi);
  overview_ = frame_box(lo, hi, fovy_, static_cast<double>(width_) / height_, kOverviewAzimuth,
                        kOverviewElevation, 0.03);
  camera_ = overview_;
}

Renderer::~Renderer() {
  // MuJoCo's render context is freed in its own GL context (several renderers may share a thread).
  if (have_context_ && gl_) gl_->make_current();
  if (have_context_) mjr_freeContext(&context_);
  if (have_scene_) mjv_freeScene(&scene_);
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void Renderer::capture(const mjData* d) { mj_copyData(data_, model_, d); }

std::vector<Vec3> Renderer::drone_positions() const {
  const mjData* d = data_;
  std::vector<Vec3> p;
  for (int body : drone_body_)
    p.push_back({d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]});
  return p;
}

FreeCamera Renderer::chase_camera(int drone, Vec3 position) {
  // The heading follows the drone's direction of travel, smoothed so the view does not jitter;
  // it starts along the planned path.
  if (chase_drone_ != drone) {
    chase_drone_ = drone;
    chase_last_ = position;
    Vec3 ahead = position + Vec3{1, 0, 0};
    if (drone < static_cast<int>(space_.plans.size()) && space_.plans[drone].size() >= 2)
      ahead = space_.plans[drone].back();
    chase_azimuth_ = std::atan2(ahead.y - position.y, ahead.x - position.x) * 180 / M_PI;
  }
  const Vec3 moved = position - chase_last_;
  if (std::hypot(moved.x, moved.y) > 20.0) {  // Re-aim after 20 m of horizontal travel.
    const double heading = std::atan2(moved.y, moved.x) * 180 / M_PI;
    const double turn = std::remainder(heading - chase_azimuth_, 360.0);
    chase_azimuth_ += 0.3 * turn;
    chase_last_ = position;
  }
  FreeCamera c;
  c.lookat = position;
  c.distance = kChaseDistance;
  c.azimuth = chase_azimuth_;
  c.elevation = kChaseElevation;
  return c;
}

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
  // own distance (the camera stands close to it).
  // Under each, a drop line to the ground and a dark shadow there.
  const std::vector<Vec3> drones = drone_positions();
  for (size_t i = 0; i < drones.size(); ++i) {
    const double scale = std::max(0.2, distance(drones[i], eye) / camera_.distance);
    const Rgba colour = drone_colour(static_cast<int>(i));
    add_sphere(&scene_, drones[i], kDronePixels * mpp * scale, colour, eye);
    const Vec3 below = on_ground(drones[i]);
    add_segment(&scene_, below, drones[i], kDropPixels * mpp * scale, {colour.r, colour.g, colour.b, 0.7f},
                eye);
    add_disc(&scene_, below, kShadowPixels * mpp * scale, 0.3 * mpp, {0.05f, 0.05f, 0.05f, 0.6f}, eye);
  }
}

namespace {

// Width of a text in pixels with a font's character widths.
int text_width(const std::string& text, const int* widths) {
  int w = 0;
  for (char ch : text) w += widths[static_cast<unsigned char>(ch) & 127];
  return w;
}

}  // namespace

bool Renderer::obstacle_label_centre(const Obstacle& o, double* col, double* row) const {
  // Half a plate above the top of the obstacle's outline: the point of its sphere highest in
  // the image is the centre plus the radius along the camera's up.
  const Vec3 top = o.centre + o.radius * camera_frame(camera_).up;
  if (!project_to_image(camera_, fovy_, width_, height_, top, col, row)) return false;
  const int h = context_.charHeight + 4;
  *row -= 0.5 * h + 2;
  const std::string label = "obstacle " + std::to_string(o.number);
  const double w = text_width(label, context_.charWidth) + context_.charHeight / 2;
  return *col - w / 2 >= 0 && *col + w / 2 <= width_ && *row - h / 2.0 >= 0 &&
         *row + h / 2.0 <= height_;
}

void Renderer::draw_obstacle_labels() {
  // "obstacle k" on a dark plate (mjr_label takes a rectangle in pixels from the bottom left and
  // centres its text in it).
  for (const Obstacle& o : obstacles_) {
    double col, row;
    if (!obstacle_label_centre(o, &col, &row)) continue;
    const std::string label = "obstacle " + std::to_string(o.number);
    const int w = text_width(label, context_.charWidth) + context_.charHeight / 2;
    const int h = context_.charHeight + 4;
    const mjrRect plate = {static_cast<int>(std::lround(col)) - w / 2,
                           height_ - static_cast<int>(std::lround(row)) - h / 2, w, h};
    mjr_label(plate, mjFONT_NORMAL, label.c_str(), 0.1f, 0.1f, 0.12f, 0.75f, 1, 1, 1, &context_);
  }
}

void Renderer::draw_text(const FrameText& text) {
  // mjr_text places text relative to the current viewport: the whole frame until mjr_overlay,
  // mjr_rectangle or mjr_label narrow it to their rectangle. So: the legend first, then each
  // plate and the text on it.
  // 1 - Bottom left, each drone's name in its colour and its height above the ground.
  const int n = std::max(drones(), static_cast<int>(space_.plans.size()));
  const std::vector<Vec3> at = drone_positions();
  const float line = 1.2f * static_cast<float>(context_.charHeight) / static_cast<float>(height_);
  for (int i = 0; i < n; ++i) {
    const Rgba c = drone_colour(i);
    std::string label = "drone " + std::to_string(i + 1);
    if (i < static_cast<int>(at.size())) {
      char up[48];
      std::snprintf(up, sizeof up, "  %.0f m up", at[i].z - space_.lower.z);
      label += up;
    }
    const float y = 0.02f + line * static_cast<float>(n - 1 - i);
    mjr_text(mjFONT_SHADOW, label.c_str(), &context_, 0.01f, y, c.r, c.g, c.b);
  }
  // 2 - The banner (heading and its lines on a dark plate at the top left), else the left table.
  const mjrRect viewport = {0, 0, width_, height_};
  if (!text.heading.empty()) {
    const int margin = context_.charHeight / 2, step = context_.charHeight + 4;
    int widest = text_width(text.heading, context_.charWidthBig);
    for (const std::string& l : text.banner_lines)
      widest = std::max(widest, text_width(l, context_.charWidth));
    const int plate_w = std::min(width_, widest + 2 * margin);
    const int plate_h = std::min(height_, 2 * margin + context_.charHeightBig + 4 +
                                              static_cast<int>(text.banner_lines.size()) * step);
    const mjrRect plate = {0, height_ - plate_h, plate_w, plate_h};
    mjr_rectangle(plate, 0.08f, 0.08f, 0.1f, 0.7f);  // The viewport is now the plate.
    int baseline = plate_h - margin - context_.charHeightBig + 4;  // Pixels from its bottom.
    auto at_plate = [&](int font, const std::string& t, const float* rgb) {
      mjr_text(font, t.c_str(), &context_, static_cast<float>(margin) / plate_w,
               static_cast<float>(baseline) / plate_h, rgb[0], rgb[1], rgb[2]);
    };
    const float white[3] = {1, 1, 1};
    at_plate(mjFONT_BIG, text.heading, white);
    baseline -= 4;
    for (const std::string& l : text.banner_lines) {
      baseline -= step;
      at_plate(mjFONT_SHADOW, l, text.banner_colour);
    }
  } else if (!text.labels.empty()) {
    mjr_overlay(mjFONT_SHADOW, mjGRID_TOPLEFT, viewport, text.labels.c_str(),
                text.values.c_str(), &context_);
  }
  // 3 - The right table; the obstacles' labels.
  if (!text.right_labels.empty())
    mjr_overlay(mjFONT_SHADOW, text.right_corner, viewport, text.right_labels.c_str(),
                text.right_values.c_str(), &context_);
  draw_obstacle_labels();
}

const std::vector<unsigned char>& Renderer::render(const Trails& trails, CameraChoice camera,
                                                   const FrameText& text) {
  // 1 - This thread draws.
  gl_->make_current();

  // 2 - The camera.
  if (camera.kind == CameraKind::kChase && camera.drone >= 0 && camera.drone < drones()) {
    camera_ = chase_camera(camera.drone, drone_positions()[camera.drone]);
  } else {
    camera_ = overview_;
  }
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = camera_.lookat.x;
  cam.lookat[1] = camera_.lookat.y;
  cam.lookat[2] = camera_.lookat.z;
  cam.distance = camera_.distance;
  cam.azimuth = camera_.azimuth;
  cam.elevation = camera_.elevation;

  // 3 - The model's geoms, then the decorations.
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  mjv_updateScene(model_, data_, &option_, nullptr, &cam, mjCAT_ALL, &scene_);
  add_decorations(trails, metres_per_pixel(camera_, fovy_, height_));

  // 4 - Render, overlay, read back (GL's rows are bottom first).
  const auto t1 = clock::now();
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  draw_text(text);
  const auto t2 = clock::now();
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::memcpy(pixels_.data() + row * y, flipped_.data() + row * (height_ - 1 - y), row);
  const auto t3 = clock::now();
  times_.frames++;
  times_.scene += std::chrono::duration<double>(t1 - t0).count();
  times_.draw += std::chrono::duration<double>(t2 - t1).count();
  times_.readback += std::chrono::duration<double>(t3 - t2).count();
  return pixels_;
}

}  // namespace swarmsim
