// What a scene is beyond its data: moved by a shift, a turbulence level set by name, names of
// its settings' values.
#include "scene/scene.h"

#include "common/error.h"

namespace swarmsim {

Scene translated(const Scene& scene, Vec3 shift) {
  Scene s = scene;
  s.lower = s.lower + shift;
  s.upper = s.upper + shift;
  for (auto& o : s.obstacles) o.center = o.center + shift;
  for (auto& d : s.drones) d.start = d.start + shift, d.goal = d.goal + shift;
  return s;
}

bool set_turbulence_level(const std::string& level, DisturbanceSettings& d) {
  const double kt = 0.514444;  // m/s per knot
  double w20;
  if (level == "none") w20 = 0;
  else if (level == "light") w20 = 15 * kt;
  else if (level == "moderate") w20 = 30 * kt;
  else if (level == "severe") w20 = 45 * kt;
  else return false;
  d.turbulence = level;
  d.turbulence_w20 = w20;
  return true;
}

void apply_turbulence_level(const std::string& level, DisturbanceSettings& d) {
  if (!set_turbulence_level(level, d))
    throw InputError("command line", "--turbulence",
                     "must be none, light, moderate or severe, got '" + level + "'");
}

const char* to_string(BoundaryHandling b) {
  return b == BoundaryHandling::kClamp ? "clamp" : "reflect";
}
const char* to_string(CostModel c) { return c == CostModel::kPaper ? "paper" : "segment"; }
const char* to_string(Deconfliction d) { return d == Deconfliction::kTime ? "time" : "space"; }
const char* to_string(PaperCost c) { return c == PaperCost::kSkip ? "skip" : "report"; }

}  // namespace swarmsim
