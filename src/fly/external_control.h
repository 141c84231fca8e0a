// Bring your own controller: a flight stepped from outside (the Python module's Sim), one control
// step at a time, with the commands of another controller in place of the tracker's.
//
// fly() (fly/flight.h) calls FlightOptions::external_control at every control step with an
// ExternalControlStep; SteppedFlight runs fly() as a coroutine on a stack of its own (ucontext,
// in the caller's thread: a hand-over is a swapcontext, not a wake-up of another thread) and
// hands each step to its caller: start() returns the first step, advance(command) applies a
// command to the current step (and holds it for `repeat` steps) and returns the next one, until
// the flight ends (every drone settled or crashed, the time limit, or a divergence). The flight
// is fly() itself: the same physics, disturbances, measurements, logs, summary and verdict.
// One SteppedFlight is driven from one thread at a time.
//
// Commands, per drone:
//   kTracker        the built-in cascade tracker's rotor thrusts (the baseline);
//   kRotorThrusts   four rotor thrusts (N), clipped to [thrust_min, thrust_max];
//   kThrustRates    collective thrust (N) and body rates p, q, r (rad/s, body frame): a rate
//                   loop, tau = k_w (w_cmd - w) + w x J w with the tracker's k_w
//                   (fly/tracker.h), and the tracker's mixer give the rotor thrusts.
#pragma once

#include <ucontext.h>

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "fly/external_step.h"
#include "fly/flight.h"
#include "plan/reference.h"
#include "fly/tracker.h"
#include "scene/scene.h"

namespace swarmsim {

enum class CommandKind { kTracker = 0, kRotorThrusts = 1, kThrustRates = 2 };

// Rotor thrusts (N) for a collective thrust f (N) and body rates (rad/s) asked of drone `a`
// in state `body`: the rate loop and the mixer above.
Eigen::Vector4d rates_to_rotors(const Airframe& a, const TrackerGains& gains,
                                const BodyState& body, double f, const Eigen::Vector3d& rates);

class SteppedFlight {
 public:
  // options: as for fly() (external_control, on_frame and frame_interval are SteppedFlight's
  // own). The scene and paths are checked as fly() checks them, by start().
  SteppedFlight(Scene scene, std::vector<Path> paths, FlightOptions options);
  ~SteppedFlight();  // Cancels a flight under way and lets it end.
  SteppedFlight(const SteppedFlight&) = delete;
  SteppedFlight& operator=(const SteppedFlight&) = delete;

  // Starts the flight and waits for its first control step (true), or its end (false). Throws
  // what fly() throws (InputError for input that does not fit). Once only.
  bool start();
  // Applies `kind` with `values` (n x 4 row-major: rotor thrusts, or f and p, q, r; ignored for
  // kTracker) for `repeat` >= 1 control steps, then returns at the next step (true) or the end
  // (false).
  bool advance(CommandKind kind, const std::vector<double>& values, int repeat);

  bool finished() const { return finished_; }
  // The current step (valid after start() or advance() returned true).
  const ExternalControlStep& step() const { return *current_; }
  // The final state (after the end): the truth of every drone; time the simulated time.
  const ExternalControlStep& final_state() const { return final_; }
  // The flight's result (after the end).
  FlightResult& result() { return result_; }
  const std::vector<Airframe>& airframes() const { return airframes_; }
  const std::vector<TrackerGains>& gains() const { return gains_; }
  double gravity() const { return gravity_; }
  double timestep() const { return timestep_; }
  long long steps_taken() const { return steps_; }

 private:
  static void entry(unsigned low, unsigned high);  // The coroutine: runs fly().
  void on_control(ExternalControlStep& x);
  void resume();  // Runs the flight to its next hand-over or its end.

  Scene scene_;
  std::vector<Path> paths_;
  FlightOptions options_;
  ModelPtr model_;
  std::vector<Airframe> airframes_;
  std::vector<TrackerGains> gains_;
  double gravity_ = 0, timestep_ = 0;

  ucontext_t caller_{}, flight_context_{};
  std::unique_ptr<char[]> stack_;
  bool started_ = false;
  bool finished_ = false;
  std::atomic<bool> cancel_{false};
  std::exception_ptr error_;

  // The command held, and for how many more control steps before the next hand-over.
  CommandKind kind_ = CommandKind::kTracker;
  std::vector<double> values_;
  int hold_ = 0;
  long long steps_ = 0;

  const ExternalControlStep* current_ = nullptr;  // The flight's step, held while it waits.
  ExternalControlStep final_;
  FlightResult result_;
};

}  // namespace swarmsim
