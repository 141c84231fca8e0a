#include "scene/generate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "common/error.h"
#include "common/number_format.h"
#include "common/rng.h"

namespace swarmsim {
namespace {

const char* kCli = "command line";
constexpr double kPi = 3.14159265358979323846;
constexpr int kLayoutAttempts = 10;  // Whole layouts drawn before giving up.
constexpr int kPlacementTries = 200;  // Draws per obstacle (or per start) within one layout.

// Every coordinate and radius is rounded to the centimetre before it is checked, so that the
// guarantees hold for the numbers as written (round-trip exact: k / 100 prints as k / 100).
double round_cm(double v) { return std::round(v * 100) / 100; }
Vec3 round_cm(Vec3 v) { return {round_cm(v.x), round_cm(v.y), round_cm(v.z)}; }

// A point as written: each coordinate with at most two decimals, trailing zeros dropped
// ("[160, 64.5, 0]"; src/common/number_format.h).
std::string vec(Vec3 v) {
  return "[" + trimmed_fixed(v.x, 2) + ", " + trimmed_fixed(v.y, 2) + ", " + trimmed_fixed(v.z, 2) + "]";
}

// The flying space [lo, hi] and the inset of starts and goals from its faces.
struct Space {
  Vec3 lo, hi, size;
  Vec3 edge;  // Per axis: max(kFaceMargin, 2.5 % of the extent) (m).
  double horizontal() const { return std::min(size.x, size.y); }
  // Obstacle radii (m): 8 m or 0.4 % of the horizontal extent, up to 5 % of it and 15 % of the
  // height (so that a drone can pass over or under an obstacle at the cruise altitude).
  double radius_min() const { return std::max(8.0, 0.004 * horizontal()); }
  double radius_max() const {
    return std::max(radius_min(), std::min(0.05 * horizontal(), 0.15 * size.z));
  }
};

struct PlacedObstacle {
  Obstacle sphere;
  std::string note;  // Comment written beside it.
};
struct PlacedDrone {
  Drone drone;
  std::string note;
};

// What a family decides; the rest of the file is common.
struct Layout {
  std::vector<PlacedDrone> drones;
  std::vector<PlacedObstacle> obstacles;
  double spacing = 0;          // Nominal spacing of starts and of goals (m).
  double safety_distance = 0;  // sd written into [planner] (m).
  bool time_only = false;      // Separable only in time: [planner] deconfliction = "time" written.
  std::vector<std::string> description;  // The family's part of the header comment, in pieces.
};

// How one drawn layout ended.
enum class Outcome { kPlaced, kDronesFailed, kObstaclesFailed };

// sd from the nominal spacing: a quarter of it, whole metres, at least kMinSafetyDistance, at
// most 5 % of the horizontal extent.
double safety_distance_for(double spacing, const Space& sp) {
  const double cap = std::max(kMinSafetyDistance, std::floor(0.05 * sp.horizontal()));
  return std::clamp(std::floor(0.25 * spacing), kMinSafetyDistance, cap);
}

// Refuses a swarm whose nominal spacing is below kMinSpacing, naming what the family needed.
void require_spacing(double spacing, const std::string& what) {
  if (!(spacing >= kMinSpacing))
    throw InputError(kCli, "--drones",
                     what + format_text(" would be %s m apart, below the %s m minimum (fewer drones or "
                                   "a larger --space)", trimmed_fixed(round_cm(spacing), 2).c_str(),
                                   trimmed_fixed(kMinSpacing, 2).c_str()));
}

// Mean radius of m spheres covering `fraction` of a plan area (m^2), or filling `fraction` of a
// volume (m^3), clamped to the space's radius range.
double mean_radius_2d(double fraction, double area, int m, const Space& sp) {
  return std::clamp(std::sqrt(fraction * area / (std::max(m, 1) * kPi)), sp.radius_min(),
                    sp.radius_max());
}
double mean_radius_3d(double fraction, double volume, int m, const Space& sp) {
  return std::clamp(std::cbrt(fraction * volume / (std::max(m, 1) * 4.0 / 3.0 * kPi)),
                    sp.radius_min(), sp.radius_max());
}
// A radius drawn in [0.6, 1.4] of the mean, within the space's range.
double draw_radius(Rng& rng, double mean, const Space& sp) {
  return round_cm(std::clamp(mean * rng.uniform(0.6, 1.4), sp.radius_min(), sp.radius_max()));
}

// The closing words of a family's obstacle description: the radii drawn about `mean` (m).
std::string radii_text(double mean, const Space& sp) {
  return format_text("radii %s-%s m (mean %s).",
                     trimmed_fixed(round_cm(std::max(sp.radius_min(), 0.6 * mean)), 2).c_str(),
                     trimmed_fixed(round_cm(std::min(sp.radius_max(), 1.4 * mean)), 2).c_str(),
                     trimmed_fixed(round_cm(mean), 2).c_str());
}

// Whether a group of spheres (one obstacle, or the column of an urban building, whose spheres
// overlap) keeps the guarantees with what is placed: centres inside the space, every surface at
// least 2 sd from every start and goal and at least kObstacleGap from every placed sphere.
bool fits(const std::vector<PlacedObstacle>& group, const Layout& layout, const Space& sp) {
  for (const PlacedObstacle& o : group) {
    const Obstacle& s = o.sphere;
    for (int a = 0; a < 3; ++a)
      if (s.center[a] < sp.lo[a] || s.center[a] > sp.hi[a]) return false;
    for (const PlacedDrone& d : layout.drones)
      if (distance(d.drone.start, s.center) - s.radius < 2 * layout.safety_distance ||
          distance(d.drone.goal, s.center) - s.radius < 2 * layout.safety_distance)
        return false;
    for (const PlacedObstacle& p : layout.obstacles)
      if (distance(p.sphere.center, s.center) - p.sphere.radius - s.radius < kObstacleGap)
        return false;
  }
  return true;
}

// Places m single spheres, each from up to kPlacementTries draws of draw(rng).
template <class Draw>
bool place_spheres(int m, Rng& rng, const Space& sp, Layout& layout, Draw draw) {
  for (int k = 0; k < m; ++k) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const std::vector<PlacedObstacle> one{draw(rng)};
      if (fits(one, layout, sp)) layout.obstacles.push_back(one[0]), placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

// Drones on parallel lanes along +x at altitude z, lanes evenly spread over the y range (the
// lanes and urban families). Each end is jittered by up to a tenth of the spacing in y.
// Returns the lanes' y.
std::vector<double> lane_drones(int n, double z, Rng& rng, const Space& sp, Layout& layout) {
  const double y0 = sp.lo.y + sp.edge.y, y1 = sp.hi.y - sp.edge.y;
  std::vector<double> lane(n);
  for (int i = 0; i < n; ++i) {
    lane[i] = n > 1 ? y0 + i * layout.spacing : 0.5 * (y0 + y1);
    const double s = layout.spacing;
    const double ys = std::clamp(lane[i] + rng.uniform(-0.1, 0.1) * s, y0, y1);
    const double yg = std::clamp(lane[i] + rng.uniform(-0.1, 0.1) * s, y0, y1);
    layout.drones.push_back({{round_cm(Vec3{sp.lo.x + sp.edge.x, ys, z}),
                              round_cm(Vec3{sp.hi.x - sp.edge.x, yg, z})},
                             "lane " + std::to_string(i + 1)});
  }
  return lane;
}

// The nominal spacing of n lanes over the y range (m).
double lane_spacing(int n, const Space& sp) {
  const double width = sp.size.y - 2 * sp.edge.y;
  return n > 1 ? width / (n - 1) : width;
}

// 1 - lanes: parallel lanes along +x at one altitude, as in the paper; obstacles on or near
// the lanes.
Outcome lanes(const GenerateOptions& o, const Space& sp, Rng& rng, Layout& layout) {
  const int n = o.drones;
  layout.spacing = lane_spacing(n, sp);
  require_spacing(layout.spacing, std::to_string(n) + " lanes over " +
                                      trimmed_fixed(sp.size.y - 2 * sp.edge.y, 2) + " m of width");
  layout.safety_distance = safety_distance_for(layout.spacing, sp);
  const double z = round_cm(sp.lo.z + 0.4 * sp.size.z);
  const std::vector<double> lane = lane_drones(n, z, rng, sp, layout);
  // Obstacles over the middle 60 % in x, centred within half a spacing of a lane in y, at the
  // cruise altitude give or take half their radius; together they cover 15 % of that strip.
  const double x0 = sp.lo.x + 0.2 * sp.size.x, x1 = sp.lo.x + 0.8 * sp.size.x;
  const double area = (x1 - x0) * (sp.size.y - 2 * sp.edge.y);
  const double mean = mean_radius_2d(0.15, area, o.obstacles, sp);
  layout.description = {
      format_text("lanes: %d parallel lanes along +x at z = %s m, %s m apart in y (starts at x = %s m,",
             n, trimmed_fixed(z, 2).c_str(), trimmed_fixed(round_cm(layout.spacing), 2).c_str(),
             trimmed_fixed(sp.lo.x + sp.edge.x, 2).c_str()),
      format_text("goals at x = %s m; each end jittered by up to a tenth of the spacing in y).",
             trimmed_fixed(sp.hi.x - sp.edge.x, 2).c_str()),
      format_text("Obstacles on or near the lanes: centres in x = %s-%s m, within half a spacing of a "
             "lane", trimmed_fixed(x0, 2).c_str(), trimmed_fixed(x1, 2).c_str()),
      "in y, at the cruise altitude give or take half the radius; " + radii_text(mean, sp)};
  const bool placed = place_spheres(o.obstacles, rng, sp, layout, [&](Rng& r) {
    const int k = static_cast<int>(r.below(n));
    const double radius = draw_radius(r, mean, sp);
    const Vec3 c{r.uniform(x0, x1), lane[k] + r.uniform(-0.5, 0.5) * layout.spacing,
                 z + r.uniform(-0.5, 0.5) * radius};
    return PlacedObstacle{{round_cm(c), radius}, "near lane " + std::to_string(k + 1)};
  });
  return placed ? Outcome::kPlaced : Outcome::kObstaclesFailed;
}

// 2 - crossing: a +x flow and a +y flow over the middle 60 % of the space, meeting mid-space;
// the +y flow cruises a flight level above the +x flow (as hemispherical cruising levels), so
// the straight paths cross with vertical separation.
Outcome crossing(const GenerateOptions& o, const Space& sp, Rng& rng, Layout& layout) {
  const int na = (o.drones + 1) / 2, nb = o.drones / 2;
  const double bx = 0.6 * sp.size.x, by = 0.6 * sp.size.y;  // Widths of the flows (m).
  const double sa = na > 1 ? by / (na - 1) : by, sb = nb > 1 ? bx / (nb - 1) : bx;
  layout.spacing = nb > 0 ? std::min(sa, sb) : sa;
  require_spacing(layout.spacing, format_text("%d and %d drones over %s and %s m wide flows", na, nb,
                                         trimmed_fixed(by, 2).c_str(), trimmed_fixed(bx, 2).c_str()));
  const double sd = layout.safety_distance = safety_distance_for(layout.spacing, sp);
  const double za = round_cm(sp.lo.z + 0.3 * sp.size.z);
  const double zb = o.levels == 1 ? za : round_cm(za + std::max(2 * sd, 0.1 * sp.size.z));
  if (zb > sp.hi.z - std::max(sp.edge.z, 0.1 * sp.size.z))
    throw InputError(kCli, "--space",
                     format_text("%s m high is too low for the crossing's two flight levels (%s and %s "
                            "m, at least 2 sd = %s m apart, the upper one 10 %% below the top)",
                            trimmed_fixed(sp.size.z, 2).c_str(), trimmed_fixed(za, 2).c_str(), trimmed_fixed(zb, 2).c_str(),
                            trimmed_fixed(2 * sd, 2).c_str()));
  const double ya0 = sp.lo.y + 0.2 * sp.size.y, xb0 = sp.lo.x + 0.2 * sp.size.x;
  // Drones alternate between the flows, so that neither is planned wholly first.
  for (int i = 0, a = 0, b = 0; i < o.drones; ++i) {
    if (i % 2 == 0 || b >= nb) {
      const double y = na > 1 ? ya0 + a * sa : sp.lo.y + 0.5 * sp.size.y;
      layout.drones.push_back(
          {{round_cm(Vec3{sp.lo.x + sp.edge.x, y + rng.uniform(-0.1, 0.1) * sa, za}),
            round_cm(Vec3{sp.hi.x - sp.edge.x, y + rng.uniform(-0.1, 0.1) * sa, za})},
           "+x flow, lane " + std::to_string(++a)});
    } else {
      const double x = nb > 1 ? xb0 + b * sb : sp.lo.x + 0.5 * sp.size.x;
      layout.drones.push_back(
          {{round_cm(Vec3{x + rng.uniform(-0.1, 0.1) * sb, sp.lo.y + sp.edge.y, zb}),
            round_cm(Vec3{x + rng.uniform(-0.1, 0.1) * sb, sp.hi.y - sp.edge.y, zb})},
           "+y flow, lane " + std::to_string(++b)});
    }
  }
  // Obstacles in the middle 70 % of the plan, between the flight levels give or take a radius;
  // together they cover 12 % of that square.
  const double x0 = sp.lo.x + 0.15 * sp.size.x, x1 = sp.lo.x + 0.85 * sp.size.x;
  const double y0 = sp.lo.y + 0.15 * sp.size.y, y1 = sp.lo.y + 0.85 * sp.size.y;
  const double mean = mean_radius_2d(0.12, (x1 - x0) * (y1 - y0), o.obstacles, sp);
  layout.description = {
      format_text("crossing: %d drones along +x at z = %s m (y = %s-%s m, %s m apart) and %d along +y",
             na, trimmed_fixed(za, 2).c_str(), trimmed_fixed(ya0, 2).c_str(), trimmed_fixed(ya0 + by, 2).c_str(),
             trimmed_fixed(round_cm(sa), 2).c_str(), nb),
      format_text("%s, at z = %s m (x = %s-%s m, %s m apart): the flows meet "
             "mid-space,", o.levels == 1 ? "at the same level" : "a flight level higher",
             trimmed_fixed(zb, 2).c_str(), trimmed_fixed(xb0, 2).c_str(), trimmed_fixed(xb0 + bx, 2).c_str(),
             trimmed_fixed(round_cm(sb), 2).c_str()),
      o.levels == 1 ? "their straight paths crossing at one level (to be separated in time); each "
                      "end jittered by up to a tenth"
                    : "their straight paths crossing with vertical separation; each end jittered "
                      "by up to a tenth",
      "of the spacing across the flow. Obstacles in the middle 70 % of the plan, between the two",
      "levels give or take a radius; " + radii_text(mean, sp)};
  const bool placed = place_spheres(o.obstacles, rng, sp, layout, [&](Rng& r) {
    const double radius = draw_radius(r, mean, sp);
    const Vec3 c{r.uniform(x0, x1), r.uniform(y0, y1), r.uniform(za - radius, zb + radius)};
    return PlacedObstacle{{round_cm(c), radius}, "mid-space"};
  });
  return placed ? Outcome::kPlaced : Outcome::kObstaclesFailed;
}

// Rings of s m spacing, each of radius at most 12 % of the horizontal extent, stacked s apart in
// height about zc = 40 % of the space's height: the goal rings of converging, the pads of hub.
struct RingStack {
  int per_ring = 1, rings = 1;
  double zc = 0, band = 0;  // Centre height and the stack's height (m).
};
RingStack ring_stack(int count, double s, const Space& sp, const std::string& subject,
                     const char* rings_of) {
  RingStack r;
  const double ring_max = 0.12 * sp.horizontal();
  // A ring of radius R holds k points s apart with s / (2 sin(pi / k)) <= R.
  r.per_ring = std::max(1, static_cast<int>(std::floor(kPi / std::asin(std::min(1.0, s / (2 * ring_max))))));
  r.rings = (count + r.per_ring - 1) / r.per_ring;
  r.zc = sp.lo.z + 0.4 * sp.size.z, r.band = (r.rings - 1) * s;
  if (r.zc - r.band / 2 < sp.lo.z + sp.edge.z || r.zc + r.band / 2 > sp.hi.z - sp.edge.z)
    throw InputError(kCli, "--drones",
                     format_text("%s need %d %s %s m apart in height, %s m, more than the space's %s m "
                                 "allow (fewer drones or a larger --space)",
                                 subject.c_str(), r.rings, rings_of, trimmed_fixed(s, 2).c_str(),
                                 trimmed_fixed(r.band, 2).c_str(), trimmed_fixed(sp.size.z, 2).c_str()));
  return r;
}

// Obstacles anywhere in the disc of `radius` about the centre (m), at the rings' heights give
// or take a radius.
bool place_in_disc(const GenerateOptions& o, Rng& rng, const Space& sp, Layout& layout, Vec3 centre,
                   double radius, const RingStack& stack, double mean, const std::string& note) {
  return place_spheres(o.obstacles, rng, sp, layout, [&](Rng& r) {
    const double size = draw_radius(r, mean, sp);
    const double rho = radius * std::sqrt(r.uniform()), a = r.uniform(0, 2 * kPi);
    const Vec3 c{centre.x + rho * std::cos(a), centre.y + rho * std::sin(a),
                 stack.zc + r.uniform(-1, 1) * (stack.band / 2 + size)};
    return PlacedObstacle{{round_cm(c), size}, note};
  });
}

// 3 - converging: starts around a circle of 45 % of the horizontal extent, goals packed in one
// goal area at the centre: rings of goals kMinSpacing-ish apart, stacked in height when one
// ring of at most 12 % of the extent cannot hold them; each start on its goal's radius.
Outcome converging(const GenerateOptions& o, const Space& sp, Rng& rng, Layout& layout) {
  const int n = o.drones;
  const double s = layout.spacing = std::max(kMinSpacing, 0.02 * sp.horizontal());
  layout.safety_distance = safety_distance_for(s, sp);
  const double start_radius =
      std::min(0.45 * sp.horizontal(), 0.5 * sp.horizontal() - std::max(sp.edge.x, sp.edge.y));
  const RingStack stack = ring_stack(n, s, sp, std::to_string(n) + " converging drones", "goal rings");
  const int rings = stack.rings;
  const double zc = stack.zc;
  const Vec3 centre{sp.lo.x + 0.5 * sp.size.x, sp.lo.y + 0.5 * sp.size.y, 0};
  const double offset = rng.uniform(0, 2 * kPi);
  double widest = 0;
  for (int l = 0; l < rings; ++l) {
    const int nl = n / rings + (l < n % rings ? 1 : 0);
    const double radius = nl > 1 ? s / (2 * std::sin(kPi / nl)) : 0;
    widest = std::max(widest, radius);
    const double z = round_cm(zc + (l - 0.5 * (rings - 1)) * s);
    const double step = 2 * kPi / nl;
    for (int i = 0; i < nl; ++i) {
      // Angle jittered by up to a tenth of the step; rings offset against each other.
      const double a = offset + step * (i + double(l) / rings + rng.uniform(-0.1, 0.1));
      const Vec3 dir{std::cos(a), std::sin(a), 0};
      const double rs = start_radius * rng.uniform(0.95, 1.0);
      layout.drones.push_back({{round_cm(Vec3{centre.x + rs * dir.x, centre.y + rs * dir.y, z}),
                                round_cm(Vec3{centre.x + radius * dir.x, centre.y + radius * dir.y, z})},
                               "ring " + std::to_string(l + 1)});
    }
  }
  // Obstacles anywhere inside the start circle (the margins keep them off the goal area), at
  // the rings' altitudes give or take a radius; together they cover 10 % of the disc.
  const double mean = mean_radius_2d(0.1, kPi * start_radius * start_radius, o.obstacles, sp);
  layout.description = {
      format_text("converging: %d starts around a circle of radius %s-%s m about the centre (%s, %s),",
             n, trimmed_fixed(round_cm(0.95 * start_radius), 2).c_str(), trimmed_fixed(round_cm(start_radius), 2).c_str(),
             trimmed_fixed(centre.x, 2).c_str(), trimmed_fixed(centre.y, 2).c_str()),
      rings == 1
          ? format_text("goals packed in one goal area: a ring of goals %s m apart, radius %s m, at z "
                   "= %s m; each start at its goal's altitude on", trimmed_fixed(s, 2).c_str(),
                   trimmed_fixed(round_cm(widest), 2).c_str(), trimmed_fixed(round_cm(zc), 2).c_str())
          : format_text("goals packed in one goal area: %d rings of goals %s m apart, radius up to %s "
                   "m, stacked %s m apart in height about z = %s m; each start at its goal's "
                   "altitude on", rings, trimmed_fixed(s, 2).c_str(), trimmed_fixed(round_cm(widest), 2).c_str(),
                   trimmed_fixed(s, 2).c_str(), trimmed_fixed(round_cm(zc), 2).c_str()),
      "its goal's radius (angles jittered by up to a tenth of a ring's step). Obstacles inside",
      "the start circle at the rings' altitudes give or take a radius; " + radii_text(mean, sp)};
  const bool placed = place_in_disc(o, rng, sp, layout, centre, 0.95 * start_radius, stack, mean,
                                    "inside the start circle");
  return placed ? Outcome::kPlaced : Outcome::kObstaclesFailed;
}

// 6 - hub: a vertiport. Pads packed in rings at the centre (as converging's goals, half as
// many), each the start of an outbound drone and, once it has left, the goal of an inbound one;
// the other ends around a circle of 45 % of the horizontal extent, in slots dealt at random, so
// that paths cross over the hub. A pad is both a start and a goal,
// so no two paths can be apart in space: the swarm can only be separated in time (an outbound
// drone leaves its pad before the inbound one lands there).
Outcome hub(const GenerateOptions& o, const Space& sp, Rng& rng, Layout& layout) {
  const int n = o.drones, pads = (n + 1) / 2;
  // Pads 2 % of the extent apart, as converging's goals, but no more than 40 m whatever the
  // space: a hub stays a small area when a large swarm asks for a large space around it.
  const double s = layout.spacing = std::max(kMinSpacing, 0.02 * std::min(sp.horizontal(), 2000.0));
  layout.safety_distance = safety_distance_for(s, sp);
  const double outer =
      std::min(0.45 * sp.horizontal(), 0.5 * sp.horizontal() - std::max(sp.edge.x, sp.edge.y));
  require_spacing(2 * kPi * 0.95 * outer / std::max(n, 1),
                  format_text("%d hub drones' outer ends around a circle of radius %s m", n,
                              trimmed_fixed(round_cm(0.95 * outer), 2).c_str()));
  const RingStack stack = ring_stack(pads, s, sp, std::to_string(n) + " hub drones", "rings of pads");
  const int rings = stack.rings;
  const double zc = stack.zc;
  const Vec3 centre{sp.lo.x + 0.5 * sp.size.x, sp.lo.y + 0.5 * sp.size.y, 0};
  const double offset = rng.uniform(0, 2 * kPi);
  // Outer ends in n slots 2 pi / n apart around the circle, dealt to the drones in a seeded
  // shuffle: traffic comes from and goes to every direction, whatever the pad, so paths cross
  // over the hub.
  std::vector<int> slot(n);
  for (int k = 0; k < n; ++k) slot[k] = k;
  for (int k = n - 1; k > 0; --k) std::swap(slot[k], slot[rng.below(k + 1)]);
  auto rim = [&](int k, double z) {
    const double angle = offset + 2 * kPi * (slot[k] + rng.uniform(-0.1, 0.1)) / n;
    const double r = outer * rng.uniform(0.95, 1.0);
    return round_cm(Vec3{centre.x + r * std::cos(angle), centre.y + r * std::sin(angle), z});
  };
  double widest = 0;
  int pad = 0;
  for (int l = 0; l < rings; ++l) {
    const int nl = pads / rings + (l < pads % rings ? 1 : 0);
    const double radius = nl > 1 ? s / (2 * std::sin(kPi / nl)) : 0;
    widest = std::max(widest, radius);
    const double z = round_cm(zc + (l - 0.5 * (rings - 1)) * s);
    for (int i = 0; i < nl; ++i, ++pad) {
      const double a = offset + 2 * kPi * (i + double(l) / rings) / nl;
      const Vec3 p = round_cm(Vec3{centre.x + radius * std::cos(a), centre.y + radius * std::sin(a), z});
      const int k = static_cast<int>(layout.drones.size());
      layout.drones.push_back({{p, rim(k, z)}, "outbound from pad " + std::to_string(pad + 1)});
      if (k + 1 < n)
        layout.drones.push_back({{rim(k + 1, z), p}, "inbound to pad " + std::to_string(pad + 1)});
    }
  }
  const double mean = mean_radius_2d(0.1, kPi * outer * outer, o.obstacles, sp);
  layout.description = {
      format_text("hub: %d pads at the centre (%s, %s), %s m apart in %d ring(s) of radius up to %s m",
             pads, trimmed_fixed(centre.x, 2).c_str(), trimmed_fixed(centre.y, 2).c_str(),
             trimmed_fixed(s, 2).c_str(), rings, trimmed_fixed(round_cm(widest), 2).c_str()),
      format_text("about z = %s m; each pad the start of an outbound drone to a circle of radius %s-%s m",
             trimmed_fixed(round_cm(zc), 2).c_str(), trimmed_fixed(round_cm(0.95 * outer), 2).c_str(),
             trimmed_fixed(round_cm(outer), 2).c_str()),
      "and the goal of an inbound drone from it (circle slots dealt at random): a pad is a start and a",
      "goal, so the swarm can only be separated in time (planner.deconfliction = \"time\", written",
      "below). Obstacles",
      "inside the circle at the pads' altitudes give or take a radius; " + radii_text(mean, sp)};
  layout.time_only = true;
  const bool placed =
      place_in_disc(o, rng, sp, layout, centre, 0.95 * outer, stack, mean, "inside the circle");
  return placed ? Outcome::kPlaced : Outcome::kObstaclesFailed;
}

// 4 - dense: starts scattered over the west face of the space (random, kept a spacing apart),
// goals opposite on the east face, and a random obstacle field in between.
Outcome dense(const GenerateOptions& o, const Space& sp, Rng& rng, Layout& layout) {
  const int n = o.drones;
  const double y0 = sp.lo.y + sp.edge.y, y1 = sp.hi.y - sp.edge.y;
  const double z0 = std::max(sp.lo.z + 0.2 * sp.size.z, sp.lo.z + sp.edge.z);
  const double z1 = std::min(sp.lo.z + 0.6 * sp.size.z, sp.hi.z - sp.edge.z);
  // Random sequential placement at 0.7 of the even spacing fills 38 % of the face with the
  // drones' discs, well below where it jams (55 %).
  const double spacing = 0.7 * std::sqrt((y1 - y0) * (z1 - z0) / n);
  layout.spacing = spacing;
  require_spacing(spacing, format_text("%d starts scattered over %s x %s m", n, trimmed_fixed(y1 - y0, 2).c_str(),
                                  trimmed_fixed(round_cm(z1 - z0), 2).c_str()));
  layout.safety_distance = safety_distance_for(spacing, sp);
  const double xs = sp.lo.x + sp.edge.x, xg = sp.hi.x - sp.edge.x;
  for (int i = 0; i < n; ++i) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const Vec3 start = round_cm(Vec3{xs, rng.uniform(y0, y1), rng.uniform(z0, z1)});
      placed = true;
      for (const PlacedDrone& d : layout.drones) placed &= distance(d.drone.start, start) >= spacing;
      if (!placed) continue;
      // The goal opposite, jittered by up to a fifth of the spacing in y and z.
      const Vec3 goal = round_cm(Vec3{xg, std::clamp(start.y + rng.uniform(-0.2, 0.2) * spacing, y0, y1),
                                      std::clamp(start.z + rng.uniform(-0.2, 0.2) * spacing, z0, z1)});
      layout.drones.push_back({{start, goal}, ""});
    }
    if (!placed) return Outcome::kDronesFailed;
  }
  // Obstacles in the middle 70 % in x, over the whole width, from the ground to 75 % of the
  // height; together they fill 6 % of that volume.
  const double x0 = sp.lo.x + 0.15 * sp.size.x, x1 = sp.lo.x + 0.85 * sp.size.x;
  const double top = sp.lo.z + 0.75 * sp.size.z;
  const double mean = mean_radius_3d(0.06, (x1 - x0) * sp.size.y * (top - sp.lo.z), o.obstacles, sp);
  layout.description = {
      format_text("dense: %d starts scattered at random over the west face x = %s m (y = %s-%s m,",
             n, trimmed_fixed(xs, 2).c_str(), trimmed_fixed(y0, 2).c_str(), trimmed_fixed(y1, 2).c_str()),
      format_text("z = %s-%s m; at least %s m apart), each goal opposite at x = %s m (jittered by up to",
             trimmed_fixed(round_cm(z0), 2).c_str(), trimmed_fixed(round_cm(z1), 2).c_str(), trimmed_fixed(round_cm(spacing), 2).c_str(),
             trimmed_fixed(xg, 2).c_str()),
      format_text("a fifth of that in y and z). A random obstacle field in between: centres in x = %s-%s m,",
             trimmed_fixed(x0, 2).c_str(), trimmed_fixed(x1, 2).c_str()),
      format_text("over the whole width, z = %s-%s m; radii %s-%s m (mean %s).", trimmed_fixed(sp.lo.z, 2).c_str(),
             trimmed_fixed(top, 2).c_str(), trimmed_fixed(round_cm(std::max(sp.radius_min(), 0.6 * mean)), 2).c_str(),
             trimmed_fixed(round_cm(std::min(sp.radius_max(), 1.4 * mean)), 2).c_str(),
             trimmed_fixed(round_cm(mean), 2).c_str())};
  const bool placed = place_spheres(o.obstacles, rng, sp, layout, [&](Rng& r) {
    const double radius = draw_radius(r, mean, sp);
    const Vec3 c{r.uniform(x0, x1), r.uniform(sp.lo.y, sp.hi.y), r.uniform(sp.lo.z, top)};
    return PlacedObstacle{{round_cm(c), radius}, ""};
  });
  return placed ? Outcome::kPlaced : Outcome::kObstaclesFailed;
}

// 5 - urban: drones on lanes along +x crossing a city: a grid of lots in the middle 60 % in x,
// buildings on a random part of them, each a column of stacked spheres (one centre every radius
// up from half a radius: the column's waist is 0.87 of the radius), tops drawn around the cruise
// altitude so that some buildings stand taller than it.
Outcome urban(const GenerateOptions& o, const Space& sp, Rng& rng, Layout& layout) {
  const int n = o.drones;
  layout.spacing = lane_spacing(n, sp);
  require_spacing(layout.spacing, std::to_string(n) + " lanes over " +
                                      trimmed_fixed(sp.size.y - 2 * sp.edge.y, 2) + " m of width");
  layout.safety_distance = safety_distance_for(layout.spacing, sp);
  const double z = round_cm(sp.lo.z + 0.35 * sp.size.z);
  lane_drones(n, z, rng, sp, layout);
  const double cruise = z - sp.lo.z;  // Cruise height above the ground (m).
  // The city and its sphere radius: M spheres of columns averaging the cruise height on lots 4
  // radii square fill about a third of the lots (r^3 = area * height / (48 M)); the streets are
  // then at least 1.6 radii wide, so the radius is at least 8 m (kObstacleGap / 1.6 = 7.5).
  const double x0 = sp.lo.x + 0.2 * sp.size.x, x1 = sp.lo.x + 0.8 * sp.size.x;
  const double y0 = sp.lo.y + 0.05 * sp.size.y, y1 = sp.hi.y - 0.05 * sp.size.y;
  const int m = o.obstacles;
  const double rb = round_cm(std::clamp(std::cbrt((x1 - x0) * (y1 - y0) * cruise / (48.0 * std::max(m, 1))),
                                        8.0, std::max(8.0, sp.radius_max())));
  const double pitch = 4 * rb;
  const int nx = static_cast<int>((x1 - x0) / pitch), ny = static_cast<int>((y1 - y0) / pitch);
  const int kmax = std::max(1, static_cast<int>(std::floor(0.85 * sp.size.z / rb - 0.5)));
  // Lots in a seeded order (Fisher-Yates), built one after another until M spheres stand.
  std::vector<int> lots(std::max(nx, 0) * std::max(ny, 0));
  for (std::size_t k = 0; k < lots.size(); ++k) lots[k] = static_cast<int>(k);
  for (std::size_t k = lots.size(); k > 1; --k)
    std::swap(lots[k - 1], lots[rng.below(k)]);
  int spheres = 0, buildings = 0, tallest = 0;
  for (std::size_t k = 0; k < lots.size() && spheres < m; ++k) {
    const int ix = lots[k] % nx, iy = lots[k] / nx;
    // Top uniform in [0.5, 1.5] of the cruise height: k spheres reach (k + 0.5) radii.
    const double height = rng.uniform(0.5, 1.5) * cruise;
    const int count = std::min({kmax, m - spheres,
                                std::max(1, static_cast<int>(std::lround(height / rb - 0.5)))});
    const double cx = x0 + (ix + 0.5 + rng.uniform(-0.05, 0.05)) * pitch;
    const double cy = y0 + (iy + 0.5 + rng.uniform(-0.05, 0.05)) * pitch;
    std::vector<PlacedObstacle> building;
    for (int j = 0; j < count; ++j)
      building.push_back({{round_cm(Vec3{cx, cy, sp.lo.z + rb * (j + 0.5)}), rb},
                          format_text("building %d, sphere %d of %d", buildings + 1, j + 1, count)});
    if (!fits(building, layout, sp)) continue;  // Too near a start or goal: leave the lot empty.
    layout.obstacles.insert(layout.obstacles.end(), building.begin(), building.end());
    spheres += count, ++buildings, tallest = std::max(tallest, count);
  }
  layout.description = {
      format_text("urban: %d lanes along +x at z = %s m, %s m apart in y, crossing a city (starts at",
             n, trimmed_fixed(z, 2).c_str(), trimmed_fixed(round_cm(layout.spacing), 2).c_str()),
      format_text("x = %s m, goals at x = %s m; each end jittered by up to a tenth of the spacing in y).",
             trimmed_fixed(sp.lo.x + sp.edge.x, 2).c_str(), trimmed_fixed(sp.hi.x - sp.edge.x, 2).c_str()),
      format_text("The city: a %d x %d grid of %s m lots over x = %s-%s m, y = %s-%s m, built on at",
             nx, ny, trimmed_fixed(pitch, 2).c_str(), trimmed_fixed(x0, 2).c_str(), trimmed_fixed(x1, 2).c_str(), trimmed_fixed(y0, 2).c_str(),
             trimmed_fixed(y1, 2).c_str()),
      m == 0 ? std::string("random. M counts spheres, not buildings: none here.")
             : format_text("random. M counts spheres, not buildings: %d spheres in %d buildings, each a "
                      "column of 1-%d stacked spheres of radius %s m (centres every radius up from "
                      "half a radius), tops drawn between half and 1.5 times the cruise height "
                      "above the ground.", spheres, buildings, tallest, trimmed_fixed(rb, 2).c_str())};
  return spheres == m ? Outcome::kPlaced : Outcome::kObstaclesFailed;
}

struct Family {
  const char* name;
  Outcome (*generate)(const GenerateOptions&, const Space&, Rng&, Layout&);
};
const Family kFamilies[] = {{"lanes", lanes}, {"crossing", crossing}, {"converging", converging},
                            {"dense", dense}, {"urban", urban}, {"hub", hub}};

Scene scene_of(const Layout& layout, const Space& sp) {
  Scene s;
  s.lower = sp.lo;
  s.upper = sp.hi;
  for (const PlacedDrone& d : layout.drones) s.drones.push_back(d.drone);
  for (const PlacedObstacle& o : layout.obstacles) s.obstacles.push_back(o.sphere);
  return s;
}

// The first guarantee the layout breaks, empty when it keeps them all (obstacle gaps are kept
// by construction, in fits()).
std::string broken_guarantee(const Layout& layout, const Space& sp) {
  const SceneMargins m = scene_margins(scene_of(layout, sp));
  const double sd = layout.safety_distance;
  if (m.face_clearance < kFaceMargin)
    return format_text("a start or goal lies %s m from a face of the space, under the %s m asked",
                  trimmed_fixed(round_cm(m.face_clearance), 2).c_str(), trimmed_fixed(kFaceMargin, 2).c_str());
  if (m.obstacle_clearance < 2 * sd)
    return format_text("a start or goal lies %s m from an obstacle surface, under 2 sd = %s m",
                  trimmed_fixed(round_cm(m.obstacle_clearance), 2).c_str(), trimmed_fixed(2 * sd, 2).c_str());
  if (!(m.start_separation > sd) || !(m.goal_separation > sd))
    return format_text("two starts or goals lie %s m apart, not more than sd = %s m",
                  trimmed_fixed(round_cm(std::min(m.start_separation, m.goal_separation)), 2).c_str(),
                  trimmed_fixed(sd, 2).c_str());
  return "";
}

// Text as comment lines of at most 96 characters, broken between words, but never before a
// unit ("50 m,") nor around the x of a size ("5 x 7").
std::string comment(const std::string& text) {
  auto unit = [](const std::string& w) {
    return w == "x" || (!w.empty() && w[0] == 'm' && w.find_first_not_of("m,.;)", 1) == std::string::npos);
  };
  std::string out, line = "#", previous;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find(' ', pos), text.size());
    const std::string word = text.substr(pos, end - pos);
    if (line.size() + 1 + word.size() > 96 && line != "#" && !unit(word) && previous != "x")
      out += line + "\n", line = "#";
    line += " " + word;
    previous = word;
    pos = end + 1;
  }
  return out + line + "\n";
}

std::string margin_text(double v) {
  return std::isinf(v) ? std::string("none to measure") : trimmed_fixed(round_cm(v), 2) + " m";
}

// The scene file: header comment, space, obstacles, drones, [planner] and [flight].
std::string compose(const GenerateOptions& o, const Space& sp, const Layout& layout) {
  const SceneMargins m = scene_margins(scene_of(layout, sp));
  const double sd = layout.safety_distance;
  std::string t;
  t += comment(format_text("Generated scene: family %s, %d drone%s, %d obstacle%s, seed %llu, space %s x %s x "
                      "%s m.", o.family.c_str(), o.drones, o.drones == 1 ? "" : "s", o.obstacles,
                      o.obstacles == 1 ? "" : "s", static_cast<unsigned long long>(o.seed),
                      trimmed_fixed(sp.size.x, 2).c_str(), trimmed_fixed(sp.size.y, 2).c_str(), trimmed_fixed(sp.size.z, 2).c_str()));
  t += "# Made by: " + generate_command(o) + " --out FILE\n#\n";
  std::string description;
  for (const std::string& piece : layout.description) description += (description.empty() ? "" : " ") + piece;
  t += comment(description) + "#\n";
  t += comment(format_text("Guarantees, checked before writing: every start and goal inside the space, at "
                      "least %s m from its faces (here %s) and at least 2 sd = %s m from every obstacle "
                      "surface (here %s); starts pairwise and goals pairwise more than sd = %s m apart "
                      "(here %s and %s); obstacle surfaces at least %s m apart%s. Units: metres. The "
                      "same command gives the same bytes.",
                      trimmed_fixed(kFaceMargin, 2).c_str(), margin_text(m.face_clearance).c_str(),
                      trimmed_fixed(2 * sd, 2).c_str(), margin_text(m.obstacle_clearance).c_str(),
                      trimmed_fixed(sd, 2).c_str(), margin_text(m.start_separation).c_str(),
                      margin_text(m.goal_separation).c_str(), trimmed_fixed(kObstacleGap, 2).c_str(),
                      o.family == "urban" ? " (between buildings)" : ""));
  t += "\n";
  t += format_text("name = \"%s-n%d-m%d-s%llu\"\n\n", o.family.c_str(), o.drones, o.obstacles,
              static_cast<unsigned long long>(o.seed));
  t += "[space]\nlower = " + vec(sp.lo) + "\nupper = " + vec(sp.hi) + "\n\n";

  auto padded = [](std::string head, const std::string& note) {
    if (note.empty()) return head + "\n";
    head.resize(std::max<std::size_t>(head.size() + 1, 35), ' ');
    return head + "# " + note + "\n";
  };
  if (!layout.obstacles.empty()) t += format_text("# Obstacles: %zu spheres.\n", layout.obstacles.size());
  for (const PlacedObstacle& ob : layout.obstacles)
    t += padded("[[obstacle]]", ob.note) + "center = " + vec(ob.sphere.center) +
         "\nradius = " + trimmed_fixed(ob.sphere.radius, 2) + "\n";
  if (!layout.obstacles.empty()) t += "\n";
  t += "# Drones, planned one after another in this order.\n";
  for (const PlacedDrone& d : layout.drones)
    t += padded("[[drone]]", d.note) + "start = " + vec(d.drone.start) + "\ngoal = " +
         vec(d.drone.goal) + "\n";

  double longest = 0;
  for (const PlacedDrone& d : layout.drones)
    longest = std::max(longest, distance(d.drone.start, d.drone.goal));
  const FlightSettings flight;
  t += "\n[planner]\n";
  t += format_text("safety_distance = %-8s# sd of eq. 10 (m): a quarter of the nominal spacing of %s m,\n",
              trimmed_fixed(sd, 2).c_str(), trimmed_fixed(round_cm(layout.spacing), 2).c_str());
  t += format_text("                          # whole metres, at least %s m, at most 5 %% of the horizontal extent\n",
              trimmed_fixed(kMinSafetyDistance, 2).c_str());
  if (layout.time_only)
    t += "deconfliction = \"time\"    # a pad is a start and a goal: separable only in time\n";
  t += "\n[flight]\n";
  t += format_text("cruise_speed = %-11s# m/s: the longest straight start-goal line, %s m, takes %s s\n",
              trimmed_fixed(flight.cruise_speed, 2).c_str(), trimmed_fixed(round_cm(longest), 2).c_str(),
              trimmed_fixed(std::round(longest / flight.cruise_speed), 2).c_str());
  return t;
}

Space space_of(const GenerateOptions& o) {
  Space sp;
  sp.size = o.space ? *o.space : kDefaultSpace;
  for (int a = 0; a < 3; ++a)
    if (!(std::isfinite(sp.size[a]) && sp.size[a] >= 100 && sp.size[a] <= 100000))
      throw InputError(kCli, "--space",
                       "must be X,Y,Z: three sizes in [100, 100000] m, got " + trimmed_fixed(sp.size.x, 2) +
                           "," + trimmed_fixed(sp.size.y, 2) + "," + trimmed_fixed(sp.size.z, 2));
  sp.size = round_cm(sp.size);
  sp.lo = {0, 0, 0};
  sp.hi = sp.size;
  for (int a = 0; a < 3; ++a) sp.edge[a] = round_cm(std::max(kFaceMargin, 0.025 * sp.size[a]));
  return sp;
}

}  // namespace

const std::vector<std::string>& scene_family_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Family& f : kFamilies) v.push_back(f.name);
    return v;
  }();
  return names;
}

std::string generate_command(const GenerateOptions& o) {
  const Vec3 size = o.space ? *o.space : kDefaultSpace;
  return format_text("swarmsim scene generate --family %s --drones %d --obstacles %d --seed %llu "
                "--space %s,%s,%s",
                o.family.c_str(), o.drones, o.obstacles, static_cast<unsigned long long>(o.seed),
                trimmed_fixed(size.x, 2).c_str(), trimmed_fixed(size.y, 2).c_str(), trimmed_fixed(size.z, 2).c_str()) +
         (o.levels == 1 ? " --levels 1" : "");
}

std::string generate_scene_toml(const GenerateOptions& o) {
  // 1 - The options.
  const Family* family = nullptr;
  for (const Family& f : kFamilies)
    if (o.family == f.name) family = &f;
  if (!family) {
    std::string names;
    for (const std::string& n : scene_family_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(kCli, "--family", "unknown family '" + o.family + "' (one of " + names + ")");
  }
  if (o.drones < 1 || o.drones > kMaxGeneratedDrones)
    throw InputError(kCli, "--drones", format_text("must be in [1, %d], got %d", kMaxGeneratedDrones, o.drones));
  if (o.levels != 1 && o.levels != 2)
    throw InputError(kCli, "--levels", format_text("must be 1 or 2, got %d", o.levels));
  if (o.levels == 1 && o.family != "crossing")
    throw InputError(kCli, "--levels", "applies to the crossing family only");
  if (o.obstacles < 0 || o.obstacles > kMaxGeneratedObstacles)
    throw InputError(kCli, "--obstacles",
                     format_text("must be in [0, %d], got %d", kMaxGeneratedObstacles, o.obstacles));
  const Space sp = space_of(o);

  // 2 - Layouts drawn from the seeded stream until one keeps every guarantee.
  Rng rng(o.seed);
  Layout layout;
  Outcome outcome = Outcome::kPlaced;
  std::string broken;
  for (int attempt = 0; attempt < kLayoutAttempts; ++attempt) {
    layout = Layout{};
    outcome = family->generate(o, sp, rng, layout);
    if (outcome != Outcome::kPlaced) continue;
    broken = broken_guarantee(layout, sp);
    if (broken.empty()) break;
  }
  const std::string tries = format_text("in %d tries", kLayoutAttempts);
  if (outcome == Outcome::kDronesFailed)
    throw InputError(kCli, "--drones",
                     format_text("the %s family could not place %d starts at least %s m apart ", family->name,
                            o.drones, trimmed_fixed(round_cm(layout.spacing), 2).c_str()) +
                         tries + " (fewer drones or a larger --space)");
  if (outcome == Outcome::kObstaclesFailed)
    throw InputError(kCli, "--obstacles",
                     format_text("the %s family could not place %d obstacle spheres with surfaces at "
                            "least %s m apart and 2 sd = %s m from every start and goal ",
                            family->name, o.obstacles, trimmed_fixed(kObstacleGap, 2).c_str(),
                            trimmed_fixed(2 * layout.safety_distance, 2).c_str()) +
                         tries + " (fewer obstacles or a larger --space)");
  if (!broken.empty())
    throw InputError(kCli, "--space", "the " + std::string(family->name) + " family: " + broken +
                                          " " + tries + " (a larger --space or fewer drones)");

  // 3 - The file, read back as load_scene reads it.
  const std::string text = compose(o, sp, layout);
  try {
    parse_scene(text, "generated scene");
  } catch (const InputError& e) {
    throw std::logic_error(std::string("the generated scene does not load: ") + e.what());
  }
  return text;
}

SceneMargins scene_margins(const Scene& s) {
  const double inf = std::numeric_limits<double>::infinity();
  SceneMargins m{inf, inf, inf, inf};
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const Drone& d = s.drones[i];
    for (std::size_t j = 0; j < i; ++j) {
      m.start_separation = std::min(m.start_separation, distance(d.start, s.drones[j].start));
      m.goal_separation = std::min(m.goal_separation, distance(d.goal, s.drones[j].goal));
    }
    for (const Vec3 p : {d.start, d.goal}) {
      for (const Obstacle& o : s.obstacles)
        m.obstacle_clearance = std::min(m.obstacle_clearance, distance(p, o.center) - o.radius);
      for (int a = 0; a < 3; ++a)
        m.face_clearance = std::min({m.face_clearance, p[a] - s.lower[a], s.upper[a] - p[a]});
    }
  }
  return m;
}

}  // namespace swarmsim
