// The tracker's reference: a point moving along the planned polyline, never farther from it than
// a stated offset, never faster or harder than the airframe's stated limits.
//
// Corner law (docs/flight.md): a turn of angle theta at a vertex is
// - straight through when theta < 1e-6 rad;
// - a circular arc tangent to both legs (a fillet) when theta <= 120 degrees, of radius
//     r = min(v_cruise^2 / a_max, e / (1 - cos(theta/2)), (half the shorter leg) / tan(theta/2)),
//   so it departs from the polyline by r (1 - cos(theta/2)) <= e, and is flown at
//   sqrt(a_max r) at most (centripetal acceleration <= a_max);
// - a stop on the vertex when sharper (reversals included): the reference brakes to rest on the
//   vertex and sets off along the next leg, so it never leaves the polyline there.
// Speed along each piece is at most the cruise speed, and its vertical part at most the climb or
// descent rate; it changes by at most a_max (tangential), starts at rest and ends at rest on the
// last waypoint. Every value is finite for every polyline of finite points.
//
// That law is C1: its acceleration jumps where an arc or a braking begins. With a smoothing
// window T > 0 the reference is the moving average of its last N = T / step samples (position,
// velocity and acceleration alike), which makes the acceleration continuous (it changes by at
// most 2 a_max / N a step: jerk <= 2 a_max / T) and keeps every bound above, for an average of
// vectors within a bound is within it. It lags the C1 law by T / 2 and departs from it by at
// most a_max T^2 / 8 (docs/flight.md derives it); the fillets keep within max_offset less that,
// and T is shortened where that would exceed half of max_offset.
#pragma once

#include <vector>

#include "common/vec3.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim {

struct ReferenceLimits {
  double cruise_speed = 15;     // (m/s) > 0
  double max_accel = 4;         // Tangential and centripetal, each (m/s^2) > 0.
  double max_climb_rate = 10;   // Upward part of the velocity (m/s) > 0.
  double max_descent_rate = 6;  // Downward part of the velocity (m/s) > 0.
  double max_offset = 2.5;      // Largest distance from the polyline (m) > 0.
  double smoothing = 0;         // Moving-average window T (s) >= 0; 0 = the C1 law alone.
  double step = 0.005;          // Interval between advance() calls the window counts (s) > 0.
};

// Largest distance of the smoothed reference from the C1 law for a window of T s (m):
// a_max T^2 / 8, whatever the spacing of the samples in it.
inline double smoothing_offset(double max_accel, double window) {
  return max_accel * window * window / 8;
}

// The reference limits of a scene's flight: its speeds and acceleration, half the corridor, its
// smoothing window and its physics step.
ReferenceLimits reference_limits(const FlightSettings& settings);

// Turns sharper than this (rad) stop on the vertex instead of taking an arc.
constexpr double kStopTurn = 2.0943951023931957;  // 120 degrees

struct ReferenceState {
  Vec3 position;      // (m)
  Vec3 velocity;      // (m/s)
  Vec3 acceleration;  // Tangential plus centripetal (m/s^2).
  bool done = false;  // At rest on the last waypoint.
};

class Reference {
 public:
  // waypoints: the polyline (>= 1 finite point; points closer than 1 um to the previous one are
  // dropped). A single point is a reference holding still there.
  Reference(const Path& waypoints, const ReferenceLimits& limits);

  // Moves the reference on by dt (s; dt <= 0 holds it where it is) and returns its new state.
  // The smoothing window counts calls that move it: one a physics step (ReferenceLimits::step).
  const ReferenceState& advance(double dt);
  // advance(dt) `count` times, the same numbers, faster along straight cruise; stops after the
  // step that brings it to rest (done), and returns how many steps it took (count when it was
  // already done or dt <= 0: every step then holds it).
  int advance_steps(double dt, int count);
  const ReferenceState& state() const { return state_; }

  double length() const { return total_; }  // Length of the smoothed path (m).
  // Time the reference takes from start to rest at the end, stepping by dt (s).
  double duration(double dt) const;
  // Largest distance of the fillets from the polyline (m): their r (1 - cos(θ/2)).
  double max_corner_offset() const { return max_offset_; }
  // The moving-average window in use (s; 0 = none) and the bound on the reference's distance from
  // the polyline it keeps: the fillets' offset plus smoothing_offset() of the window (m).
  double smoothing_window() const { return window_ > 1 ? window_ * limits_.step : 0.0; }
  double offset_bound() const {
    return max_offset_ + smoothing_offset(limits_.max_accel, smoothing_window());
  }
  int stops() const { return stops_; }  // Vertices where the reference comes to rest.
  const ReferenceLimits& limits() const { return limits_; }

 private:
  struct Piece {
    bool arc = false;
    double length = 0;      // (m)
    double v_max = 0;       // Speed limit on the piece (m/s).
    double v_end = 0;       // Highest speed at its end that still allows stopping later (m/s).
    bool stop = false;      // The reference comes to rest at its end (a sharp vertex).
    Vec3 a, u;              // Line: start and unit direction.
    Vec3 center, n, t;      // Arc: centre, unit vector centre -> start is -n, start tangent t.
    double radius = 0;      // Arc radius (m).
  };
  // The constructor's backward pass: each piece's v_end.
  void set_end_speeds();
  // What must be left of line q ahead of a step of dt (s) at its limit for that limit alone to
  // bind (m): braking from it to its end speed at a, and four steps' margin (next_speed()'s
  // cruise fast path, and cruise()).
  static double cruise_need(const Piece& q, double a, double dt);
  // The speed at the end of the coming step of dt (s) from speed_, before advance() clamps it at
  // 0 (m/s).
  double next_speed(double dt) const;
  // Position, unit tangent and curvature vector (1/m) at offset sigma into piece k.
  void geometry(std::size_t k, double sigma, Vec3& p, Vec3& tangent, Vec3& curvature) const;
  // The C1 law's step: base_ moved on by dt > 0.
  void advance_law(double dt);
  // Up to `count` such steps, and the window's, while they are plain cruise along a leg, far from
  // its end; returns how many (0: nothing is changed).
  int cruise(double dt, int count);
  struct Sample {
    Vec3 position, velocity, acceleration;  // Position from the first waypoint (m).
  };
  // The moving average: a sample into the window; state_ out of it.
  void push(const Sample& in);
  // A position alone into the window (a cruise the window holds whole: cruise()), then the next
  // push's slot into the cache, its velocity and acceleration too when `motion`.
  void push_position(const Vec3& in, bool motion);
  void average();

  ReferenceLimits limits_;
  std::vector<Piece> pieces_;
  std::vector<double> start_;  // Arc length at the start of each piece (m).
  double total_ = 0, max_offset_ = 0;
  int stops_ = 0;
  std::size_t piece_ = 0;   // Current piece.
  double sigma_ = 0;        // Offset into it (m).
  double speed_ = 0;        // (m/s)
  ReferenceState base_;     // The C1 law.
  ReferenceState state_;    // What advance() returns: base_, or its moving average.
  // The window: N samples (window_ > 1 when smoothing) in a ring, the oldest at head_, their
  // sums, and how many were pushed since the C1 law came to rest. The ring is kept in two arrays:
  // a cruise the window holds whole pushes positions only (cruise()), a third of the memory.
  struct Motion {
    Vec3 velocity, acceleration;
  };
  int window_ = 1;
  std::vector<Vec3> ring_position_;
  std::vector<Motion> ring_motion_;
  std::size_t head_ = 0;
  Sample sum_;
  int at_rest_ = 0;
  Vec3 origin_;
  // cruise(): how many of the latest samples hold exactly (bit for bit) its velocity and
  // acceleration, cruise_v_ and cruise_a_. Once all window_ do, (in - out) of those two is 0 and
  // leaves their sums as they are, so only positions are pushed.
  int cruise_fill_ = 0;
  Vec3 cruise_v_, cruise_a_;
};

}  // namespace swarmsim
