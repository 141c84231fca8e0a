#include "record/recorder.h"

#include <chrono>
#include <cmath>

#include "common/number_format.h"
#include "common/stopwatch.h"

namespace swarmsim {
namespace {

// Trail points are kept every 0.2 % of the flying space's width (32 m at 16 km).
double trail_spacing(const FlyingSpace& space) {
  return std::max(1e-3, 0.002 * std::max(space.upper.x - space.lower.x,
                                         space.upper.y - space.lower.y));
}

}  // namespace

constexpr int kSpareStates = 3;  // Frames the flight may run ahead of the render thread.

Recorder::Recorder(const RecordOptions& options, const FlyingSpace& space, std::string scene_name,
                   std::FILE* log)
    : options_(options), space_(space), scene_name_(std::move(scene_name)), log_(log),
      want_video_(!options.video.empty()), want_poster_(!options.poster.empty()),
      trails_(trail_spacing(space)) {
  // 1 - Off-screen rendering needs OSMesa; both outputs need ffmpeg.
  std::string why;
  if (options_.any() && !OffscreenContext::available(&why)) fail_all(why);
  if (options_.any() && !on_path("ffmpeg"))
    fail_all("ffmpeg not found on PATH; install it with: apt-get install ffmpeg");
  // 2 - The video encoder, started now so a missing ffmpeg is told before the flight.
  if (want_video_) {
    VideoFormat format;
    format.width = options_.width;
    format.height = options_.height;
    format.fps = options_.fps;
    encoder_ = VideoEncoder::open(options_.video, format, &why);
    if (!encoder_) fail_video(why);
  }
  active_ = want_video_ || want_poster_;
}

Recorder::~Recorder() {
  finish();
  for (mjData* d : states_) mj_deleteData(d);
  if (model_) mj_deleteModel(model_);
}

void Recorder::on_frame(const mjModel* m, const mjData* d, double sim_time) {
  if (!active_) return;
  // 1 - At the first frame: the model copy, spare states and the render thread.
  if (!model_) {
    model_ = mj_copyModel(nullptr, m);
    for (int k = 0; k < kSpareStates; ++k) states_.push_back(mj_makeData(model_));
    spare_ = states_;
    worker_ = std::thread(&Recorder::work, this);
  }
  // 2 - A spare state (waiting if the render thread is behind), the copy, the hand-over.
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !spare_.empty(); });
  mjData* state = spare_.back();
  spare_.pop_back();
  lock.unlock();
  stats_.flight_wait_seconds += seconds_since(t0);
  mj_copyData(state, model_, d);
  lock.lock();
  queue_.push_back({state, sim_time});
  changed_.notify_all();
}

void Recorder::work() {
  // 1 - The renderer, in this thread: its GL context is current here.
  std::string why;
  renderer_ = Renderer::create(model_, space_, options_.width, options_.height, &why);
  if (!renderer_) fail_all(why);
  // 2 - Every frame in order, until the flight has ended and the queue is empty.
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || ending_; });
    if (queue_.empty()) break;
    const Frame frame = queue_.front();
    queue_.pop_front();
    lock.unlock();
    if (renderer_ && (want_video_ || want_poster_)) draw(frame);
    lock.lock();
    spare_.push_back(frame.state);
    changed_.notify_all();
  }
  // 3 - The poster and the end of the video; the renderer is freed here, where its GL context is
  // current.
  end_of_flight();
  renderer_.reset();
}

void Recorder::draw(const Frame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1 - The state and the trails.
  renderer_->capture(frame.state);
  trails_.record(renderer_->drone_positions());
  last_time_ = frame.time;
  if (!want_video_) {
    stats_.render_seconds += seconds_since(t0);
    return;
  }
  // 2 - The video frame.
  const auto& rgb =
      renderer_->render(trails_, options_.camera, frame_text(frame.time, options_.camera, false));
  const auto t1 = std::chrono::steady_clock::now();
  stats_.render_seconds += std::chrono::duration<double>(t1 - t0).count();
  if (!encoder_->add_frame(rgb.data())) {
    std::string why;
    encoder_->close(&why);
    fail_video("ffmpeg stopped at frame " + std::to_string(encoder_->frames() + 1) + ": " + why);
    return;
  }
  ++stats_.frames;
  stats_.encode_seconds += seconds_since(t1);
}

bool Recorder::finish() {
  if (finished_) return ok_;
  finished_ = true;
  // 1 - Tell the render thread the flight has ended, and wait for it.
  if (worker_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ending_ = true;
    }
    changed_.notify_all();
    worker_.join();
  } else {
    end_of_flight();  // No frame ever came.
  }
  active_ = false;
  return ok_;
}

void Recorder::fail_video(const std::string& why) {
  if (!want_video_) return;
  want_video_ = false;
  ok_ = false;
  std::fprintf(log_, "swarmsim fly: no video %s: %s (the flight goes on)\n",
               options_.video.c_str(), why.c_str());
  encoder_.reset();
}

void Recorder::fail_all(const std::string& why) {
  if (want_video_ && want_poster_) {  // One cause, one line.
    std::fprintf(log_, "swarmsim fly: no video %s and no poster %s: %s (the flight goes on)\n",
                 options_.video.c_str(), options_.poster.c_str(), why.c_str());
    want_video_ = want_poster_ = false;
    ok_ = false;
    encoder_.reset();
  }
  fail_video(why);
  fail_poster(why);
}

void Recorder::fail_poster(const std::string& why) {
  if (!want_poster_) return;
  want_poster_ = false;
  ok_ = false;
  std::fprintf(log_, "swarmsim fly: no poster %s: %s (the flight goes on)\n",
               options_.poster.c_str(), why.c_str());
}

FrameText Recorder::frame_text(double sim_time, CameraChoice camera, bool poster) const {
  FrameText t;
  const double speedup = options_.timelapse;
  t.labels = "simulated time\n";
  t.values = fixed(sim_time, 1) + " s" + (poster ? " (end of flight)\n" : "\n");
  if (!poster) {
    t.labels += "time-lapse\n";
    t.values += significant(speedup, 6) + "x (" + significant(speedup, 6) + " s simulated per video second)\n";
  }
  if (!space_.departures.empty() && !poster) {
    int waiting = 0;
    for (std::size_t i = 0; i < space_.departures.size(); ++i) waiting += space_.waiting(i, sim_time);
    t.labels += "waiting to depart\n";
    t.values += std::to_string(waiting) + " of " + std::to_string(space_.departures.size()) +
                " drones (pale, on white pads)\n";
  }
  t.labels += "camera";
  t.values += camera.kind == CameraKind::kOverview ? "overview"
                                                   : "chase drone " + std::to_string(camera.drone + 1);
  t.right_labels = "scene\nflying space";
  const Vec3 size = space_.upper - space_.lower;
  t.right_values = scene_name_ + ", " + std::to_string(space_.plans.size()) + (space_.plans.size() == 1 ? " drone\n" : " drones\n") +
                   fixed(size.x / 1000, 1) + " x " + fixed(size.y / 1000, 1) + " x " +
                   fixed(size.z / 1000, 1) + " km";
  return t;
}

void Recorder::end_of_flight() {
  // 1 - The poster: the last state seen, from the overview, with every path and trail.
  if (want_poster_) {
    if (!renderer_) {
      fail_poster("the flight produced no frame to draw");
    } else {
      const CameraChoice overview;
      const auto& rgb = renderer_->render(trails_, overview, frame_text(last_time_, overview, true));
      std::string why;
      if (write_png(options_.poster, options_.width, options_.height, rgb.data(), &why)) {
        std::fprintf(log_, "swarmsim fly: wrote poster %s (%dx%d, t = %.1f s)\n",
                     options_.poster.c_str(), options_.width, options_.height, last_time_);
      } else {
        fail_poster(why);
      }
    }
  }

  // 2 - The video.
  if (want_video_ && encoder_) {
    std::string why;
    const auto t0 = std::chrono::steady_clock::now();
    if (encoder_->close(&why)) {
      stats_.encode_seconds += seconds_since(t0);
      const int n = stats_.frames;
      std::fprintf(log_,
                   "swarmsim fly: wrote video %s: %d frames, %dx%d at %d fps (%.1f s of video, "
                   "%g s simulated per video second); render thread: drawing %.1f s "
                   "(%.0f ms a frame), waiting for ffmpeg %.1f s; the flight waited %.1f s\n",
                   options_.video.c_str(), n, options_.width, options_.height, options_.fps,
                   static_cast<double>(n) / options_.fps, options_.timelapse,
                   stats_.render_seconds, n ? 1000 * stats_.render_seconds / n : 0.0,
                   stats_.encode_seconds, stats_.flight_wait_seconds);
    } else {
      fail_video(why);
    }
    want_video_ = false;
  }
  if (renderer_) stats_.render = renderer_->times();
}

}  // namespace swarmsim
