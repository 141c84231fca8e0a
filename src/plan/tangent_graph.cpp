#include "plan/tangent_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <stdexcept>

#include "plan/cost.h"
#include "plan/free_space.h"

namespace swarmsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPolygonSides = 24;      // k of each circumscribed great-circle polygon.
constexpr int kPlanesAboutAxis = 4;    // Planes about the start-goal direction per obstacle.
constexpr int kMaxGraphRounds = 12;    // Rounds of adding the obstacles that block the search.
constexpr int kMaxObstaclesInGraph = 48;
constexpr int kMaxPopsPerRound = 400000;  // Lazy A* pops (edge checks) per round.
constexpr int kPopsBetweenStops = 256;     // Lazy A* pops between two questions to the stop.
constexpr int kTautSweeps = 60;
constexpr double kMinSplitLeg = 8.0;   // Legs shorter than this (m) are not split further.
constexpr int kMaxWaypoints = 48;

Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 unit(Vec3 a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Vec3{1, 0, 0};
}

// Two unit vectors perpendicular to the unit vector d and to each other; the first horizontal
// unless d is vertical.
std::pair<Vec3, Vec3> perpendiculars(Vec3 d) {
  Vec3 u = cross(d, Vec3{0, 0, 1});
  if (norm(u) < 1e-9) u = cross(d, Vec3{1, 0, 0});
  u = unit(u);
  return {u, unit(cross(d, u))};
}

double length(const Path& p) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) s += distance(p[i], p[i + 1]);
  return s;
}

// The graph's points: start (0), goal (1), then points on circles about what is in the way.
class Graph {
 public:
  Graph(const FreeSpace& free, Vec3 start, Vec3 goal) : free_(free), start_(start), goal_(goal) {
    nodes_ = {start, goal};
    axis_ = unit(goal - start);
  }

  // Points of great circles of sphere (c, r): the plane through start, goal and c, and
  // kPlanesAboutAxis planes containing the start-goal direction; each a k-gon circumscribed
  // about the circle (chords tangent to it), the free points kept.
  void add_sphere(Vec3 c, double r) {
    const auto [u, w] = perpendiculars(axis_);
    std::vector<Vec3> in_plane;  // Unit vectors e: circle c + rho (cos t axis + sin t e).
    const Vec3 off = (c - start_) - dot(c - start_, axis_) * axis_;
    if (norm(off) > 1e-9) in_plane.push_back(unit(off));
    for (int j = 0; j < kPlanesAboutAxis; ++j) {
      const double phi = kPi * j / kPlanesAboutAxis;
      in_plane.push_back(std::cos(phi) * u + std::sin(phi) * w);
    }
    add_circles(c, r, axis_, in_plane);
  }

  // A ring about prior segment [p, q] at its point nearest the segment [a, b] tried, and the
  // spheres of radius sd about its ends.
  void add_prior(Vec3 p, Vec3 q, Vec3 a, Vec3 b) {
    const double sd = free_.separation();
    const Vec3 d = unit(q - p);
    const auto [u, w] = perpendiculars(d);
    // The point of [p, q] nearest [a, b], by sampling the segment finely.
    Vec3 best = p;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 64; ++i) {
      const Vec3 m = p + (i / 64.0) * (q - p);
      const double dm = point_segment_distance(m, a, b);
      if (dm < best_distance) best_distance = dm, best = m;
    }
    add_circles(best, sd, u, {w});
    add_circles(best, sd, w, {u});
    add_sphere(p, sd);
    add_sphere(q, sd);
  }

  const std::vector<Vec3>& nodes() const { return nodes_; }

 private:
  void add_circles(Vec3 c, double r, Vec3 a, const std::vector<Vec3>& in_plane) {
    const double rho = r / std::cos(kPi / kPolygonSides) * (1 + 1e-9) + FreeSpace::kEpsilon;
    for (const Vec3& e : in_plane)
      for (int i = 0; i < kPolygonSides; ++i) {
        const double t = 2 * kPi * (i + 0.5) / kPolygonSides;
        const Vec3 p = c + rho * (std::cos(t) * a + std::sin(t) * e);
        if (free_.point_free(p)) nodes_.push_back(p);
      }
  }

  const FreeSpace& free_;
  Vec3 start_, goal_, axis_;
  std::vector<Vec3> nodes_;
};

// What the lazy A* found: the node sequence (empty when none) and the blockers it met.
struct SearchResult {
  std::vector<int> nodes;
  std::set<int> obstacles;                 // Obstacles that blocked an edge popped.
  struct PriorHit {
    int segment, from, to;  // The prior segment, and the edge (nodes) it blocked.
  };
  std::vector<PriorHit> priors;  // Each prior segment met, first time, in order.
};

// Lazy A* over the complete graph of `nodes`: an edge is checked when its entry is popped, and
// popped entries are in order of g + |to goal|, ties by node, so the search is deterministic.
// `stop` is asked every kPopsBetweenStops pops.
SearchResult lazy_astar(const FreeSpace& free, const std::vector<Vec3>& nodes, const PlanStop& stop) {
  struct Entry {
    double f, g;
    int node, parent;
    bool operator>(const Entry& o) const { return f != o.f ? f > o.f : node > o.node; }
  };
  const int n = static_cast<int>(nodes.size());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  SearchResult r;
  std::set<int> priors_seen;
  open.push({distance(nodes[0], nodes[1]), 0, 0, -1});
  int pops = 0;
  while (!open.empty() && pops < kMaxPopsPerRound) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.node]) continue;
    if (++pops % kPopsBetweenStops == 0) check_stop(stop);
    if (e.parent >= 0) {
      const Blocker b = free.first_blocker(nodes[e.parent], nodes[e.node]);
      if (b.kind == Blocker::Kind::kObstacle) r.obstacles.insert(b.index);
      if (b.kind == Blocker::Kind::kPrior && priors_seen.insert(b.index).second)
        r.priors.push_back({b.index, e.parent, e.node});
      if (b.kind != Blocker::Kind::kNone) continue;
    }
    closed[e.node] = 1;
    parent[e.node] = e.parent;
    if (e.node == 1) {
      for (int v = 1; v >= 0; v = parent[v]) r.nodes.push_back(v);
      std::reverse(r.nodes.begin(), r.nodes.end());
      return r;
    }
    for (int v = 1; v < n; ++v)
      if (!closed[v]) {
        const double g = e.g + distance(nodes[e.node], nodes[v]);
        open.push({g + distance(nodes[v], nodes[1]), g, v, e.node});
      }
  }
  return r;
}

// Every obstacle the segment [a, b] passes within its inflated radius of, in scene order.
std::vector<int> obstacles_crossed(const FreeSpace& free, Vec3 a, Vec3 b) {
  std::vector<int> out;
  for (std::size_t i = 0; i < free.spheres().size(); ++i)
    if (point_segment_distance(free.spheres()[i].center, a, b) < free.spheres()[i].radius)
      out.push_back(static_cast<int>(i));
  return out;
}

// 2 - The graph search, adding what blocks it until a path is found or nothing new blocks it.
Path graph_path(const FreeSpace& free, Vec3 start, Vec3 goal, const PlanStop& stop) {
  Graph graph(free, start, goal);
  std::set<int> in_graph;
  std::set<std::pair<int, int>> priors_in_graph;
  auto add_obstacle = [&](int i) {
    if (in_graph.size() >= kMaxObstaclesInGraph || !in_graph.insert(i).second) return false;
    graph.add_sphere(free.spheres()[i].center, free.spheres()[i].radius);
    return true;
  };
  for (int i : obstacles_crossed(free, start, goal)) add_obstacle(i);
  for (int round = 0; round < kMaxGraphRounds; ++round) {
    check_stop(stop);
    const SearchResult r = lazy_astar(free, graph.nodes(), stop);
    if (!r.nodes.empty()) {
      Path p;
      for (int v : r.nodes) p.push_back(graph.nodes()[v]);
      return p;
    }
    bool grew = false;
    for (int i : r.obstacles) grew |= add_obstacle(i);
    for (std::size_t k = 0; k < r.priors.size() && k < 4; ++k) {
      const SearchResult::PriorHit& hit = r.priors[k];
      if (!priors_in_graph.insert({hit.segment, hit.from}).second) continue;
      const auto& [p, q] = free.prior_segments()[hit.segment];
      graph.add_prior(p, q, graph.nodes()[hit.from], graph.nodes()[hit.to]);
      grew = true;
    }
    if (!grew) break;
  }
  return {};
}

// 3 - Pulls the path taut inside the free space: drop waypoints whose chord is free, move each
//     towards its neighbours' midpoint as far as stays free, split long legs and pull again.
Path pull_taut(const FreeSpace& free, Path p) {
  auto drop = [&] {
    Path out = {p.front()};
    std::size_t i = 0;
    while (i + 1 < p.size()) {
      std::size_t j = p.size() - 1;
      while (j > i + 1 && !free.segment_free(p[i], p[j])) --j;
      out.push_back(p[j]);
      i = j;
    }
    p = out;
  };
  auto sweep = [&] {
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const Vec3 mid = 0.5 * (p[i - 1] + p[i + 1]);
      for (double t = 1; t > 1.0 / 64; t *= 0.5) {
        const Vec3 q = p[i] + t * (mid - p[i]);
        if (free.segment_free(p[i - 1], q) && free.segment_free(q, p[i + 1])) {
          p[i] = q;
          break;
        }
      }
    }
  };
  auto split = [&] {
    Path out = {p.front()};
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      if (distance(p[i], p[i + 1]) > 2 * kMinSplitLeg && out.size() + (p.size() - i) < kMaxWaypoints) {
        const Vec3 m = 0.5 * (p[i] + p[i + 1]);
        if (free.point_free(m)) out.push_back(m);
      }
      out.push_back(p[i + 1]);
    }
    p = out;
  };
  drop();
  for (int round = 0; round < 3; ++round) {
    double before = length(p);
    for (int s = 0; s < kTautSweeps; ++s) {
      sweep();
      const double now = length(p);
      if (before - now < 1e-7 * now) break;
      before = now;
    }
    drop();
    if (round < 2) split();
  }
  return p;
}

// Steps 1-3 for one drone in `free`; empty when the search finds no free path.
Path free_path(const FreeSpace& free, Vec3 start, Vec3 goal, const PlanStop& stop) {
  Path p;
  // 1 - Straight, when free.
  if (free.segment_free(start, goal)) {
    p = {start, goal};
  } else if (free.point_free(start) && free.point_free(goal)) {
    // 2, 3 - The graph, then taut.
    p = graph_path(free, start, goal, stop);
    if (!p.empty()) p = pull_taut(free, p);
  }
  if (!p.empty()) p.front() = start, p.back() = goal;
  return p;
}

}  // namespace

double path_length(const Path& path) { return length(path); }

namespace {

// The drone's path against the obstacles alone, or its straight segment when there is none: what
// a drone gets that has no free path among the others (the certificate then names why).
Path path_ignoring_others(const FreeSpace& obstacles_only, Vec3 start, Vec3 goal,
                          const PlanStop& stop) {
  Path p = free_path(obstacles_only, start, goal, stop);
  if (p.empty()) p = {start, goal};
  return p;
}

}  // namespace

namespace {

// The note of a drone left with its path against the obstacles alone (or its straight line).
std::string no_free_path_note(bool rescue) {
  return std::string("no free path found (the tangent graph gave up after at most ") +
         std::to_string(kMaxGraphRounds) + " rounds and " + std::to_string(kMaxObstaclesInGraph) +
         " obstacles" + (rescue ? ", and so did the RRT* rescue" : "") + ")";
}

}  // namespace

Path TangentGraph::rescued(const Scene& scene, int k, const std::vector<Path>& prior,
                           const FreeSpace& free, Rng& rng, long long& checks) const {
  if (!rescue_) return {};
  const DronePlan r = rescue_->plan_drone(scene, k, prior, rng);
  checks += r.evaluations;
  Path p = r.path;
  if (p.size() < 2) return {};
  for (std::size_t j = 0; j + 1 < p.size(); ++j)
    if (!free.segment_free(p[j], p[j + 1])) return {};
  p = pull_taut(free, p);
  p.front() = scene.drones[k].start, p.back() = scene.drones[k].goal;
  return p;
}

OptimizeResult TangentGraph::optimize(const Problem&, Rng&) const {
  throw std::logic_error("tangent plans geometry (plan_drone), not a decision vector");
}

DronePlan TangentGraph::plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                                   Rng& rng) const {
  long long checks = 0;
  DronePlan dp;
  const FreeSpace free(scene, prior);
  dp.path = free_path(free, scene.drones[drone].start, scene.drones[drone].goal, {});
  if (dp.path.empty()) dp.path = rescued(scene, drone, prior, free, rng, checks);
  checks += free.checks();
  if (dp.path.empty()) {
    const FreeSpace obstacles_only(scene, {});
    dp.path = path_ignoring_others(obstacles_only, scene.drones[drone].start, scene.drones[drone].goal, {});
    checks += obstacles_only.checks();
    dp.note = no_free_path_note(rescue_ != nullptr);
  }
  dp.cost = reported_cost(scene, drone, dp.path, prior);
  dp.evaluations = checks;
  dp.curve = {dp.cost.total};
  return dp;
}

std::vector<DronePlan> TangentGraph::plan_formation(const Scene& scene, Rng& rng,
                                                    const PlanProgress& progress,
                                                    const PlanStop& stop) const {
  using Clock = std::chrono::steady_clock;
  const int n = static_cast<int>(scene.drones.size());
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::vector<Path> paths(n);
  std::vector<long long> checks(n, 0);
  std::vector<double> seconds(n, 0);
  std::vector<std::string> notes(n);
  // One free space for the swarm: the paths of the drones before position q in the order are
  // its first segments_before[q] prior segments.
  FreeSpace free(scene, {});
  const FreeSpace obstacles_only(scene, {});
  std::vector<std::size_t> segments_before(n + 1, 0);
  int revisions = 0;
  int pos = 0;
  while (pos < n) {
    const int k = order[pos];
    const Vec3 start = scene.drones[k].start, goal = scene.drones[k].goal;
    notes[k].clear();
    free.keep_priors(segments_before[pos]);
    const auto t0 = Clock::now();
    const long long c0 = free.checks(), a0 = obstacles_only.checks();
    check_stop(stop);
    Path p = free_path(free, start, goal, stop);
    if (p.empty()) {
      // No free path among the earlier drones: find the earliest one in the way of the drone's
      // path against the obstacles alone (or of its start and goal), move the drone ahead of it.
      Path alone = path_ignoring_others(obstacles_only, start, goal, stop);
      checks[k] += free.checks() - c0 + obstacles_only.checks() - a0;
      // The swarm's free space holds the earlier drones' segments in order, so the first prior
      // segment that blocks a leg is of the earliest drone in its way.
      int blocker_pos = -1;
      for (std::size_t j = 0; j + 1 < alone.size(); ++j) {
        const Blocker b = free.first_blocker(alone[j], alone[j + 1]);
        if (b.kind != Blocker::Kind::kPrior) continue;
        const int q = static_cast<int>(std::upper_bound(segments_before.begin(), segments_before.begin() + pos + 1,
                                                        static_cast<std::size_t>(b.index)) -
                                       segments_before.begin()) - 1;
        if (blocker_pos < 0 || q < blocker_pos) blocker_pos = q;
      }
      seconds[k] += std::chrono::duration<double>(Clock::now() - t0).count();
      if (blocker_pos >= 0 && revisions < 2 * n) {
        ++revisions;
        order.erase(order.begin() + pos);
        order.insert(order.begin() + blocker_pos, k);
        pos = blocker_pos;
        continue;
      }
      // The rescue, against the drones before it in the order; else uncertified (the
      // certificate names the neighbour or obstacle).
      const auto t1 = Clock::now();
      std::vector<Path> earlier;
      for (int q = 0; q < pos; ++q) earlier.push_back(paths[order[q]]);
      p = rescued(scene, k, earlier, free, rng, checks[k]);
      seconds[k] += std::chrono::duration<double>(Clock::now() - t1).count();
      if (p.empty()) {
        p = alone;
        notes[k] = no_free_path_note(rescue_ != nullptr);
      }
    } else {
      checks[k] += free.checks() - c0;
      seconds[k] += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    paths[k] = p;
    free.add_prior(p);
    segments_before[pos + 1] = free.prior_segments().size();
    ++pos;
  }
  // Costs against the drones before each in the final order, as Algorithm 3 computes them (the
  // paper's F_mc sums over every earlier drone: O(n) a drone, the one all-pairs part left).
  std::vector<DronePlan> plans(n);
  std::vector<Path> before;
  before.reserve(n);
  for (int q = 0; q < n; ++q) {
    const int k = order[q];
    DronePlan& dp = plans[k];
    dp.path = paths[k];
    dp.cost = reported_cost(scene, k, dp.path, before);
    dp.evaluations = checks[k];
    dp.curve = {dp.cost.total};
    dp.seconds = seconds[k];
    dp.note = notes[k];
    before.push_back(paths[k]);
  }
  if (progress)
    for (int k = 0; k < n; ++k) progress(k, plans[k]);
  return plans;
}

}  // namespace swarmsim
