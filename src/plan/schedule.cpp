#include "plan/schedule.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <unordered_map>

#include "common/grid_key.h"
#include "common/numbering.h"
#include "plan/feasibility.h"

namespace swarmsim {
namespace {

constexpr double kKnotSeconds = 0.25;  // Knot interval asked (s); a whole number of steps.

// Closest approach of two points moving linearly from a0 to a1 and from b0 to b1 over the same
// interval (m), and where in it (fraction in [0, 1]).
double closest_approach(Vec3 a0, Vec3 a1, Vec3 b0, Vec3 b1, double* at) {
  const Vec3 r0 = a0 - b0, d = (a1 - b1) - r0;
  const double dd = dot(d, d);
  const double u = dd > 0 ? std::clamp(-dot(r0, d) / dd, 0.0, 1.0) : 0.0;
  *at = u;
  return norm(r0 + u * d);
}

// The box of a segment grown by g on every side: every point within g of the segment is in it,
// so a segment with no point in it is farther than g from the segment.
struct GrownBox {
  Vec3 lo, hi;
  GrownBox(Vec3 a0, Vec3 a1, double g)
      : lo{std::min(a0.x, a1.x) - g, std::min(a0.y, a1.y) - g, std::min(a0.z, a1.z) - g},
        hi{std::max(a0.x, a1.x) + g, std::max(a0.y, a1.y) + g, std::max(a0.z, a1.z) + g} {}
  // False when segment b0-b1's box and this one are apart (then so are the segments).
  bool meets(Vec3 b0, Vec3 b1) const {
    return std::max(b0.x, b1.x) >= lo.x && std::min(b0.x, b1.x) <= hi.x &&
           std::max(b0.y, b1.y) >= lo.y && std::min(b0.y, b1.y) <= hi.y &&
           std::max(b0.z, b1.z) >= lo.z && std::min(b0.z, b1.z) <= hi.z;
  }
};

// Space cut into cubes; each holds, sorted by knot interval, the drones whose scheduled position
// is in it at the start of the interval (moving entries), and the periods drones wait in it
// (static entries: at the start before departure, at the goal after arrival).
class SpaceTimeIndex {
 public:
  // range: the largest distance a query looks for (m); reach: the farthest a drone moves in one
  // knot interval (m). A query's cells are those its box, grown by range + reach, overlaps:
  // at most two per axis with this cell size.
  SpaceTimeIndex(double range, double reach) : range_(range), reach_(reach),
                                               cell_(2 * range + 3 * reach) {}

  void add(int drone, const ScheduledTrack& t) {
    if (static_cast<std::size_t>(drone) >= tracks_.size()) tracks_.resize(drone + 1);
    tracks_[drone] = &t;
    near_.valid = false;
    std::vector<Cell*> touched;
    std::uint64_t last_key = 0;
    Cell* cell = nullptr;
    for (long k = t.first; k < t.last(); ++k) {
      const std::uint64_t c = key(t.at(k));
      if (!cell || c != last_key) cell = &cells_[c], last_key = c;
      std::vector<Moving>& v = cell->moving;
      if (v.empty() || v.back().k > k) touched.push_back(cell);  // out of order: merge below
      v.push_back({k, drone});
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (Cell* c : touched)
      std::stable_sort(c->moving.begin(), c->moving.end(),
                       [](const Moving& a, const Moving& b) { return a.k < b.k; });
    if (t.first > 0) cells_[key(t.q.front())].statics.push_back({0, t.first, drone, t.q.front()});
    cells_[key(t.q.back())].statics.push_back({t.last(), LONG_MAX, drone, t.q.back()});
  }

  // Calls f(other, dist, time) for every indexed drone other than `self` that comes within
  // range of track t in some knot interval, dist a lower bound of their distance there (m, less
  // `slack`) and time when (s).
  template <class F>
  void scan(int self, const ScheduledTrack& t, double slack, double knot, F&& f) const {
    // The track's moving intervals.
    for (long k = t.first; k < t.last(); ++k)
      near_segment(t.at(k), t.at(k + 1), self, range_, slack, k, k + 1,
                   [&](int other, long, double d, double u) { f(other, d, (k + u) * knot); },
                   [&](const Static& s, double d) {
                     if (k >= s.from && k < s.to) f(s.drone, d, k * knot);
                   });
    // Its waits: at the start before departure, at the goal from arrival on.
    const struct { Vec3 p; long from, to; } waits[2] = {{t.q.front(), 0, t.first},
                                                        {t.q.back(), t.last(), LONG_MAX}};
    for (const auto& w : waits) {
      if (w.from >= w.to) continue;
      near_point(w.p, self, range_, slack,
                 [&](int other, long k, double d) {
                   if (k >= w.from && k < w.to) f(other, d, k * knot);
                 },
                 [&](const Static& s, double d) {
                   if (s.to > w.from && w.to > s.from) f(s.drone, d, std::max(s.from, w.from) * knot);
                 });
    }
  }

  // The indexed drones whose flight (not their waits) comes within `within` of p, less slack, at
  // any time; in drone order, each once.
  std::vector<int> passers_by(Vec3 p, int self, double within, double slack) const {
    std::vector<int> out;
    near_point(p, self, within, slack, [&](int other, long, double) { out.push_back(other); },
               [](const Static&, double) {});
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The smallest delay j in [0, max_j] knots for which track t delayed by j keeps at least sep
  // (less slack, as scan() measures it) from every indexed drone, or -1 when none does. Every
  // encounter forbids the delays that would make it simultaneous, an interval of j: the answer is
  // the first j no interval covers (a difference array over [0, max_j]).
  long smallest_free_delay(int self, const ScheduledTrack& t, double sep, double slack,
                           long max_j, std::vector<int>& diff) const {
    diff.assign(max_j + 2, 0);
    long lo = 0, hi = max_j;  // Bounds from the waits.
    auto forbid = [&](long a, long b) {  // j in [a, b]
      a = std::max(a, 0L), b = std::min(b, max_j);
      if (a > b) return;
      ++diff[a], --diff[b + 1];
    };
    const long intervals = static_cast<long>(t.q.size()) - 1;  // Moving intervals of t.
    // 1 - Its flight: interval m meets another's interval g when first + j + m = g.
    for (long m = 0; m < intervals; ++m) {
      const long k0 = t.first + m;  // Its global interval undelayed.
      near_segment(t.q[m], t.q[m + 1], self, sep, slack, k0, k0 + max_j + 1,
                   [&](int, long g, double, double) { forbid(g - k0, g - k0); },
                   [&](const Static& st, double) {
                     forbid(st.from - k0, st.to == LONG_MAX ? max_j : st.to - 1 - k0);
                   });
    }
    // 2 - Its wait at the start, intervals [0, first + j): another there at g forbids j > g - first.
    // Its stay at the goal, intervals [first + j + M, ...): another there at g forbids
    // j <= g - first - M.
    const long end0 = t.first + intervals;
    near_point(t.q.front(), self, sep, slack,
               [&](int, long g, double) { hi = std::min(hi, g - t.first); },
               [&](const Static& st, double) { hi = std::min(hi, st.from - t.first); });
    near_point(t.q.back(), self, sep, slack,
               [&](int, long g, double) { lo = std::max(lo, g - end0 + 1); },
               [&](const Static& st, double) {
                 lo = std::max(lo, st.to == LONG_MAX ? max_j + 1 : st.to - end0);
               });
    int covered = 0;
    for (long j = 0; j <= max_j; ++j) {
      covered += diff[j];
      if (j >= lo && j <= hi && covered == 0) return j;
    }
    return -1;
  }

 private:
  struct Moving {
    long k;     // Knot interval [k, k + 1].
    int drone;
  };
  struct Static {
    long from, to;  // Knot intervals [from, to) it waits at p.
    int drone;
    Vec3 p;
  };
  struct Cell {
    std::vector<Moving> moving;  // By knot interval.
    std::vector<Static> statics;
  };

  long cell_of(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  std::uint64_t key(Vec3 p) const { return grid_key(cell_of(p.x), cell_of(p.y), cell_of(p.z)); }

  // The indexed drones near segment a0-a1 flown over one knot interval: on_moving(other, g, d, u)
  // for every other drone's knot interval g in [from, to) whose closest approach to it, taken as
  // flown over the same interval, less slack, is d < within (at fraction u of the interval);
  // on_static(s, d) for every other drone's wait s within d < within of the segment (less slack).
  template <class M, class S>
  void near_segment(Vec3 a0, Vec3 a1, int self, double within, double slack, long from, long to,
                    M&& on_moving, S&& on_static) const {
    // Pairs whose boxes are apart by within + slack or more are farther: skipped.
    const GrownBox box(a0, a1, within + slack);
    for_cells(a0, a1, [&](const Cell& c) {
      const auto [b, e] = interval_range(c.moving, from, to);
      for (auto x = b; x != e; ++x) {
        if (x->drone == self) continue;
        const ScheduledTrack& o = *tracks_[x->drone];
        const Vec3* q = o.q.data() + (x->k - o.first);  // A moving interval: k in [first, last).
        if (!box.meets(q[0], q[1])) continue;
        double u;
        const double d = closest_approach(a0, a1, q[0], q[1], &u) - slack;
        if (d < within) on_moving(x->drone, x->k, d, u);
      }
      for (const Static& st : c.statics) {
        if (st.drone == self || !box.meets(st.p, st.p)) continue;
        const double d = point_segment_distance(st.p, a0, a1) - slack;
        if (d < within) on_static(st, d);
      }
    });
  }

  // The indexed drones near point p, at any time: on_moving(other, g, d) for every other drone's
  // knot interval g within d < within of p (less slack), on_static(s, d) for every other drone's
  // wait within d < within of it.
  template <class M, class S>
  void near_point(Vec3 p, int self, double within, double slack, M&& on_moving, S&& on_static) const {
    const GrownBox box(p, p, within + slack);
    for_cells(p, p, [&](const Cell& c) {
      for (const Moving& x : c.moving) {
        if (x.drone == self) continue;
        const ScheduledTrack& o = *tracks_[x.drone];
        const Vec3* q = o.q.data() + (x.k - o.first);  // A moving interval: k in [first, last).
        if (!box.meets(q[0], q[1])) continue;
        const double d = point_segment_distance(p, q[0], q[1]) - slack;
        if (d < within) on_moving(x.drone, x.k, d);
      }
      for (const Static& st : c.statics) {
        if (st.drone == self) continue;
        const double d = distance(st.p, p);
        if (d < within) on_static(st, d);
      }
    });
  }

  // f(cell) for every non-empty cell the box of a and b, grown by range + reach, overlaps. The
  // cells of the last box are kept: a track's next knots mostly ask for the same ones.
  template <class F>
  void for_cells(Vec3 a, Vec3 b, F&& f) const {
    const double g = range_ + reach_;
    long lo[3], hi[3];
    for (int i = 0; i < 3; ++i) {
      lo[i] = cell_of(std::min(a[i], b[i]) - g);
      hi[i] = cell_of(std::max(a[i], b[i]) + g);
    }
    if (!near_.valid || !std::equal(lo, lo + 3, near_.lo) || !std::equal(hi, hi + 3, near_.hi)) {
      near_.cells.clear();
      for (long x = lo[0]; x <= hi[0]; ++x)
        for (long y = lo[1]; y <= hi[1]; ++y)
          for (long z = lo[2]; z <= hi[2]; ++z)
            if (auto it = cells_.find(grid_key(x, y, z)); it != cells_.end())
              near_.cells.push_back(&it->second);
      std::copy(lo, lo + 3, near_.lo);
      std::copy(hi, hi + 3, near_.hi);
      near_.valid = true;
    }
    for (const Cell* c : near_.cells) f(*c);
  }

  // The entries of a cell with knot interval in [from, to).
  static std::pair<std::vector<Moving>::const_iterator, std::vector<Moving>::const_iterator>
  interval_range(const std::vector<Moving>& v, long from, long to) {
    const auto lo = std::lower_bound(v.begin(), v.end(), from,
                                     [](const Moving& m, long k) { return m.k < k; });
    const auto hi = std::lower_bound(lo, v.end(), to, [](const Moving& m, long k) { return m.k < k; });
    return {lo, hi};
  }

  double range_, reach_, cell_;
  std::vector<const ScheduledTrack*> tracks_;
  std::unordered_map<std::uint64_t, Cell> cells_;  // Elements stay put as it grows.
  // for_cells()'s last box and its cells (cleared by add(), which may make new ones).
  mutable struct {
    bool valid = false;
    long lo[3], hi[3];
    std::vector<const Cell*> cells;
  } near_;
};

// The departures given, one per drone, 0 where none is.
std::vector<double> one_per_drone(const std::vector<double>& departures, std::size_t n) {
  std::vector<double> d(n, 0.0);
  for (std::size_t i = 0; i < n && i < departures.size(); ++i) d[i] = departures[i];
  return d;
}

std::vector<ScheduledTrack> tracks_of(const Scene& scene, const std::vector<Path>& paths,
                                      const std::vector<double>& departures,
                                      const ScheduleRules& rules) {
  const ReferenceLimits limits = reference_limits(scene.flight);
  std::vector<ScheduledTrack> tracks;
  for (std::size_t i = 0; i < paths.size(); ++i)
    tracks.push_back(scheduled_track(paths[i], i < departures.size() ? departures[i] : 0.0,
                                     limits, rules));
  return tracks;
}

// The report of tracks flown on `departures` (the delays measured from `asked`).
ScheduleReport report_of(const std::vector<ScheduledTrack>& tracks,
                         const std::vector<double>& departures, const std::vector<double>& asked,
                         const std::vector<double>& undelayed_arrivals, const ScheduleRules& rules) {
  ScheduleReport r;
  r.rules = rules;
  const double range = 2 * rules.separation;
  SpaceTimeIndex index(range, rules.reach);
  for (std::size_t i = 0; i < tracks.size(); ++i) index.add(static_cast<int>(i), tracks[i]);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    DroneSchedule& d = r.drones.emplace_back();
    d.departure = departures[i];
    d.delay = departures[i] - asked[i];
    d.arrival = tracks[i].arrival;
    d.min_separation = range;
    index.scan(static_cast<int>(i), tracks[i], rules.slack, rules.knot,
               [&](int other, double dist, double time) {
                 // A lower bound of a distance: below 0 (slack taken off touching tracks) is 0.
                 dist = std::max(0.0, dist);
                 if (dist < d.min_separation) d.min_separation = dist, d.neighbour = other, d.time = time;
               });
    d.certified = d.min_separation >= rules.separation;
    if (!d.certified) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "scheduled within %.2f m of drone %d at t = %.2f s (< %.2f m)",
                    d.min_separation, number_of(d.neighbour), d.time, rules.separation);
      d.why = buf;
    }
    r.certified += d.certified;
    r.makespan = std::max(r.makespan, d.arrival);
    r.undelayed_makespan = std::max(r.undelayed_makespan, undelayed_arrivals[i]);
    r.total_delay += d.delay;
    r.max_delay = std::max(r.max_delay, d.delay);
    r.delayed += d.delay > 0;
  }
  return r;
}

}  // namespace

ScheduleRules schedule_rules(const Scene& scene) {
  const CertificateRules c = certificate_rules(scene);
  ScheduleRules r;
  r.allowance = scene.planner.schedule_allowance > 0 ? scene.planner.schedule_allowance
                                                     : 0.5 * scene.flight.corridor;
  r.drone_radius = c.drone_radius;
  r.separation = std::max(scene.planner.safety_distance, 2 * (r.allowance + r.drone_radius));
  r.step = scene.flight.timestep;
  r.knot_steps = std::max(1, static_cast<int>(std::lround(kKnotSeconds / r.step)));
  r.knot = r.knot_steps * r.step;
  r.slack = scene.flight.max_accel * r.knot * r.knot / 4;
  r.reach = scene.flight.cruise_speed * r.knot;
  return r;
}

ScheduledTrack ScheduledTrack::delayed(long knots, double knot) const {
  ScheduledTrack t = *this;
  t.first += knots;
  t.arrival += knots * knot;
  return t;
}

ScheduledTrack scheduled_track(const Path& path, double departure, const ReferenceLimits& limits,
                               const ScheduleRules& rules) {
  ScheduledTrack t;
  Reference ref(path, limits);
  const double dt = rules.step;
  t.first = std::max(0L, static_cast<long>(std::floor(departure / rules.knot)));
  t.q.push_back(ref.state().position);
  if (ref.state().done) {
    t.arrival = std::max(0.0, departure);
    return t;
  }
  // The flight's stepping (fly/flight_loop.cpp): at step n the reference moves by the part of
  // the step after the departure.
  // Whole steps are taken together (Reference::advance_steps, the same numbers).
  long n = t.first * rules.knot_steps;
  while (true) {
    for (int s = 0; s < rules.knot_steps;) {
      const double moving = std::min(dt, (n + 1) * dt - departure);
      int taken = 1;
      if (moving >= dt) taken = ref.advance_steps(dt, rules.knot_steps - s);
      else if (moving > 0) ref.advance(moving);
      n += taken, s += taken;
      if (ref.state().done && t.arrival == 0) t.arrival = n * dt;
    }
    t.q.push_back(ref.state().position);
    if (ref.state().done) break;
  }
  return t;
}

ScheduleReport check_schedule(const Scene& scene, const std::vector<Path>& paths,
                              const std::vector<double>& departures) {
  const ScheduleRules rules = schedule_rules(scene);
  const std::vector<double> dep = one_per_drone(departures, paths.size());
  const std::vector<ScheduledTrack> tracks = tracks_of(scene, paths, dep, rules);
  std::vector<double> arrivals;
  for (const ScheduledTrack& t : tracks) arrivals.push_back(t.arrival);
  return report_of(tracks, dep, dep, arrivals, rules);
}

// Rounds of deconfliction at most: the scene's order and up to three repairs of it.
constexpr int kOrderRounds = 4;

namespace {

// Path p moved aside by o: its first and last points kept, every point between them and copies
// of the two ends moved by o: start, start + o, ..., goal + o, goal.
Path moved_aside(const Path& p, Vec3 o) {
  Path q = {p.front()};
  for (const Vec3& w : p) q.push_back(w + o);
  q.push_back(p.back());
  return q;
}

// The offsets tried, in order, for a path from a to b: up, down, then left and right of the
// horizontal direction from a to b (none when it is vertical), each of length d.
std::vector<std::pair<const char*, Vec3>> offsets(Vec3 a, Vec3 b, double d) {
  std::vector<std::pair<const char*, Vec3>> o = {{"up", {0, 0, d}}, {"down", {0, 0, -d}}};
  const double hx = b.x - a.x, hy = b.y - a.y, h = std::hypot(hx, hy);
  if (h > 1e-9) {
    const Vec3 left{-hy / h * d, hx / h * d, 0};
    o.push_back({"left", left});
    o.push_back({"right", -1.0 * left});
  }
  return o;
}

}  // namespace

ScheduleReport deconflict(const Scene& scene, const std::vector<Path>& paths,
                          const std::vector<double>& departures) {
  const ScheduleRules rules = schedule_rules(scene);
  const std::vector<double> asked = one_per_drone(departures, paths.size());
  const std::vector<ScheduledTrack> undelayed = tracks_of(scene, paths, asked, rules);
  const long max_knots = static_cast<long>(std::floor(scene.planner.max_delay / rules.knot + 1e-9));
  // One round: each drone, in `order`, against those scheduled before it (conflict: a lower
  // bound of the distance under the separation); the drones no delay separates, in that order.
  struct Round {
    std::vector<ScheduledTrack> tracks;
    std::vector<double> dep;
    std::vector<int> unresolved;
  };
  auto round = [&](const std::vector<int>& order) {
    SpaceTimeIndex index(rules.separation, rules.reach);
    Round r{std::vector<ScheduledTrack>(paths.size()), asked, {}};
    std::vector<int> diff;
    for (const int i : order) {
      const long j = index.smallest_free_delay(i, undelayed[i], rules.separation, rules.slack,
                                               max_knots, diff);
      if (j < 0) {
        r.tracks[i] = undelayed[i];  // No delay separates it: flown as asked, and reported.
        r.unresolved.push_back(i);
      } else {
        r.tracks[i] = undelayed[i].delayed(j, rules.knot);
        r.dep[i] = asked[i] + j * rules.knot;
      }
      index.add(i, r.tracks[i]);
    }
    return r;
  };
  // The scene's order first; then, while it helps, the drones left unresolved go first in the
  // next round (a drone that must pass before another lands in its way), the rest after them in
  // the order they had. The round with the fewest unresolved drones is kept (the first of equals).
  std::vector<int> order(paths.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  Round best = round(order);
  for (int k = 1; k < kOrderRounds && !best.unresolved.empty(); ++k) {
    std::vector<char> first(paths.size(), 0);
    for (const int i : best.unresolved) first[i] = 1;
    std::vector<int> next = best.unresolved;
    for (const int i : order)
      if (!first[i]) next.push_back(i);
    Round r = round(next);
    if (r.unresolved.size() >= best.unresolved.size()) break;
    best = std::move(r);
    order = std::move(next);
  }
  // The drones still unresolved, in order, against every other drone as scheduled: their own
  // path, else moved aside by S + 2 A (so its inner part keeps S from the old line and from a
  // drone tracking it, whatever the timing), when that path keeps its obstacle, ground and space
  // rules. A drone whose start or goal is in the way of others' flights (it waits there before
  // departure and stays after arrival, which no offset of its own path moves) then has those
  // passers-by moved aside in the same way, each against every other drone scheduled, and is
  // tried again; when it is still unresolved, they are put back as they were. The drones taken
  // are in the index; an unresolved one enters it once taken.
  std::vector<Path> flown = paths;
  std::vector<const char*> moved(paths.size(), "");
  std::vector<int> still;
  if (!best.unresolved.empty()) {
    std::vector<char> taken(paths.size(), 1);
    for (const int i : best.unresolved) taken[i] = 0;
    // The drones taken, but `except`.
    auto index_of = [&](int except) {
      auto index = std::make_unique<SpaceTimeIndex>(rules.separation, rules.reach);
      for (std::size_t i = 0; i < paths.size(); ++i)
        if (taken[i] && static_cast<int>(i) != except) index->add(static_cast<int>(i), best.tracks[i]);
      return index;
    };
    std::unique_ptr<SpaceTimeIndex> index = index_of(-1);
    const ReferenceLimits limits = reference_limits(scene.flight);
    const double d = rules.separation + 2 * rules.allowance;
    std::vector<int> diff;
    // Drone i flies `track` delayed by j knots.
    auto place = [&](int i, const ScheduledTrack& track, long j) {
      best.tracks[i] = track.delayed(j, rules.knot);
      best.dep[i] = asked[i] + j * rules.knot;
    };
    // Drone i's path moved aside, against `in`: the smallest delay (its track and path set), or
    // -1 when no offset is placed and separated.
    auto aside = [&](int i, const SpaceTimeIndex& in) {
      if (paths[i].size() < 2) return -1L;
      for (const auto& [name, o] : offsets(paths[i].front(), paths[i].back(), d)) {
        const Path q = moved_aside(paths[i], o);
        const DroneFeasibility f = check_feasibility(scene, {q})[0];
        if (f.obstacle_crossings || f.ground_crossings || f.outside_space) continue;
        const ScheduledTrack t = scheduled_track(q, asked[i], limits, rules);
        const long j = in.smallest_free_delay(i, t, rules.separation, rules.slack, max_knots, diff);
        if (j < 0) continue;
        flown[i] = q;
        moved[i] = name;
        place(i, t, j);
        return j;
      }
      return -1L;
    };
    auto own = [&](int i) {
      const long j = index->smallest_free_delay(i, undelayed[i], rules.separation, rules.slack,
                                                max_knots, diff);
      if (j >= 0) place(i, undelayed[i], j);
      return j;
    };
    for (const int i : best.unresolved) {
      long j = own(i);
      if (j < 0) j = aside(i, *index);
      if (j < 0) {
        // The passers-by of its start and goal that are not moved yet.
        std::vector<int> passers;
        for (const Vec3 p : {paths[i].front(), paths[i].back()})
          for (const int b : index->passers_by(p, i, rules.separation, rules.slack))
            if (*moved[b] == '\0') passers.push_back(b);
        std::sort(passers.begin(), passers.end());
        passers.erase(std::unique(passers.begin(), passers.end()), passers.end());
        struct Kept {
          int drone;
          Path path;
          ScheduledTrack track;
          double dep;
        };
        std::vector<Kept> kept;
        for (const int b : passers) {
          const Kept k{b, flown[b], best.tracks[b], best.dep[b]};
          if (aside(b, *index_of(b)) >= 0) kept.push_back(k);
        }
        if (!kept.empty()) {
          index = index_of(-1);
          j = own(i);
          if (j < 0) j = aside(i, *index);
          if (j < 0) {
            for (const Kept& k : kept)
              flown[k.drone] = k.path, moved[k.drone] = "", best.tracks[k.drone] = k.track, best.dep[k.drone] = k.dep;
            index = index_of(-1);
          }
        }
      }
      if (j < 0) {
        still.push_back(i);
        place(i, undelayed[i], 0);  // Flown as asked, and reported.
      }
      taken[i] = 1;
      index->add(i, best.tracks[i]);
    }
  }
  std::vector<double> arrivals;
  for (const ScheduledTrack& t : undelayed) arrivals.push_back(t.arrival);
  ScheduleReport r = report_of(best.tracks, best.dep, asked, arrivals, rules);
  r.unresolved = static_cast<int>(still.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    r.drones[i].offset = moved[i];
    r.offset += *moved[i] != '\0';
  }
  r.paths = std::move(flown);
  return r;
}

void use_schedule(std::vector<DroneFeasibility>& feasibility, const ScheduleReport& schedule) {
  for (std::size_t i = 0; i < feasibility.size() && i < schedule.drones.size(); ++i) {
    DroneFeasibility& f = feasibility[i];
    const DroneSchedule& d = schedule.drones[i];
    const bool placed = f.obstacle_crossings == 0 && f.ground_crossings == 0 && f.outside_space == 0;
    f.certified = placed && d.certified;
    if (placed) f.why = d.why;
  }
}

}  // namespace swarmsim
