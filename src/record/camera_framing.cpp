#include "record/camera_framing.h"

#include <algorithm>
#include <cmath>

namespace swarmsim {
namespace {

constexpr double kDegree = M_PI / 180.0;  // One degree (rad).

Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace

CameraFrame camera_frame(const FreeCamera& camera) {
  const double ca = std::cos(camera.azimuth * kDegree), sa = std::sin(camera.azimuth * kDegree);
  const double ce = std::cos(camera.elevation * kDegree), se = std::sin(camera.elevation * kDegree);
  CameraFrame f;
  f.forward = {ce * ca, ce * sa, se};
  f.up = {-se * ca, -se * sa, ce};
  f.right = cross(f.forward, f.up);
  f.eye = camera.lookat - camera.distance * f.forward;
  return f;
}

FreeCamera frame_box(Vec3 lower, Vec3 upper, double fovy_deg, double aspect, double azimuth,
                     double elevation, double margin) {
  FreeCamera camera;
  camera.lookat = 0.5 * (lower + upper);
  camera.azimuth = azimuth;
  camera.elevation = elevation;
  camera.distance = 0;
  const CameraFrame f = camera_frame(camera);  // Directions only: eye = lookat here.
  // Half-angle tangents of the usable image, margins removed.
  const double tan_y = std::tan(0.5 * fovy_deg * kDegree) * (1 - 2 * margin);
  const double tan_x = std::tan(0.5 * fovy_deg * kDegree) * aspect * (1 - 2 * margin);
  // A corner p (relative to lookat) has depth distance + p.forward and must satisfy
  // |p.right| <= tan_x * depth and |p.up| <= tan_y * depth.
  double distance = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 c = {corner & 1 ? upper.x : lower.x, corner & 2 ? upper.y : lower.y,
                    corner & 4 ? upper.z : lower.z};
    const Vec3 p = c - camera.lookat;
    const double along = dot(p, f.forward);
    distance = std::max(distance, std::abs(dot(p, f.right)) / tan_x - along);
    distance = std::max(distance, std::abs(dot(p, f.up)) / tan_y - along);
  }
  camera.distance = distance;
  return camera;
}

double metres_per_pixel(const FreeCamera& camera, double fovy_deg, int image_height) {
  return 2 * camera.distance * std::tan(0.5 * fovy_deg * kDegree) / image_height;
}

bool project_to_image(const FreeCamera& camera, double fovy_deg, int width, int height, Vec3 p,
                      double* col, double* row) {
  const CameraFrame f = camera_frame(camera);
  const Vec3 v = p - f.eye;
  const double depth = dot(v, f.forward);
  if (depth <= 0) return false;
  // Normalised device coordinates in [-1, 1] across the image, y up.
  const double tan_y = std::tan(0.5 * fovy_deg * kDegree);
  const double tan_x = tan_y * width / height;
  const double x = dot(v, f.right) / (depth * tan_x), y = dot(v, f.up) / (depth * tan_y);
  *col = 0.5 * (x + 1) * width;
  *row = 0.5 * (1 - y) * height;
  return true;
}

}  // namespace swarmsim
