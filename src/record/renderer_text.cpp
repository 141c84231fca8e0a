// The text a frame carries (src/record/renderer.h): the drones' legend, the banner or the table
// at the top left, the table at the right, and the obstacles' labels, drawn with MuJoCo's fonts
// over the rendered scene.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "record/markers.h"
#include "record/renderer.h"

namespace swarmsim {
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
  //    As many as fit below the top left table (a large swarm's legend would run into it): the
  //    first ones, then a line saying how many more.
  const int n = std::max(drones(), static_cast<int>(space_.plans.size()));
  const std::vector<Vec3> at = drone_positions();
  const float line = 1.2f * static_cast<float>(context_.charHeight) / static_cast<float>(height_);
  const std::string& top = text.heading.empty() ? text.labels : text.heading;
  int table_lines = top.empty() ? 0 : 1 + static_cast<int>(std::count(top.begin(), top.end(), '\n'));
  if (!text.heading.empty()) table_lines += 1 + static_cast<int>(text.banner_lines.size());
  const int room = std::max(1, static_cast<int>((1.0f - 0.02f) / line) - table_lines - 1);
  const int shown = n <= room ? n : room - 1;
  if (shown < n) {
    const std::string more = "... and " + std::to_string(n - shown) + " more drones";
    mjr_text(mjFONT_SHADOW, more.c_str(), &context_, 0.01f, 0.02f, 1, 1, 1);
  }
  for (int i = 0; i < shown; ++i) {
    const Rgba c = drone_colour(i);
    std::string label = "drone " + std::to_string(i + 1);
    if (i < static_cast<int>(at.size())) {
      char up[48];
      std::snprintf(up, sizeof up, "  %.0f m up", at[i].z - space_.lower.z);
      label += up;
    }
    const float y = 0.02f + line * static_cast<float>((shown < n ? shown : n - 1) - i);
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

}  // namespace swarmsim
