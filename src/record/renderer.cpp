#include "record/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "model/mjcf.h"

namespace swarmsim {
namespace {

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

  // 2 - The renderer's own model with its visual settings, and the parts it labels and follows.
  r->model_ = mj_copyModel(nullptr, m);
  r->data_ = mj_makeData(r->model_);
  r->set_visual_settings();
  r->find_model_parts();

  // 3 - MuJoCo's abstract scene and render context, drawing into the offscreen buffer.
  if (!r->make_render_context(why)) return nullptr;

  // 4 - The overview camera.
  Vec3 lo, hi;
  overview_box(r->model_, space, {}, &lo, &hi);
  r->overview_ = frame_box(lo, hi, r->fovy_, static_cast<double>(width) / height,
                           kOverviewAzimuth, kOverviewElevation, 0.03);
  r->camera_ = r->overview_;
  r->pixels_.resize(static_cast<size_t>(width) * height * 3);
  r->flipped_.resize(r->pixels_.size());
  return r;
}

// Offscreen size, quality, clip planes for km-sized scenes, a headlight, translucent obstacles
// (no shadows or haze: meaningless at this scale, make_render_context turns them off).
void Renderer::set_visual_settings() {
  mjModel* own = model_;
  own->vis.global.offwidth = width_;
  own->vis.global.offheight = height_;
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
  // The flying space is the model's extent: clip planes from 1 m to 5 extents.
  const Vec3 size = space_.upper - space_.lower;
  own->stat.extent = norm(size);
  own->stat.center[0] = 0.5 * (space_.lower.x + space_.upper.x);
  own->stat.center[1] = 0.5 * (space_.lower.y + space_.upper.y);
  own->stat.center[2] = 0.5 * (space_.lower.z + space_.upper.z);
  own->vis.map.znear = static_cast<float>(1.0 / own->stat.extent);  // 1 m.
  own->vis.map.zfar = 5.0f;                                          // 5 extents.
  own->vis.headlight.active = 1;
  for (int i = 0; i < 3; ++i) {
    own->vis.headlight.ambient[i] = 0.35f;  // With diffuse and emission, a lit face <= 1:
    own->vis.headlight.diffuse[i] = 0.5f;   // colours keep their hue instead of clipping.
    own->vis.headlight.specular[i] = 0.1f;
  }
  fovy_ = own->vis.global.fovy;
  for (int g = 0; g < own->ngeom; ++g) {
    const char* name = mj_id2name(own, mjOBJ_GEOM, g);
    if (name && std::strncmp(name, "obstacle", 8) == 0) own->geom_rgba[4 * g + 3] = kObstacleAlpha;
  }
}

// The ground (whether there is one), the obstacles to label and the drones' bodies, by the
// model's names (src/model/mjcf.h).
void Renderer::find_model_parts() {
  const mjModel* own = model_;
  for (int g = 0; g < own->ngeom; ++g) {
    const char* name = mj_id2name(own, mjOBJ_GEOM, g);
    if (own->geom_type[g] == mjGEOM_PLANE) model_has_ground_ = true;
    // Obstacles are labelled with the number of their name (obstacle k = the k-th [[obstacle]]).
    if (name && std::strncmp(name, "obstacle", 8) == 0) {
      char* end = nullptr;
      const long k = std::strtol(name + 8, &end, 10);
      if (end != name + 8 && *end == '\0')
        obstacles_.push_back({{own->geom_pos[3 * g], own->geom_pos[3 * g + 1],
                               own->geom_pos[3 * g + 2]},
                              own->geom_rbound[g], static_cast<int>(k)});
    }
  }
  for (int i = 0;; ++i) {
    const int body = mj_name2id(own, mjOBJ_BODY, drone_name(i).c_str());
    if (body < 0) break;
    drone_body_.push_back(body);
  }
}

// MuJoCo's abstract scene and render context (its errors caught as a `why`), drawing into the
// offscreen buffer, with no shadow, reflection, haze, fog or skybox.
bool Renderer::make_render_context(std::string* why) {
  mjModel* own = model_;
  mjv_defaultOption(&option_);
  option_.sitegroup[2] = 0;  // The model's plan and bounds sites: drawn here, sized to the view.
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  void (*previous)(const char*) = mju_user_error;
  mju_user_error = throw_mujoco_error;
  try {
    mjv_makeScene(own, &scene_, own->ngeom + kDecorationBudget);
    have_scene_ = true;
    mjr_makeContext(own, &context_, font_scale(height_));
    have_context_ = true;
  } catch (const std::exception& e) {
    mju_user_error = previous;
    if (why) *why = std::string("MuJoCo could not create its render context: ") + e.what();
    return false;
  }
  mju_user_error = previous;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    if (why) *why = "MuJoCo's offscreen framebuffer is not available in this GL context";
    return false;
  }
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_HAZE] = 0;
  scene_.flags[mjRND_FOG] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  return true;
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
