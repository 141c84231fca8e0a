#include "plan/reference.h"

#include <algorithm>
#include <cstring>
#include <cmath>

namespace swarmsim {
namespace {

constexpr double kSamePoint = 1e-6;  // Points closer than this are one point (m).
constexpr double kStraight = 1e-6;   // Turns below this are flown straight through (rad).
constexpr double kAtVertex = 1e-4;   // A braking reference this near its stop is on it (m).

// Highest speed along unit direction u that keeps the vertical rates (m/s).
double rate_limited(double uz_max, double uz_min, const ReferenceLimits& l) {
  double v = l.cruise_speed;
  if (uz_max > 0) v = std::min(v, l.max_climb_rate / uz_max);
  if (uz_min < 0) v = std::min(v, l.max_descent_rate / -uz_min);
  return v;
}

// Largest and smallest z of the arc's tangent cos(phi) t + sin(phi) n, phi in [0, theta]:
// A cos(phi - phi0), at the ends or at its stationary points phi0 and phi0 + pi.
void tangent_z_range(const Vec3& t, const Vec3& n, double theta, double& zmax, double& zmin) {
  zmax = std::max(t.z, std::cos(theta) * t.z + std::sin(theta) * n.z);
  zmin = std::min(t.z, std::cos(theta) * t.z + std::sin(theta) * n.z);
  const double amplitude = std::hypot(t.z, n.z), phi0 = std::atan2(n.z, t.z);
  for (double phi : {phi0, phi0 + M_PI, phi0 - M_PI, phi0 + 2 * M_PI}) {
    if (phi < 0 || phi > theta) continue;
    const double z = std::cos(phi - phi0) * amplitude;
    zmax = std::max(zmax, z);
    zmin = std::min(zmin, z);
  }
}

// On an arc of radius r at speed v, what a_max leaves for the tangential part beside the
// centripetal v^2 / r (m/s^2), so that the two together keep within a_max.
double tangential_room(double a_max, double v, double r) {
  const double a_n = v * v / r;
  return std::sqrt(std::max(0.0, a_max * a_max - a_n * a_n));
}

}  // namespace

ReferenceLimits reference_limits(const FlightSettings& s) {
  ReferenceLimits l;
  l.cruise_speed = s.cruise_speed;
  l.max_accel = s.max_accel;
  l.max_climb_rate = s.max_climb_rate;
  l.max_descent_rate = s.max_descent_rate;
  l.max_offset = 0.5 * s.corridor;
  l.smoothing = s.reference_smoothing;
  l.step = s.timestep;
  return l;
}

Reference::Reference(const Path& waypoints, const ReferenceLimits& limits) : limits_(limits) {
  // 1 - The polyline without repeated points.
  Path p;
  for (const Vec3& w : waypoints)
    if (p.empty() || distance(p.back(), w) > kSamePoint) p.push_back(w);
  origin_ = base_.position = p.empty() ? Vec3{} : p.front();
  state_ = base_;
  if (p.size() < 2) {
    state_.done = base_.done = true;
    return;
  }
  const std::size_t n = p.size();
  const double a_max = limits_.max_accel;
  // 0 - The smoothing window: at most what keeps its offset within half of max_offset, a whole
  // number of steps; the fillets get what is left of max_offset.
  if (limits_.smoothing > 0 && limits_.step > 0) {
    const double t = std::min(limits_.smoothing, std::sqrt(4 * limits_.max_offset / a_max));
    window_ = std::max(1, static_cast<int>(std::floor(t / limits_.step + 1e-9)));
  }
  if (window_ > 1) ring_position_.assign(window_, Vec3{}), ring_motion_.assign(window_, Motion{});
  const double e = limits_.max_offset - smoothing_offset(a_max, smoothing_window());
  std::vector<Vec3> dir(n - 1);  // Unit direction of each leg.
  std::vector<double> len(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    len[j] = distance(p[j], p[j + 1]);
    dir[j] = (1.0 / len[j]) * (p[j + 1] - p[j]);
  }

  // 2 - Each inner vertex: straight through, an arc, or a stop. Tangent length t = r tan(θ/2),
  // at most half of either leg, so neighbouring arcs never overlap.
  std::vector<Vec3> enter(n), leave(n);  // Where the path leaves the straight legs at vertex j.
  std::vector<Piece> arcs(n);
  std::vector<bool> stop(n, false);
  enter[0] = leave[0] = p[0];
  enter[n - 1] = leave[n - 1] = p[n - 1];
  const double r_cruise = limits_.cruise_speed * limits_.cruise_speed / a_max;  // (m)
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const Vec3 u1 = dir[j - 1], u2 = dir[j];
    const double c = std::clamp(dot(u1, u2), -1.0, 1.0), theta = std::acos(c);
    enter[j] = leave[j] = p[j];
    if (theta < kStraight) continue;
    if (theta > kStopTurn) {
      stop[j] = true;
      ++stops_;
      continue;
    }
    const double half_leg = 0.5 * std::min(len[j - 1], len[j]);
    const double tan_half = std::tan(0.5 * theta), sag = 1 - std::cos(0.5 * theta);
    const double r = std::min({r_cruise, e / sag, half_leg / tan_half});
    const double t = r * tan_half;
    Piece& a = arcs[j];
    a.arc = true;
    a.radius = r;
    a.length = r * theta;
    a.t = u1;
    // In the plane of the legs, towards the inside of the turn; |u2 - c u1| = sin θ >= 1e-6.
    const Vec3 inward = u2 - c * u1;
    a.n = (1.0 / norm(inward)) * inward;
    double zmax, zmin;
    tangent_z_range(a.t, a.n, theta, zmax, zmin);
    a.v_max = std::min(std::sqrt(a_max * r), rate_limited(zmax, zmin, limits_));
    enter[j] = p[j] - t * u1;
    leave[j] = p[j] + t * u2;
    a.center = enter[j] + r * a.n;
    max_offset_ = std::max(max_offset_, r * sag);
  }

  // 3 - Pieces in order: leg, arc, leg, ..., leg. A leg's direction is its polyline leg's, even
  // when the arcs leave nothing of it.
  for (std::size_t j = 0; j + 1 < n; ++j) {
    Piece line;
    line.a = leave[j];
    line.length = std::max(0.0, dot(enter[j + 1] - leave[j], dir[j]));
    line.u = dir[j];
    line.v_max = rate_limited(dir[j].z, dir[j].z, limits_);
    line.stop = stop[j + 1] || j + 2 == n;
    if (line.length > 0 || line.stop) pieces_.push_back(line);
    if (arcs[j + 1].arc && arcs[j + 1].length > 0) pieces_.push_back(arcs[j + 1]);
  }
  for (const Piece& q : pieces_) start_.push_back(total_), total_ += q.length;

  // 4 - Backward pass: the end speed of each piece.
  set_end_speeds();
}

void Reference::set_end_speeds() {
  // The end speed of each piece lets every later piece keep its limit and stop where it must.
  // An arc is never braked on: at its speed limit its centripetal acceleration alone is a_max,
  // so braking there would ask for more than a_max in all. Its limit becomes its end speed, and
  // the braking is done on the legs before it.
  const double a_max = limits_.max_accel;
  double v_next = 0;  // Speed allowed at the start of the following piece (m/s).
  for (std::size_t k = pieces_.size(); k-- > 0;) {
    Piece& q = pieces_[k];
    q.v_end = q.stop ? 0.0 : std::min(q.v_max, v_next);
    if (q.arc) q.v_max = q.v_end;
    v_next = std::min(q.v_max, std::sqrt(q.v_end * q.v_end + 2 * a_max * q.length));
  }
}

void Reference::geometry(std::size_t k, double sigma, Vec3& p, Vec3& tangent,
                         Vec3& curvature) const {
  const Piece& q = pieces_[k];
  if (!q.arc) {
    p = q.a + sigma * q.u;
    tangent = q.u;
    curvature = {};
    return;
  }
  // Arc: p(phi) = c + r (-n cos phi + t sin phi), phi = sigma / r.
  const double phi = sigma / q.radius, c = std::cos(phi), s = std::sin(phi);
  const Vec3 radial = (-c) * q.n + s * q.t;  // Unit, centre -> point.
  p = q.center + q.radius * radial;
  tangent = s * q.n + c * q.t;
  curvature = (-1.0 / q.radius) * radial;
}

double Reference::cruise_need(const Piece& q, double a, double dt) {
  return (q.v_max * q.v_max - q.v_end * q.v_end) / (2 * a) + 4 * (q.v_max + a * dt) * dt;
}

double Reference::next_speed(double dt) const {
  const double v_old = speed_, a = limits_.max_accel;
  // Cruising on a leg, far from its end: nothing but the leg's limit binds (the step stays on the
  // leg, and braking to its end speed, which the backward pass made enough for every later piece,
  // needs less than what is left). The general answer below is then exactly v_max.
  {
    const Piece& q = pieces_[piece_];
    const double rest = q.length - sigma_;
    if (!q.arc && v_old == q.v_max && rest > cruise_need(q, a, dt)) return q.v_max;
  }
  const double s0 = start_[piece_] + sigma_;  // Arc length from the start (m).
  // Up by at most a_max dt; at most the limit of every piece the step reaches and the
  // end speed of every piece end it passes; and no faster than lets it brake at a_max to the end
  // speed of every piece end ahead: v^2 = v_end^2 + 2 a (rest - (v_old + v) dt / 2), the
  // distance of this step included (advance()'s trapezoid), so braking follows the curve exactly.
  // Which pieces the step reaches depends on v: the answer is the largest v within cap(v).
  const double v_top = v_old + a * dt;
  const double horizon = v_top * v_top / (2 * a) + 2 * v_top * dt;  // Nothing binds beyond (m).
  // reach counts the piece starts and ends the step gets to: cap is smooth while it holds.
  auto cap = [&](double v, int& reach) {
    const double s1 = s0 + 0.5 * (v_old + v) * dt;
    double c_min = v_top;
    reach = 0;
    for (std::size_t k = piece_; k < pieces_.size(); ++k) {
      const Piece& q = pieces_[k];
      const double end = start_[k] + q.length, rest = end - s0;
      if (k == piece_ || start_[k] <= s1) {
        c_min = std::min(c_min, q.v_max), ++reach;
        // On an arc the speed-up shares a_max with the centripetal acceleration, which is at
        // most v_u^2 / r for any speed the step can end at (v_u): |a| <= a_max.
        if (q.arc)
          c_min = std::min(c_min, v_old + dt * tangential_room(a, std::min(v_top, q.v_max), q.radius));
      }
      if (rest > horizon) break;
      if (end >= s1 || q.stop) {
        const double c = q.v_end * q.v_end + 2 * a * std::max(0.0, rest) - a * dt * v_old;
        c_min = std::min(c_min, c > 0 ? 0.5 * (-a * dt + std::sqrt(a * a * dt * dt + 4 * c)) : 0.0);
      } else {
        c_min = std::min(c_min, q.v_end);  // Passed within this step.
        ++reach;
      }
      if (q.stop) break;  // A stop is never passed.
    }
    return c_min;
  };
  int reach_top, reach;
  double v = v_top;
  const double c_top = cap(v_top, reach_top);
  if (c_top < v_top) {
    v = c_top;  // The binding limit at the top speed: the answer unless the step now reaches
                // fewer pieces (then a larger speed may be consistent).
    const bool consistent = cap(v, reach) >= v;
    if (!consistent || reach != reach_top) {
      double lo = consistent ? v : 0, hi = v_top;  // Bisect for the largest consistent speed.
      for (int k = 0; k < 60 && hi - lo > 1e-12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (cap(mid, reach) >= mid ? lo : hi) = mid;
      }
      v = lo;
    }
  }
  return v;
}

[[gnu::always_inline]] inline void Reference::push(const Sample& in) {
  // The newest sample replaces the oldest in the ring and in the sums.
  Motion& out = ring_motion_[head_];
  sum_.velocity = sum_.velocity + (in.velocity - out.velocity);
  sum_.acceleration = sum_.acceleration + (in.acceleration - out.acceleration);
  out = {in.velocity, in.acceleration};
  push_position(in.position, true);
}

[[gnu::always_inline]] inline void Reference::push_position(const Vec3& in, bool motion) {
  // Positions are kept from the first waypoint, so the sums stay small beside the coordinates.
  Vec3& out = ring_position_[head_];
  sum_.position = sum_.position + (in - out);
  out = in;
  if (++head_ == ring_position_.size()) head_ = 0;
  // The slot the next push overwrites was last touched a window ago: in a swarm's flight, with
  // a reference (and a schedule) a drone, it has long left the cache by then. Fetching it now
  // hides that miss behind the rest of the step (a hint only: no number changes).
  const char* position = reinterpret_cast<const char*>(&ring_position_[head_]);
  __builtin_prefetch(position, 1);
  __builtin_prefetch(position + sizeof(Vec3) - 1, 1);
  if (!motion) return;
  const char* m = reinterpret_cast<const char*>(&ring_motion_[head_]);
  __builtin_prefetch(m, 1);
  __builtin_prefetch(m + sizeof(Motion) - 1, 1);
}

void Reference::average() {
  // Done once the window holds nothing but the C1 law at rest on the last waypoint: then it is
  // exactly there.
  if (base_.done && ++at_rest_ >= window_) {
    state_ = base_;
    return;
  }
  const double w = 1.0 / window_;
  state_.position = origin_ + w * sum_.position;
  state_.velocity = w * sum_.velocity;
  state_.acceleration = w * sum_.acceleration;
}

int Reference::cruise(double dt, int count) {
  // advance_law()'s steps, and the window's, while next_speed() takes its cruise fast path and
  // no step leaves the leg or ends on its stop: the same expressions, so the same numbers, with
  // what does not change from step to step computed once, and state_ only after the last step
  // (nothing reads it in between).
  const double v_old = speed_, a = limits_.max_accel;
  const Piece& q = pieces_[piece_];
  if (q.arc || v_old != q.v_max) return 0;
  const double need = cruise_need(q, a, dt);
  const double v = std::max(0.0, q.v_max);  // advance_law()'s speed_ after the step
  const double ds = 0.5 * (v_old + v) * dt;
  const bool may_stop = q.stop && v_old <= a * dt;
  const Vec3 curvature{};
  const Vec3 velocity = v * q.u;
  const double a_t = (v - v_old) / dt;
  const Vec3 acceleration = a_t * q.u + (v * v) * curvature;
  Vec3 position;
  const auto same_bits = [](const Vec3& x, const Vec3& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  // Single steps (the flight's advance()) and runs alike keep count of the samples of this
  // cruise in the window.
  const bool smoothed = window_ > 1;
  int fill = 0;
  if (smoothed && same_bits(velocity, cruise_v_) && same_bits(acceleration, cruise_a_)) fill = cruise_fill_;
  bool zeroed = false;
  int k = 0;
  for (; k < count; ++k) {
    if (!(q.length - sigma_ > need)) break;
    const double sigma = sigma_ + ds;
    if (sigma >= q.length || (may_stop && q.length - sigma < kAtVertex)) break;
    sigma_ = sigma;
    position = q.a + sigma * q.u;
    const Vec3 in = position - origin_;
    if (!smoothed) continue;  // No window: state_ is base_, set after the steps.
    if (fill < window_) {
      push({in, velocity, acceleration});
      ++fill;
      continue;
    }
    // The window holds this cruise's velocity and acceleration only: what each push would add
    // to their sums is +0, and only the first changes them (a -0 into +0).
    if (!zeroed) {
      sum_.velocity = sum_.velocity + Vec3{};
      sum_.acceleration = sum_.acceleration + Vec3{};
      zeroed = true;
    }
    push_position(in, false);
  }
  if (k == 0) return 0;
  cruise_fill_ = fill, cruise_v_ = velocity, cruise_a_ = acceleration;
  speed_ = v;
  base_.position = position, base_.velocity = velocity, base_.acceleration = acceleration;
  if (window_ > 1) average();
  else state_ = base_;
  return k;
}

const ReferenceState& Reference::advance(double dt) {
  if (state_.done) {
    state_.velocity = state_.acceleration = {};
    return state_;
  }
  if (!(dt > 0)) return state_;  // Held (the flight's governor): nothing moves.
  if (!base_.done && cruise(dt, 1) == 1) return state_;
  if (!base_.done) advance_law(dt);
  cruise_fill_ = 0;  // A sample of the general law in the window.
  if (window_ > 1) {
    push({base_.position - origin_, base_.velocity, base_.acceleration});
    average();
  } else {
    state_ = base_;
  }
  return state_;
}

int Reference::advance_steps(double dt, int count) {
  int taken = 0;
  while (taken < count) {
    if (state_.done || !(dt > 0)) {
      advance(dt);
      return count;
    }
    if (!base_.done) {
      const int k = cruise(dt, count - taken);
      taken += k;
      if (k > 0) continue;
    }
    advance(dt);
    ++taken;
    if (state_.done) break;
  }
  return taken;
}

void Reference::advance_law(double dt) {
  const double v_old = speed_, a = limits_.max_accel;
  // 1 - Speed (next_speed).
  speed_ = std::max(0.0, next_speed(dt));
  // 2 - Distance along the pieces (trapezoid); a stop is not passed.
  sigma_ += 0.5 * (v_old + speed_) * dt;
  while (sigma_ >= pieces_[piece_].length) {
    if (pieces_[piece_].stop) {
      sigma_ = pieces_[piece_].length;
      break;
    }
    sigma_ -= pieces_[piece_].length;
    ++piece_;
  }
  // 3 - On a stop (within 0.1 mm of it, slow enough to halt within a_max dt): at rest there; the
  // last one ends the run, any other sets off along the next piece from the next step.
  const Piece& q = pieces_[piece_];
  bool moved_on = false;
  if (q.stop && q.length - sigma_ < kAtVertex && v_old <= a * dt) {
    speed_ = 0;
    if (piece_ + 1 == pieces_.size()) {
      sigma_ = q.length;
      base_.done = true;
    } else {
      ++piece_;
      sigma_ = 0;
      moved_on = true;
    }
  }
  // 4 - State: position, velocity, tangential and centripetal acceleration.
  Vec3 tangent, curvature;
  if (moved_on) {
    // At rest on the vertex: the tangential change is along the leg just ended.
    geometry(piece_ - 1, pieces_[piece_ - 1].length, base_.position, tangent, curvature);
  } else {
    geometry(piece_, sigma_, base_.position, tangent, curvature);
  }
  base_.velocity = speed_ * tangent;
  // Tangential: the speed's change over the step. On an arc the speed never falls (arcs are not
  // braked on), so a fall there is the braking of the leg before it, passed within this step:
  // the arc's own is its speed-up, within what a_max leaves beside the centripetal part.
  double a_t = (speed_ - v_old) / dt;
  if (!moved_on && pieces_[piece_].arc)
    a_t = std::clamp(a_t, 0.0, tangential_room(a, speed_, pieces_[piece_].radius));
  base_.acceleration = a_t * tangent + (speed_ * speed_) * curvature;
  if (base_.done) base_.velocity = base_.acceleration = {};
}

double Reference::duration(double dt) const {
  Reference copy = *this;
  double t = 0;
  while (!copy.state_.done) copy.advance(dt), t += dt;
  return t;
}

}  // namespace swarmsim
