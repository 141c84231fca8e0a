// The off-screen renderer: camera geometry against MuJoCo's own camera, and one rendered frame of
// a tiny scene checked pixel by pixel where the obstacle and a drone project.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "record/camera_framing.h"
#include "record/markers.h"
#include "record/record_options.h"
#include "record/renderer.h"
#include "record/trails.h"
#include "record/video_encoder.h"
#include "record_scene.h"

namespace swarmsim {
namespace {

using testing::kDrone0Start;
using testing::kObstacleCentre;
using testing::kObstacleRadius;

constexpr int kWidth = 320, kHeight = 240;  // Frame size of these tests (pixels).

struct Pixel {
  double col, row;  // Column from the left, row from the top (pixels).
};

// Perspective projection of p with MuJoCo's OpenGL camera (glFrustum of mjr_render).
Pixel project(const mjvGLCamera& c, Vec3 p, int width, int height) {
  const Vec3 pos = {c.pos[0], c.pos[1], c.pos[2]};
  const Vec3 f = {c.forward[0], c.forward[1], c.forward[2]};
  const Vec3 u = {c.up[0], c.up[1], c.up[2]};
  const Vec3 r = {f.y * u.z - f.z * u.y, f.z * u.x - f.x * u.z, f.x * u.y - f.y * u.x};
  const Vec3 v = p - pos;
  const double z = dot(v, f), x = dot(v, r), y = dot(v, u);
  const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_w = half_h * width / height;
  const double ndc_x = (x * c.frustum_near / z - c.frustum_center) / half_w;
  const double ndc_y = (y * c.frustum_near / z - 0.5 * (c.frustum_top + c.frustum_bottom)) / half_h;
  return {(ndc_x + 1) / 2 * width, (1 - ndc_y) / 2 * height};
}

// Hue (deg, [0, 360)) and saturation ([0, 1]) of an rgb pixel.
void hue_saturation(const unsigned char* rgb, double* hue, double* sat) {
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  *sat = mx > 0 ? c / mx : 0;
  double h = 0;
  if (c > 0) {
    if (mx == r) h = std::fmod((g - b) / c + 6, 6);
    else if (mx == g) h = (b - r) / c + 2;
    else h = (r - g) / c + 4;
  }
  *hue = 60 * h;
}

double hue_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360 - d);
}

// Share of the pixels in a (2k+1)^2 window around `at` whose hue is within `tol` deg of `hue`
// with saturation above 0.4.
double share_with_hue(const std::vector<unsigned char>& img, Pixel at, double hue, double tol,
                      int k = 2) {
  int n = 0, hits = 0;
  for (int dr = -k; dr <= k; ++dr)
    for (int dc = -k; dc <= k; ++dc) {
      const int row = static_cast<int>(at.row) + dr, col = static_cast<int>(at.col) + dc;
      if (row < 0 || row >= kHeight || col < 0 || col >= kWidth) continue;
      double h, s;
      hue_saturation(&img[(static_cast<size_t>(row) * kWidth + col) * 3], &h, &s);
      ++n;
      hits += s > 0.4 && hue_distance(h, hue) <= tol;
    }
  return n ? static_cast<double>(hits) / n : 0;
}

double hue_of(Rgba c) {
  const unsigned char rgb[3] = {static_cast<unsigned char>(255 * c.r),
                                static_cast<unsigned char>(255 * c.g),
                                static_cast<unsigned char>(255 * c.b)};
  double h, s;
  hue_saturation(rgb, &h, &s);
  return h;
}

// With SWARMSIM_TEST_FRAMES=DIR set, saves a frame as DIR/name.png for a person to look at.
void keep_for_viewing(const std::vector<unsigned char>& img, const std::string& name) {
  const char* dir = std::getenv("SWARMSIM_TEST_FRAMES");
  std::string why;
  if (dir && !write_png(std::string(dir) + "/" + name + ".png", kWidth, kHeight, img.data(), &why))
    ADD_FAILURE() << why;
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::load_record_model();
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    std::string why;
    renderer_ = Renderer::create(model_.get(), testing::record_space(), kWidth, kHeight, &why);
    ASSERT_TRUE(renderer_) << why;
    renderer_->capture(data_.get());
    trails_.record(renderer_->drone_positions());
  }
  testing::ModelPtr model_;
  testing::DataPtr data_;
  std::unique_ptr<Renderer> renderer_;
  Trails trails_{10.0};
};

TEST_F(RenderTest, OurCameraFrameIsMujocos) {
  renderer_->render(trails_, CameraChoice{}, FrameText{});
  const CameraFrame f = camera_frame(renderer_->camera());
  const mjvGLCamera& gl = renderer_->gl_camera();
  // mjvGLCamera is float: agree to 1e-4 of the camera distance.
  const double tol = 1e-4 * renderer_->camera().distance;
  EXPECT_NEAR(f.eye.x, gl.pos[0], tol);
  EXPECT_NEAR(f.eye.y, gl.pos[1], tol);
  EXPECT_NEAR(f.eye.z, gl.pos[2], tol);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f.forward[i], gl.forward[i], 1e-5);
    EXPECT_NEAR(f.up[i], gl.up[i], 1e-5);
  }
  // Near and far planes bracket the whole scene: 1 m to 5 extents.
  EXPECT_LT(gl.frustum_near, 2.0);
  EXPECT_GT(gl.frustum_far, 2 * renderer_->camera().distance);
}

TEST_F(RenderTest, OverviewFrameShowsObstacleAndDronesInTheirColours) {
  const auto& img = renderer_->render(trails_, CameraChoice{}, FrameText{});
  ASSERT_EQ(img.size(), static_cast<size_t>(kWidth) * kHeight * 3);
  keep_for_viewing(img, "overview");

  // 1 - Not uniform: the grey-level standard deviation is well above zero.
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < img.size(); i += 3) {
    const double y = (img[i] + img[i + 1] + img[i + 2]) / 3.0;
    sum += y;
    sum2 += y * y;
  }
  const double n = img.size() / 3.0, mean = sum / n;
  EXPECT_GT(std::sqrt(sum2 / n - mean * mean), 10.0) << "mean grey " << mean;

  // 2 - The obstacle's centre projects onto red pixels (the obstacle is pure red, hue 0) ...
  const mjvGLCamera& gl = renderer_->gl_camera();
  const Pixel centre = project(gl, kObstacleCentre, kWidth, kHeight);
  ASSERT_GT(centre.col, 0);
  ASSERT_LT(centre.col, kWidth);
  ASSERT_GT(centre.row, 0);
  ASSERT_LT(centre.row, kHeight);
  EXPECT_GE(share_with_hue(img, centre, 0, 15), 0.9) << "at " << centre.col << ", " << centre.row;

  // ... and a point two radii beside it, across the view, does not.
  const CameraFrame f = camera_frame(renderer_->camera());
  const Pixel beside = project(gl, kObstacleCentre + 2 * kObstacleRadius * f.right, kWidth, kHeight);
  EXPECT_LE(share_with_hue(img, beside, 0, 15), 0.1) << "at " << beside.col << ", " << beside.row;

  // 3 - Drone 0, 0.6 m wide, is a visible dot in its own colour.
  const Pixel drone = project(gl, kDrone0Start, kWidth, kHeight);
  EXPECT_GE(share_with_hue(img, drone, hue_of(drone_colour(0)), 12, 1), 0.9);
}

TEST_F(RenderTest, ChaseCameraCentresItsDrone) {
  const CameraChoice chase{CameraKind::kChase, 1};
  const auto& img = renderer_->render(trails_, chase, FrameText{});
  keep_for_viewing(img, "chase");
  EXPECT_EQ(renderer_->camera().lookat, testing::kDrone1Start);
  const Pixel p = project(renderer_->gl_camera(), testing::kDrone1Start, kWidth, kHeight);
  EXPECT_NEAR(p.col, kWidth / 2.0, 0.5);
  EXPECT_NEAR(p.row, kHeight / 2.0, 0.5);
  EXPECT_GE(share_with_hue(img, p, hue_of(drone_colour(1)), 12), 0.9);
}

TEST_F(RenderTest, ProjectionIsMujocosCamera) {
  renderer_->render(trails_, CameraChoice{}, FrameText{});
  // Our projection of the obstacle's centre and of a drone lands where MuJoCo's GL camera puts
  // them, to a hundredth of a pixel.
  for (const Vec3& p : {kObstacleCentre, kDrone0Start, testing::kDrone1Start}) {
    double col = 0, row = 0;
    ASSERT_TRUE(project_to_image(renderer_->camera(), renderer_->fovy(), kWidth, kHeight, p, &col,
                                 &row));
    const Pixel gl = project(renderer_->gl_camera(), p, kWidth, kHeight);
    EXPECT_NEAR(col, gl.col, 0.01);
    EXPECT_NEAR(row, gl.row, 0.01);
  }
  // A point behind the camera does not project.
  const CameraFrame f = camera_frame(renderer_->camera());
  double col, row;
  EXPECT_FALSE(project_to_image(renderer_->camera(), renderer_->fovy(), kWidth, kHeight,
                                f.eye - 10.0 * f.forward, &col, &row));
}

TEST_F(RenderTest, ObstacleIsLabelledWithItsNumberAboveIt) {
  const auto& img = renderer_->render(trails_, CameraChoice{}, FrameText{});
  keep_for_viewing(img, "labels");
  // Obstacle 1 of the model (geom "obstacle1") with its radius.
  ASSERT_EQ(renderer_->obstacles().size(), 1u);
  const Renderer::Obstacle& o = renderer_->obstacles()[0];
  EXPECT_EQ(o.number, 1);
  EXPECT_EQ(o.centre, kObstacleCentre);
  EXPECT_NEAR(o.radius, kObstacleRadius, 1e-9);
  // The label's centre is above the obstacle's centre in the image (rows grow downwards) ...
  double col, row;
  ASSERT_TRUE(renderer_->obstacle_label_centre(o, &col, &row));
  const Pixel centre = project(renderer_->gl_camera(), kObstacleCentre, kWidth, kHeight);
  EXPECT_LT(row, centre.row - 10);
  // ... and there the frame shows white text on a dark plate: within 8 rows and 40 columns of
  // it, some pixels near white and many dark; none of the obstacle's red.
  int white = 0, dark = 0, red = 0;
  for (int r = static_cast<int>(row) - 8; r <= static_cast<int>(row) + 8; ++r)
    for (int c = static_cast<int>(col) - 40; c <= static_cast<int>(col) + 40; ++c) {
      const unsigned char* p = &img[(static_cast<size_t>(r) * kWidth + c) * 3];
      white += p[0] > 220 && p[1] > 220 && p[2] > 220;
      dark += p[0] < 70 && p[1] < 70 && p[2] < 70;
      red += p[0] > 150 && p[1] < 60 && p[2] < 60;
    }
  EXPECT_GT(white, 20);
  EXPECT_GT(dark, 200);
  EXPECT_LT(red, 5);
}

TEST_F(RenderTest, DronesCastAShadowOnTheGround) {
  const auto& img = renderer_->render(trails_, CameraChoice{}, FrameText{});
  // Under drone 0 (150 m up) on the ground z = 0 a dark disc 60 % opaque, (0.05, 0.05, 0.05):
  // there the ground is darker than 60 m beside it (the disc's radius is 6 pixels, 33 m) by more
  // than half the blend, 0.6 (g - 0.05). (The disc stands 2 pixels above the ground.)
  const Pixel under = project(renderer_->gl_camera(), {kDrone0Start.x, kDrone0Start.y, 0},
                              kWidth, kHeight);
  const Pixel beside = project(renderer_->gl_camera(), {kDrone0Start.x - 60, kDrone0Start.y, 0},
                               kWidth, kHeight);
  auto grey = [&](Pixel p) {
    const unsigned char* q =
        &img[(static_cast<size_t>(std::lround(p.row)) * kWidth + std::lround(p.col)) * 3];
    return (q[0] + q[1] + q[2]) / 3.0;
  };
  EXPECT_LT(grey(under), grey(beside) - 0.3 * (grey(beside) - 0.05 * 255))
      << "under " << grey(under) << ", beside " << grey(beside);
}

// A drone waiting for its departure (FlyingSpace::departures, frame time before it) is drawn
// on a white pad of radius 12 pixels, 70 % opaque over the ground: around drone 0 the near-white
// pixels (every channel above 185) are many more than in the same frame without the schedule,
// and drone 1, departing at 0, has none more.
TEST_F(RenderTest, AWaitingDroneStandsOnAWhitePad) {
  FlyingSpace space = testing::record_space();
  space.departures = {10, 0};  // The captured state is at t = 0.
  std::string why;
  auto waiting = Renderer::create(model_.get(), space, kWidth, kHeight, &why);
  ASSERT_TRUE(waiting) << why;
  waiting->capture(data_.get());
  const auto with = waiting->render(trails_, CameraChoice{}, FrameText{});
  keep_for_viewing(with, "waiting");
  const auto without = renderer_->render(trails_, CameraChoice{}, FrameText{});
  auto white_near = [&](const std::vector<unsigned char>& img, Vec3 at) {
    const Pixel c = project(renderer_->gl_camera(), at, kWidth, kHeight);
    int n = 0;
    for (int dr = -14; dr <= 14; ++dr)
      for (int dc = -14; dc <= 14; ++dc) {
        const int row = static_cast<int>(c.row) + dr, col = static_cast<int>(c.col) + dc;
        if (row < 0 || row >= kHeight || col < 0 || col >= kWidth) continue;
        const unsigned char* q = &img[(static_cast<size_t>(row) * kWidth + col) * 3];
        n += q[0] > 185 && q[1] > 185 && q[2] > 185;
      }
    return n;
  };
  EXPECT_GT(white_near(with, kDrone0Start), white_near(without, kDrone0Start) + 100)
      << white_near(with, kDrone0Start) << " against " << white_near(without, kDrone0Start);
  EXPECT_LE(white_near(with, testing::kDrone1Start), white_near(without, testing::kDrone1Start) + 5);
}

TEST_F(RenderTest, BannerInItsColourAtTheTopLeft) {
  FrameText text;
  text.heading = "planner";
  text.banner_lines = {"PASS: every drone"};
  text.banner_colour[0] = 0, text.banner_colour[1] = 1, text.banner_colour[2] = 0;
  const auto& img = renderer_->render(trails_, CameraChoice{}, text);
  keep_for_viewing(img, "banner");
  auto greens = [&](int col0, int col1, int row0, int row1) {
    int n = 0;
    for (int r = row0; r < row1; ++r)
      for (int c = col0; c < col1; ++c) {
        const unsigned char* p = &img[(static_cast<size_t>(r) * kWidth + c) * 3];
        n += p[1] > 200 && p[0] < 100 && p[2] < 100;
      }
    return n;
  };
  EXPECT_GT(greens(0, kWidth / 2, 0, kHeight / 3), 30);  // The line, top left.
  EXPECT_EQ(greens(kWidth / 2, kWidth, 0, kHeight), 0);   // Nothing green elsewhere.
  EXPECT_EQ(greens(0, kWidth, kHeight / 3, kHeight), 0);
}

TEST(CameraFraming, FramesABoxSeenStraightDown) {
  // A flat 2000 m square seen from above with a 90 deg field of view and a square image: its
  // half-width 1000 m fills the half-angle tan 45 = 1 at distance 1000 m; with 10 % margins,
  // tan is 0.8 and the distance 1250 m.
  const Vec3 lo = {-1000, -1000, 0}, hi = {1000, 1000, 0};
  EXPECT_NEAR(frame_box(lo, hi, 90, 1.0, 90, -90, 0).distance, 1000, 1e-6);
  EXPECT_NEAR(frame_box(lo, hi, 90, 1.0, 90, -90, 0.1).distance, 1250, 1e-6);
  // A 2:1 image is limited by its height alone.
  EXPECT_NEAR(frame_box(lo, hi, 90, 2.0, 90, -90, 0).distance, 1000, 1e-6);
  // Metres per pixel at that distance: 2 * 1000 * tan 45 / 500 pixels = 4 m.
  EXPECT_NEAR(metres_per_pixel(frame_box(lo, hi, 90, 1.0, 90, -90, 0), 90, 500), 4.0, 1e-9);
}

TEST(CameraFraming, EveryCornerInsideAnObliqueView) {
  const Vec3 lo = {0, 0, 0}, hi = {16000, 16000, 800};
  const double fovy = 45, aspect = 16.0 / 9.0, margin = 0.03;
  const FreeCamera cam = frame_box(lo, hi, fovy, aspect, 90, -55, margin);
  const CameraFrame f = camera_frame(cam);
  const double ty = std::tan(fovy / 2 * M_PI / 180), tx = ty * aspect;
  double widest = 0;  // Largest corner coordinate as a share of the usable half-image.
  for (int k = 0; k < 8; ++k) {
    const Vec3 c = {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    const Vec3 v = c - f.eye;
    const double z = dot(v, f.forward);
    ASSERT_GT(z, 0);
    const double sx = std::abs(dot(v, f.right)) / (z * tx * (1 - 2 * margin));
    const double sy = std::abs(dot(v, f.up)) / (z * ty * (1 - 2 * margin));
    EXPECT_LE(sx, 1 + 1e-9);
    EXPECT_LE(sy, 1 + 1e-9);
    widest = std::max({widest, sx, sy});
  }
  EXPECT_NEAR(widest, 1.0, 1e-9);  // Tight: one corner touches the margin.
}

TEST(Trails, KeepsAPointEverySpacing) {
  // Spacing 10 m, drone moving 3 m a call: the tip follows until it is 10 m from the kept
  // point: x = 0 kept, tip 3, 6, 9, 12 (12 >= 10: kept), then tip 15.
  Trails t(10.0);
  for (int i = 0; i <= 5; ++i) t.record({{3.0 * i, 0, 0}});
  ASSERT_EQ(t.of(0).size(), 3u);
  EXPECT_EQ(t.of(0)[0].x, 0);
  EXPECT_EQ(t.of(0)[1].x, 12);
  EXPECT_EQ(t.of(0)[2].x, 15);
}

TEST(Trails, SimplifyDropsOnlyPointsWithinTolerance) {
  // 0.1 m tolerance: (3, 5) is 5 m off the chord and kept; then on the chord (0,0)-(3,5), (2,0)
  // is 1.71 m off and kept; (1, 0.05) is 0.05 m off the chord (0,0)-(2,0) and dropped.
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0.05, 0}, {2, 0, 0}, {3, 5, 0}, {4, 0, 0}};
  const std::vector<Vec3> s = simplify_polyline(p, 0.1);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0], p[0]);
  EXPECT_EQ(s[1], p[2]);
  EXPECT_EQ(s[2], p[3]);
  EXPECT_EQ(s[3], p[4]);
  // With 0.04 m, every point stays.
  EXPECT_EQ(simplify_polyline(p, 0.04).size(), 5u);
}

TEST(RecordOptions, CameraChoice) {
  EXPECT_EQ(parse_camera("overview", 5).kind, CameraKind::kOverview);
  const CameraChoice c = parse_camera("chase:2", 5);
  EXPECT_EQ(c.kind, CameraKind::kChase);
  EXPECT_EQ(c.drone, 1);  // 1-based on the command line.
  EXPECT_THROW(parse_camera("chase:0", 5), InputError);
  EXPECT_THROW(parse_camera("chase:6", 5), InputError);
  EXPECT_THROW(parse_camera("chase:x", 5), InputError);
  EXPECT_THROW(parse_camera("top", 5), InputError);
}

TEST(RecordOptions, Validation) {
  RecordOptions o;
  EXPECT_NO_THROW(validate_record_options(o));
  EXPECT_NEAR(o.frame_interval(), 1.0, 1e-12);  // 30 s per video s at 30 fps: 1 s per frame.
  o.width = 1281;
  EXPECT_THROW(validate_record_options(o), InputError);
  o.width = 1280;
  o.timelapse = 0;
  EXPECT_THROW(validate_record_options(o), InputError);
  o.timelapse = 30;
  o.video = "out.avi";
  EXPECT_THROW(validate_record_options(o), InputError);
}

}  // namespace
}  // namespace swarmsim
