// Two flights of one scene side by side: one video and one poster, each frame split into two
// panes (the first flight left, the second right), each pane labelled with its planner and its
// verdict.
//
// The flights are flown first and taped (FlightTape: the model and the joint positions at every
// tape interval), which costs the flights almost nothing; the verdicts are then known and shown
// from the first frame. Rendering follows, pane by pane into one frame: each pane has its own
// Renderer (its own off-screen context of the pane's size), so a frame costs about what one
// full-size frame of `fly --video` costs.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>
#include <vector>

#include "model/mjcf.h"
#include "record/record_options.h"
#include "record/renderer.h"

namespace swarmsim {

// The state of a flight at every tape interval, for rendering afterwards.
class FlightTape {
 public:
  // FlightOptions::on_frame: copies the model at the first call, the joint positions at every
  // call. Called from the flight's thread only.
  void on_frame(const mjModel* m, const mjData* d, double sim_time);

  const mjModel* model() const { return model_.get(); }
  int frames() const { return static_cast<int>(times_.size()); }
  double time(int frame) const { return times_[frame]; }  // Simulated time (s).
  const mjtNum* qpos(int frame) const { return qpos_.data() + static_cast<size_t>(frame) * nq_; }
  // Position of drone index i at a taped frame (m): its free joint's translation.
  Vec3 drone_position(int frame, int drone) const;
  int drones() const { return static_cast<int>(drone_qpos_.size()); }

 private:
  ModelPtr model_;
  int nq_ = 0;
  std::vector<int> drone_qpos_;  // qpos address of each drone's free joint.
  std::vector<double> times_;
  std::vector<mjtNum> qpos_;     // frames() rows of nq_.
};

// One pane: a taped flight and what it is labelled with.
struct ComparedFlight {
  const FlightTape* tape = nullptr;
  FlyingSpace space;                       // Bounds and the planned paths flown.
  std::string heading;                     // The planner ("iSCA (the paper's)").
  std::vector<std::string> verdict_lines;  // "PASS: ..." or "FAIL: ..." and the reasons' gist.
  bool pass = false;                       // Banner in green, else red.
};

struct SideBySideStats {
  int frames = 0;             // Frames in the video.
  double render_seconds = 0;  // Drawing both panes and composing (s).
  double encode_seconds = 0;  // Writing frames into ffmpeg's pipe and closing it (s).
};

// Renders the two flights into options.video (frames every options.frame_interval() simulated
// seconds from 0 to the end of the longer flight, and its final state; a pane whose flight has
// ended holds its last state) and options.poster (the last state of both, overview). Frame size
// options.width x options.height, each pane half as wide (options.width a multiple of 4). The
// camera is the overview. Problems are told on `log`, one line each, and cost only the output
// concerned; true when every requested output was written.
bool record_side_by_side(const ComparedFlight& left, const ComparedFlight& right,
                         const RecordOptions& options, const std::string& scene_name,
                         std::FILE* log, SideBySideStats* stats = nullptr);

// The pane a column of a side-by-side frame belongs to: 0 left, 1 right, -1 the divider between.
int pane_of_column(int column, int width);

}  // namespace swarmsim
