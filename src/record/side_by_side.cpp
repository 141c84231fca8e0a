#include "record/side_by_side.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>

#include "common/number_format.h"
#include "common/stopwatch.h"
#include "record/trails.h"
#include "record/video_encoder.h"

namespace swarmsim {
namespace {

// Colours of the verdict banners: a pass in green, a fail in red (RGB in [0, 1]).
constexpr float kPassColour[3] = {0.35f, 1.0f, 0.35f};
constexpr float kFailColour[3] = {1.0f, 0.35f, 0.3f};
constexpr unsigned char kDivider[3] = {20, 20, 24};  // The two columns between the panes.

// One pane being drawn: its renderer, a state to pose, the trails, where it is on its tape.
struct Pane {
  const ComparedFlight* flight;
  std::unique_ptr<Renderer> renderer;
  DataPtr data;
  Trails trails;
  int cursor = -1;  // Last taped frame posed (-1: none yet).

  Pane(const ComparedFlight* f, double spacing) : flight(f), trails(spacing) {}

  // Advances to the last taped frame at or before t (s), recording the trails on the way, and
  // poses that state for the renderer.
  void advance_to(double t) {
    const FlightTape& tape = *flight->tape;
    const int before = cursor;
    while (cursor + 1 < tape.frames() && (cursor < 0 || tape.time(cursor + 1) <= t + 1e-9)) {
      ++cursor;
      std::vector<Vec3> at(tape.drones());
      for (int i = 0; i < tape.drones(); ++i) at[i] = tape.drone_position(cursor, i);
      trails.record(at);
    }
    if (cursor == before) return;
    const mjModel* m = tape.model();
    std::memcpy(data->qpos, tape.qpos(cursor), sizeof(mjtNum) * m->nq);
    mj_kinematics(m, data.get());
    mj_comPos(m, data.get());
    mj_camlight(m, data.get());
    renderer->capture(data.get());
  }

  double time() const { return flight->tape->time(std::max(cursor, 0)); }
};

FrameText pane_text(const Pane& pane, const RecordOptions& options, bool poster) {
  FrameText t;
  t.heading = pane.flight->heading;
  t.banner_lines = pane.flight->verdict_lines;
  const float* c = pane.flight->pass ? kPassColour : kFailColour;
  std::copy(c, c + 3, t.banner_colour);
  t.right_corner = mjGRID_BOTTOMRIGHT;
  t.right_labels = "simulated time";
  t.right_values = fixed(pane.time(), 1) + " s" + (poster ? " (end)" : "");
  if (!poster) {
    char b[64];
    std::snprintf(b, sizeof b, "%gx", options.timelapse);
    t.right_labels += "\ntime-lapse";
    t.right_values += std::string("\n") + b;
  }
  return t;
}

// Whether the outputs of a comparison are written, and the lines that say why not.
struct Outcome {
  std::FILE* log;
  bool ok = true;
  void fail(const std::string& what, const std::string& why) {
    std::fprintf(log, "swarmsim compare: %s: %s\n", what.c_str(), why.c_str());
    ok = false;
  }
};

// Both flights have frames, off-screen rendering works and ffmpeg is there; else `why`.
bool can_record(const ComparedFlight& left, const ComparedFlight& right, std::string* why) {
  if (!left.tape || !right.tape || left.tape->frames() == 0 || right.tape->frames() == 0) {
    *why = "a flight produced no frame to draw";
    return false;
  }
  if (!OffscreenContext::available(why)) return false;
  if (!on_path("ffmpeg")) {
    *why = "ffmpeg not found on PATH; install it with: apt-get install ffmpeg";
    return false;
  }
  return true;
}

// Trail points every 0.2 % of the flying space's width, as in fly's videos (m).
double trail_spacing(const FlyingSpace& s) {
  return std::max(1e-3, 0.002 * std::max(s.upper.x - s.lower.x, s.upper.y - s.lower.y));
}

// Each pane's renderer (pane_width x height pixels) and state; one camera for both: each pane
// frames the other's waypoints too. False (and `why`) when a renderer cannot be made.
bool set_up_panes(Pane (&panes)[2], int pane_width, int height, std::string* why) {
  for (int k = 0; k < 2; ++k) {
    Pane& p = panes[k];
    const FlyingSpace& s = p.flight->space;
    p.renderer = Renderer::create(p.flight->tape->model(), s, pane_width, height, why);
    if (!p.renderer) return false;
    p.data.reset(mj_makeData(p.flight->tape->model()));
    std::vector<Vec3> other;
    for (const Path& path : panes[1 - k].flight->space.plans) other.insert(other.end(), path.begin(), path.end());
    p.renderer->frame_also(other);
  }
  return true;
}

// Both panes drawn into `frame` (options.width x options.height RGB), a divider between.
void compose(Pane (&panes)[2], const RecordOptions& options, bool poster,
             std::vector<unsigned char>& frame) {
  const int pane_width = options.width / 2, height = options.height;
  const CameraChoice overview;
  for (int k = 0; k < 2; ++k) {
    const std::vector<unsigned char>& rgb =
        panes[k].renderer->render(panes[k].trails, overview, pane_text(panes[k], options, poster));
    for (int row = 0; row < height; ++row)
      std::memcpy(&frame[(static_cast<size_t>(row) * options.width + k * pane_width) * 3],
                  &rgb[static_cast<size_t>(row) * pane_width * 3], static_cast<size_t>(pane_width) * 3);
  }
  for (int row = 0; row < height; ++row)
    for (int col = pane_width - 1; col <= pane_width; ++col)
      std::memcpy(&frame[(static_cast<size_t>(row) * options.width + col) * 3], kDivider, 3);
}

// The video's frames at 0, every frame interval, and at `end` (s), into the encoder. False when
// ffmpeg stopped (said in `out`).
bool write_frames(Pane (&panes)[2], const RecordOptions& options, double end,
                  VideoEncoder& encoder, std::vector<unsigned char>& frame, SideBySideStats& st,
                  Outcome& out) {
  const double interval = options.frame_interval();
  std::string why;
  for (long j = 0;; ++j) {
    double t = j * interval;
    const bool last = t >= end - 1e-9;
    if (last) t = end;
    const auto t0 = std::chrono::steady_clock::now();
    for (Pane& p : panes) p.advance_to(t);
    compose(panes, options, false, frame);
    const auto t1 = std::chrono::steady_clock::now();
    st.render_seconds += std::chrono::duration<double>(t1 - t0).count();
    if (!encoder.add_frame(frame.data())) {
      encoder.close(&why);
      out.fail("no video " + options.video,
               "ffmpeg stopped at frame " + std::to_string(encoder.frames() + 1) + ": " + why);
      return false;
    }
    ++st.frames;
    st.encode_seconds += seconds_since(t1);
    if (last) return true;
  }
}

// Closes the video and says what was written (or why not) on out.log.
void close_video(VideoEncoder& encoder, const RecordOptions& options,
                 const std::string& scene_name, SideBySideStats& st, Outcome& out) {
  std::string why;
  const auto t0 = std::chrono::steady_clock::now();
  if (!encoder.close(&why)) {
    out.fail("no video " + options.video, why);
    return;
  }
  st.encode_seconds += seconds_since(t0);
  std::fprintf(out.log,
               "swarmsim compare: wrote video %s: %d frames, %dx%d (two panes) at %d fps "
               "(%.1f s of video, %g s simulated per video second); drawing %.1f s (%.0f ms a "
               "frame), ffmpeg %.1f s; scene %s\n",
               options.video.c_str(), st.frames, options.width, options.height, options.fps,
               static_cast<double>(st.frames) / options.fps, options.timelapse,
               st.render_seconds, st.frames ? 1000 * st.render_seconds / st.frames : 0.0,
               st.encode_seconds, scene_name.c_str());
}

}  // namespace

void FlightTape::on_frame(const mjModel* m, const mjData* d, double sim_time) {
  if (!model_) {
    model_.reset(mj_copyModel(nullptr, m));
    nq_ = m->nq;
    for (int i = 0;; ++i) {
      const int body = mj_name2id(m, mjOBJ_BODY, drone_name(i).c_str());
      if (body < 0 || m->body_jntnum[body] < 1) break;
      drone_qpos_.push_back(m->jnt_qposadr[m->body_jntadr[body]]);
    }
  }
  times_.push_back(sim_time);
  qpos_.insert(qpos_.end(), d->qpos, d->qpos + nq_);
}

Vec3 FlightTape::drone_position(int frame, int drone) const {
  const mjtNum* q = qpos(frame) + drone_qpos_[drone];
  return {q[0], q[1], q[2]};
}

int pane_of_column(int column, int width) {
  const int half = width / 2;
  if (column < half - 1) return 0;
  if (column > half) return 1;
  return -1;
}

bool record_side_by_side(const ComparedFlight& left, const ComparedFlight& right,
                         const RecordOptions& options, const std::string& scene_name,
                         std::FILE* log, SideBySideStats* stats) {
  SideBySideStats local;
  SideBySideStats& st = stats ? *stats : local;
  bool want_video = !options.video.empty(), want_poster = !options.poster.empty();
  if (!want_video && !want_poster) return true;
  Outcome out{log};
  const std::string outputs =
      want_video && want_poster ? "no video " + options.video + " and no poster " + options.poster
      : want_video              ? "no video " + options.video
                                : "no poster " + options.poster;

  // 1 - Off-screen rendering, ffmpeg, two taped flights.
  std::string why;
  if (!can_record(left, right, &why)) {
    out.fail(outputs, why);
    return false;
  }

  // 2 - A renderer per pane, each half the frame's width.
  Pane panes[2] = {Pane(&left, trail_spacing(left.space)), Pane(&right, trail_spacing(right.space))};
  if (!set_up_panes(panes, options.width / 2, options.height, &why)) {
    out.fail(outputs, why);
    return false;
  }

  // 3 - The encoder.
  std::unique_ptr<VideoEncoder> encoder;
  if (want_video) {
    VideoFormat format;
    format.width = options.width;
    format.height = options.height;
    format.fps = options.fps;
    encoder = VideoEncoder::open(options.video, format, &why);
    if (!encoder) {
      out.fail("no video " + options.video, why);
      want_video = false;
    }
  }

  // 4 - Each frame: both panes posed at its time and drawn, side by side, a divider between.
  std::vector<unsigned char> frame(static_cast<size_t>(options.width) * options.height * 3);
  const double end = std::max(left.tape->time(left.tape->frames() - 1),
                              right.tape->time(right.tape->frames() - 1));
  if (want_video) want_video = write_frames(panes, options, end, *encoder, frame, st, out);

  // 5 - The poster: both flights at their end, with every path and trail.
  for (Pane& p : panes) p.advance_to(end);
  if (want_poster) {
    compose(panes, options, true, frame);
    if (write_png(options.poster, options.width, options.height, frame.data(), &why)) {
      std::fprintf(log, "swarmsim compare: wrote poster %s (%dx%d, two panes)\n",
                   options.poster.c_str(), options.width, options.height);
    } else {
      out.fail("no poster " + options.poster, why);
    }
  }

  // 6 - The video, closed; the renderers are freed here, where their GL contexts are current.
  if (want_video) close_video(*encoder, options, scene_name, st, out);
  return out.ok;
}

}  // namespace swarmsim
