#include "fly/flight_contacts.h"

#include <algorithm>
#include <utility>

namespace swarmsim {
namespace {

// Counts a new contact episode of drone a with geom role b at time t (s) into the summary (none
// when b is nothing that collides).
void count_contact(FlightSummary& sum, GeomRole a, GeomRole b, double t) {
  ContactEvent ev{t, a.index, ""};
  DroneSummary& da = sum.drones[a.index];
  auto first = [&](double& when) {
    if (when < 0) when = t;
  };
  if (b.kind == GeomRole::kDrone) {
    ++sum.contacts.drone_drone;
    ++da.contacts.drone_drone;
    ++sum.drones[b.index].contacts.drone_drone;
    DroneSummary& db = sum.drones[b.index];
    if (da.first_drone_contact < 0) da.first_contact_drone = b.index;
    if (db.first_drone_contact < 0) db.first_contact_drone = a.index;
    first(da.first_drone_contact);
    first(db.first_drone_contact);
    ev.other = drone_name(b.index);
  } else if (b.kind == GeomRole::kObstacle) {
    ++sum.contacts.drone_obstacle;
    ++da.contacts.drone_obstacle;
    if (da.first_obstacle_contact < 0) da.first_contact_obstacle = b.index;
    first(da.first_obstacle_contact);
    ev.other = obstacle_name(b.index);
  } else if (b.kind == GeomRole::kGround) {
    ++sum.contacts.drone_ground;
    ++da.contacts.drone_ground;
    first(da.first_ground_contact);
    ev.other = "ground";
  } else {
    return;
  }
  if (sum.contact_events.size() < 100) sum.contact_events.push_back(ev);
}

// Whether drone i's hull touches the ground or an obstacle in this step.
bool touches_ground_or_obstacle(const FlightState& s, int i) {
  bool touching = false;
  for (const auto& [p, g1, g2] : s.contacts.touching) {
    const std::vector<GeomRole>& roles = s.physics.parts[p].roles;
    GeomRole a = roles[g1], b = roles[g2];
    if (a.kind != GeomRole::kDrone || a.index != i) std::swap(a, b);
    touching |= a.kind == GeomRole::kDrone && a.index == i &&
                (b.kind == GeomRole::kGround || b.kind == GeomRole::kObstacle);
  }
  return touching;
}

// Freezes drone i where it is: its crash time, its hull out of the collisions, its state held.
void freeze(FlightState& s, int i) {
  ContactState& c = s.contacts;
  mjData* d = s.physics.data_of(i);
  c.frozen[i] = true;
  s.result.summary.drones[i].crash_time = d->time;
  const Airframe& a = s.drones.airframes[i];
  std::copy(d->qpos + a.qpos, d->qpos + a.qpos + 7, c.frozen_qpos[i].begin());
  s.physics.model_of(i)->geom_contype[c.hull_geom[i]] = 0;
  s.physics.model_of(i)->geom_conaffinity[c.hull_geom[i]] = 0;
  hold_frozen(s, i);
}

}  // namespace

// Reads physics (contacts, roles); writes contacts.touching, result.summary's contacts.
void record_contacts(FlightState& s) {
  ContactState& c = s.contacts;
  // The geom pairs in contact now, each once.
  c.touching_now.clear();
  for (std::size_t p = 0; p < s.physics.parts.size(); ++p) {
    const mjData* d = s.physics.parts[p].data.get();
    for (int k = 0; k < d->ncon; ++k) {
      const int g1 = d->contact[k].geom1, g2 = d->contact[k].geom2;
      c.touching_now.insert({static_cast<int>(p), std::min(g1, g2), std::max(g1, g2)});
    }
  }
  // A pair that was not touching in the step before starts an episode.
  for (const auto& triple : c.touching_now) {
    if (c.touching.count(triple)) continue;
    const std::vector<GeomRole>& roles = s.physics.parts[triple[0]].roles;
    GeomRole a = roles[triple[1]], b = roles[triple[2]];
    if (a.kind != GeomRole::kDrone) std::swap(a, b);
    if (a.kind != GeomRole::kDrone) continue;
    c.touched_ground_or_obstacle |= b.kind == GeomRole::kGround || b.kind == GeomRole::kObstacle;
    count_contact(s.result.summary, a, b, s.physics.time());
  }
  std::swap(c.touching, c.touching_now);
}

// Reads physics, contacts.touching, result.summary; writes contacts, crash times, physics.
void update_crashes(const FlightInput& in, FlightState& s) {
  ContactState& c = s.contacts;
  // Nothing has touched the ground or an obstacle yet: no drone has a first contact (the crash
  // rule's condition), none touches one now, and every episode is as it began (-1, 0).
  if (!c.touched_ground_or_obstacle) return;
  const double t = s.physics.time();
  for (int i = 0; i < in.drones; ++i) {
    if (c.frozen[i]) continue;
    // Upside down after a contact: crashed.
    const DroneSummary& ds = s.result.summary.drones[i];
    if ((ds.first_obstacle_contact >= 0 || ds.first_ground_contact >= 0) &&
        cos_tilt(s.physics.data_of(i), s.drones.airframes[i]) < 0) {
      freeze(s, i);
      continue;
    }
    // Out of contact: the episode is over.
    if (!touches_ground_or_obstacle(s, i)) {
      c.contact_since[i] = -1, c.contact_steps[i] = 0;
      continue;
    }
    // In contact for kCrashSeconds and kCrashSteps: crashed.
    if (c.contact_since[i] < 0) c.contact_since[i] = t;
    ++c.contact_steps[i];
    if (t - c.contact_since[i] >= kCrashSeconds - 1e-9 && c.contact_steps[i] >= kCrashSteps)
      freeze(s, i);
  }
}

void hold_frozen(FlightState& s, int i) {
  mjData* d = s.physics.data_of(i);
  const Airframe& a = s.drones.airframes[i];
  std::copy(s.contacts.frozen_qpos[i].begin(), s.contacts.frozen_qpos[i].end(), d->qpos + a.qpos);
  std::fill(d->qvel + a.qvel, d->qvel + a.qvel + 6, 0.0);
  std::fill(d->qfrc_applied + a.qvel, d->qfrc_applied + a.qvel + 6, 0.0);
  if (a.actuator[0] >= 0)
    for (int r = 0; r < 4; ++r) d->ctrl[a.actuator[r]] = 0;
}

}  // namespace swarmsim
