// Drone i's copy of the template's marked blocks.
#include <cstdio>
#include <stdexcept>

#include "model/mjcf.h"
#include "model/quadrotor_template.h"

namespace swarmsim {
namespace {

// The text between "<!-- BEGIN what -->" and "<!-- END what -->" of the template.
std::string block(const std::string& what) {
  const std::string& t = quadrotor_template();
  const std::string begin = "<!-- BEGIN " + what + " -->", end = "<!-- END " + what + " -->";
  const std::size_t b = t.find(begin), e = t.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw std::logic_error("models/quadrotor.xml: block '" + what + "' is not marked");
  return t.substr(b + begin.size(), e - b - begin.size());
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
}

// Renames every "drone" and "drone_..." name (the template names nothing else that way).
std::string renamed(std::string s, int drone) {
  const std::string name = drone_name(drone);  // "drone1" for index 0
  replace_all(s, "\"drone\"", "\"" + name + "\"");
  replace_all(s, "\"drone_", "\"" + name + "_");
  return s;
}

}  // namespace

std::string quadrotor_body(int drone, Vec3 start, bool rotors_and_drag) {
  std::string s = renamed(block("drone body"), drone);
  if (!rotors_and_drag) {
    const std::string b = "<!-- BEGIN drone rotors and drag -->", e = "<!-- END drone rotors and drag -->";
    const std::size_t pb = s.find(b), pe = s.find(e);
    if (pb == std::string::npos || pe == std::string::npos || pe < pb)
      throw std::logic_error("models/quadrotor.xml: block 'drone rotors and drag' is not marked");
    s.erase(pb, pe + e.size() - pb);
  }
  const std::string pos = "pos=\"0 0 1\"";
  const std::size_t p = s.find(pos);
  if (p == std::string::npos)
    throw std::logic_error("models/quadrotor.xml: the drone body must have pos=\"0 0 1\"");
  char buf[128];
  std::snprintf(buf, sizeof buf, "pos=\"%.17g %.17g %.17g\"", start.x, start.y, start.z);
  s.replace(p, pos.size(), buf);
  return s;
}

std::string quadrotor_actuators(int drone) { return renamed(block("drone actuators"), drone); }

}  // namespace swarmsim
