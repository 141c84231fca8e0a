#include "fly/flight_loop.h"

#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <utility>

#include "common/number_format.h"
#include "common/numbering.h"
#include "fly/flight_contacts.h"
#include "fly/flight_control.h"
#include "fly/flight_monitor.h"
#include "fly/flight_parts.h"

namespace swarmsim {
namespace {

// MuJoCo's last warning text in this thread while a flight runs (flights run in parallel in
// `validate`: the handler is installed once for the process and writes to the calling thread's
// own text; d->warning, which the flight checks, is per mjData anyway).
thread_local std::string g_warning_text;
void keep_warning(const char* msg) { g_warning_text = msg; }

void capture_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = keep_warning; });
  g_warning_text.clear();
}

}  // namespace

std::string take_warning_text() { return std::exchange(g_warning_text, std::string()); }

namespace {

// The drone of a part whose MuJoCo warning's info (a dof, qpos or actuator index) falls in it,
// or -1.
int drone_of_warning(const PhysicsPart& part, const FlightState& s, int warning, int info) {
  int drone = -1;
  for (int i : part.drones) {
    const Airframe& a = s.drones.airframes[i];
    const int lo = warning == mjWARN_BADQPOS   ? a.qpos
                   : warning == mjWARN_BADCTRL ? a.actuator[0]
                                               : a.qvel;
    const int width = warning == mjWARN_BADQPOS ? 7 : warning == mjWARN_BADCTRL ? 4 : 6;
    if (info >= lo && info < lo + width) drone = i;
  }
  return drone;
}

// Reads physics; writes result.error. A MuJoCo warning or a non-finite drone state: the flight
// stops here (false). t is the simulated time of the step (s): on a bad-qacc warning MuJoCo
// resets mjData, so d->time no longer says it. The warning's text is its part's: the thread that
// stepped the part kept it there.
bool check_state(const FlightInput& in, FlightState& s, double t) {
  static const std::pair<int, const char*> kChecked[] = {
      {mjWARN_BADQACC, "bad qacc"}, {mjWARN_BADQPOS, "bad qpos"}, {mjWARN_BADQVEL, "bad qvel"},
      {mjWARN_BADCTRL, "bad ctrl"}};
  for (const PhysicsPart& part : s.physics.parts)
    for (const auto& [w, what] : kChecked) {
      const mjData* d = part.data.get();
      if (d->warning[w].number == 0) continue;
      const int drone = drone_of_warning(part, s, w, d->warning[w].lastinfo);
      s.result.error = format_doubles("flight stopped at t = %.3f s: MuJoCo warning '", t) + what +
                       "' on drone " + (drone >= 0 ? std::to_string(number_of(drone)) : "?") +
                       (part.warning_text.empty() ? "" : " (" + part.warning_text + ")");
      return false;
    }
  // Each part's step said whether all its qpos are finite; only where one is not is each drone
  // looked at, in order.
  bool finite = true;
  for (const PhysicsPart& part : s.physics.parts) finite &= part.qpos_finite;
  if (finite) return true;
  for (int i = 0; i < in.drones; ++i)
    for (int k = 0; k < 7; ++k)
      if (!std::isfinite(s.physics.data_of(i)->qpos[s.drones.airframes[i].qpos + k])) {
        s.result.error = format_doubles("flight stopped at t = %.3f s: non-finite state of drone ", t) +
                         std::to_string(number_of(i));
        return false;
      }
  return true;
}

// Reads physics, drones, monitor.positions, contacts.frozen; writes result.summary.ended.
// Done when every drone's reference has stopped and the drone rests within tolerance, or has
// crashed (then nothing can change any more).
bool settled(const FlightInput& in, FlightState& s) {
  bool all_home = true;
  for (int i = 0; i < in.drones; ++i) {
    const bool home = s.drones.references[i].state().done &&
                      distance(s.monitor.positions[i], in.scene.drones[i].goal) <=
                          in.settings.goal_tolerance &&
                      norm(drone_velocity(s.physics.data_of(i), s.drones.airframes[i])) < 0.5;
    all_home &= home;
    if (!home && !s.contacts.frozen[i]) return false;
  }
  s.result.summary.ended = all_home ? "settled" : "every drone not at its goal has crashed";
  return true;
}

// Where the loop is: the step count, the next frame's time (s), whether the last step was logged.
struct Stepping {
  bool frames = false;  // Frames are asked for (options.frame_interval and on_frame).
  double next_frame = 0;
  long long step = 0;
  bool logged_last = true;
};

// Reads monitor.contact_possible, options.gate_collisions; writes the physics models' contact
// flag. Collision detection only where a contact can happen: with every hull's bounding sphere
// clear by more than a step's travel, MuJoCo's collision stage would find nothing, and skipping
// it (a third of a step) changes no number.
void gate_collisions(const FlightInput& in, FlightState& s) {
  const bool detect = s.monitor.contact_possible || !in.options.gate_collisions;
  for (PhysicsPart& part : s.physics.parts) {
    int& flags = part.model->opt.disableflags;
    flags = detect ? flags & ~mjDSBL_CONTACT : flags | mjDSBL_CONTACT;
  }
}

// Reads physics; writes disturbance.specific_force. What each drone's accelerometer felt over
// the step: its acceleration less gravity (the free joint's linear dofs are the centre of
// mass's, in the world frame), contacts included.
void sense_specific_forces(const FlightInput& in, FlightState& s) {
  if (s.disturbance.model->sensors_ideal()) return;
  for (int i = 0; i < in.drones; ++i) {
    const double* acc = s.physics.data_of(i)->qacc + s.drones.airframes[i].qvel;
    s.disturbance.specific_force[i] = Eigen::Vector3d(acc[0], acc[1], acc[2] + s.physics.gravity);
  }
}

// Reads drones.pace; writes drones (references, schedules, schedule_shared). Drone i's
// reference runs on the schedule's clock: from its departure, the part of the step ending at
// `time` (s) after it; at its pace, its schedule at pace 1.
void advance_reference(const FlightInput& in, FlightState& s, int i, double time) {
  FlightDrones& dr = s.drones;
  const double moving = std::min(s.physics.dt, time - in.options.departure(i));
  if (!(moving > 0)) return;
  const double pace = dr.pace[i];
  if (!dr.schedules.empty()) {
    // Shared until the pace first differs from 1: the schedule is then the reference as it is
    // now, before this step.
    if (dr.schedule_shared[i] && pace != 1.0) dr.schedules[i] = dr.references[i], dr.schedule_shared[i] = 0;
    if (!dr.schedule_shared[i]) dr.schedules[i].advance(moving);
  }
  dr.references[i].advance(pace * moving);
}

// Control, step and the references' advance, part by part (on the step pool's threads when there
// are any): a part's drones are controlled from its state, it steps, and their references move
// on, while the part's data is still in the cache. The same numbers as control_drones(),
// step_parts() and every reference's advance in turn: each stage of a drone reads and writes
// only its own part's physics and its own state, and the references read only the pace the
// control just set. Reads and writes what those three do.
void step_parts_fused(const FlightInput& in, FlightState& s) {
  std::vector<PhysicsPart>& parts = s.physics.parts;
  const auto step = [&](int begin, int end) {
    for (int p = begin; p < end; ++p) {
      PhysicsPart& part = parts[p];
      for (int i : part.drones) control_drone(in, s, i);
      step_part(part);
      const double time = part.data->time;
      for (int i : part.drones) advance_reference(in, s, i, time);
    }
  };
  const int count = static_cast<int>(parts.size());
  if (s.pool) s.pool->run(count, step, 1);
  else step(0, count);
}

// A frame of the whole swarm now.
void frame(const FlightInput& in, FlightState& s) {
  const auto [m, d] = whole_state(in, s);
  in.options.on_frame(m, d, s.physics.time());
}

// One step of the loop: control, step, check, advance the references, contacts, crashes,
// measure (and merge the parts when drones of two may touch), a frame. False when the flight
// ends here (an error, or every drone settled).
bool step_once(const FlightInput& in, FlightState& s, Stepping& st) {
  const FlightOptions& o = in.options;
  // In parts, part by part; else stage by stage, each shared out by drones (or the external
  // controller's, which sees every drone at once).
  const bool fused = s.physics.parts.size() > 1 && !o.external_control;
  gate_collisions(in, s);
  if (fused) {
    step_parts_fused(in, s);
  } else {
    if (o.external_control) control_drones_external(in, s);
    else control_drones(in, s);
    step_parts(s);
  }
  ++st.step;
  const double time = s.physics.time();
  for (int i = 0; i < in.drones; ++i)
    if (s.contacts.frozen[i]) hold_frozen(s, i);
  sense_specific_forces(in, s);
  if (o.on_progress && st.step % 2000 == 0) o.on_progress(time, s.clock.max_time);
  if (!check_state(in, s, st.step * s.physics.dt)) return false;
  if (!fused)
    for_drone_parts(s, in.drones, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) advance_reference(in, s, i, time);
    });
  record_contacts(s);
  update_crashes(in, s);
  st.logged_last = st.step % s.clock.log_every == 0;
  measure(in, s, true, st.logged_last);
  merge_parts_if_near(in, s);
  if (st.frames && time >= st.next_frame - 1e-9) {
    frame(in, s);
    st.next_frame += o.frame_interval;
  }
  return !settled(in, s);
}

}  // namespace

// Reads everything the set-up wrote; writes physics, drones, disturbance, monitor, contacts,
// clock, result.
void run_flight_loop(const FlightInput& in, FlightState& s) {
  const FlightOptions& o = in.options;
  // The state at t = 0: its measurement, its row and its frame.
  Stepping st;
  st.frames = o.frame_interval > 0 && static_cast<bool>(o.on_frame);
  capture_warnings();
  for (PhysicsPart& part : s.physics.parts) mj_forward(part.model.get(), part.data.get());
  measure(in, s, true, true);
  merge_parts_if_near(in, s);
  if (st.frames) frame(in, s);
  st.next_frame = o.frame_interval;
  // The steps, to the time limit unless the flight ends or is cancelled first.
  const auto wall_start = std::chrono::steady_clock::now();
  while (st.step < s.clock.max_steps) {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed)) {
      s.result.error = format_doubles("flight cancelled at t = %.3f s", s.physics.time());
      break;
    }
    if (!step_once(in, s, st)) break;
  }
  const auto wall_end = std::chrono::steady_clock::now();
  // The final state is a row; why the flight ended; the last frame.
  if (!st.logged_last && s.result.error.empty()) measure(in, s, false, true);
  s.clock.stopped = !s.result.error.empty();
  if (s.clock.stopped) s.result.summary.ended = "stopped (error)";
  else if (s.result.summary.ended.empty()) s.result.summary.ended = "time limit";
  if (st.frames && !s.clock.stopped) frame(in, s);
  s.clock.steps = st.step;
  s.clock.wall_seconds = std::chrono::duration<double>(wall_end - wall_start).count();
}

}  // namespace swarmsim
