// MuJoCo's free camera as plain geometry: where it sits, where it looks, and how far it must stand
// back to frame a box. Conventions of mjv_updateCamera (mjCAMERA_FREE): angles in degrees,
// forward = (cos el cos az, cos el sin az, sin el), up = (-sin el cos az, -sin el sin az, cos el),
// eye = lookat - distance * forward; negative elevation looks down.
#pragma once

#include "common/vec3.h"

namespace swarmsim {

struct FreeCamera {
  Vec3 lookat;            // Point looked at (m).
  double distance = 1;    // Eye to lookat (m).
  double azimuth = 90;    // Heading of the view direction from +x toward +y (deg).
  double elevation = -45; // Pitch of the view direction; < 0 looks down (deg).
};

struct CameraFrame {
  Vec3 eye;      // Eye position (m).
  Vec3 forward;  // Unit view direction.
  Vec3 up;       // Unit up direction of the image.
  Vec3 right;    // Unit right direction of the image (forward x up).
};

CameraFrame camera_frame(const FreeCamera& camera);

// The camera with the given azimuth and elevation (deg) that looks at the centre of the box
// [lower, upper] and stands just far enough back that every corner lies inside the image
// (vertical field of view fovy (deg), aspect = width / height), with `margin` of the image
// (e.g. 0.05 = 5 %) left free on each side.
FreeCamera frame_box(Vec3 lower, Vec3 upper, double fovy_deg, double aspect, double azimuth,
                     double elevation, double margin);

// Size of one pixel at the lookat distance (m / pixel), for markers drawn a fixed number of
// pixels wide.
double metres_per_pixel(const FreeCamera& camera, double fovy_deg, int image_height);

// Where p (m) appears in a width x height image of `camera` (vertical field of view fovy (deg),
// MuJoCo's symmetric frustum): *col from the left edge, *row from the top edge (pixels). False
// when p is behind the camera (nothing is set then).
bool project_to_image(const FreeCamera& camera, double fovy_deg, int width, int height, Vec3 p,
                      double* col, double* row);

}  // namespace swarmsim
