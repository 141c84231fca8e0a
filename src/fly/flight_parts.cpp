#include "fly/flight_parts.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace swarmsim {
namespace {

DataPtr make_data(const mjModel* m) { return DataPtr(mj_makeData(m)); }

// The whole swarm's model (options.model's copy, or compiled here) and a state of it:
// physics.whole_model, whole_data.
void ensure_whole(const FlightInput& in, FlightState& s) {
  FlightPhysics& ph = s.physics;
  if (!ph.whole_model) ph.whole_model = compile_flight_model(in.scene, in.paths, false);
  if (!ph.whole_data) ph.whole_data = make_data(ph.whole_model.get());
}

// Drone i's free-joint addresses in m.
struct JointAddress {
  int body = -1, qpos = 0, qvel = 0;
};
JointAddress joint_address(const mjModel* m, int i) {
  const Airframe a = read_airframe(m, i);
  return {a.body, a.qpos, a.qvel};
}

}  // namespace

int hull_geom(const mjModel* m, int drone) {
  return mj_name2id(m, mjOBJ_GEOM, (drone_name(drone) + "_hull").c_str());
}

void assign_roles(const Scene& scene, PhysicsPart& part) {
  const mjModel* m = part.model.get();
  part.roles.assign(m->ngeom, GeomRole{});
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    part.roles[mj_name2id(m, mjOBJ_GEOM, obstacle_name(k).c_str())] = {GeomRole::kObstacle,
                                                                       static_cast<int>(k)};
  part.roles[mj_name2id(m, mjOBJ_GEOM, "ground")] = {GeomRole::kGround, 0};
  for (int i : part.drones) part.roles[hull_geom(m, i)] = {GeomRole::kDrone, i};
}

int flight_part_count(int drones, const FlightOptions& options) {
  if (options.actuated) return 1;
  const int per_part = options.drones_per_part > 0 ? options.drones_per_part : kDronesPerPart;
  return std::max(1, drones / per_part);
}

void load_parts(const FlightInput& in, FlightState& s) {
  const FlightOptions& o = in.options;
  FlightPhysics& ph = s.physics;
  const int n = in.drones, count = flight_part_count(n, o);
  ph.part_of.assign(n, 0);
  for (int p = 0; p < count; ++p) {
    PhysicsPart part;
    const int begin = static_cast<int>(static_cast<long long>(p) * n / count);
    const int end = static_cast<int>(static_cast<long long>(p + 1) * n / count);
    for (int i = begin; i < end; ++i) part.drones.push_back(i), ph.part_of[i] = p;
    if (count > 1) part.model = compile_mjcf(flight_part_mjcf(in.scene, part.drones), "part.xml");
    else if (o.model) part.model.reset(mj_copyModel(nullptr, o.model));
    else part.model = compile_flight_model(in.scene, in.paths, o.actuated);
    part.data = make_data(part.model.get());
    ph.parts.push_back(std::move(part));
  }
  if (count > 1 && o.model) ph.whole_model.reset(mj_copyModel(nullptr, o.model));
  s.result.parts = count;
  ph.dt = ph.parts[0].model->opt.timestep;
  ph.gravity = -ph.parts[0].model->opt.gravity[2];
}

void step_model(const mjModel* m, mjData* d) {
  // Any value MuJoCo's check would find bad (NaN, or beyond mjMAXVAL either way) fails this.
  const auto any_bad = [](const mjtNum* x, int n) {
    bool bad = false;
    for (int k = 0; k < n; ++k) bad |= !(std::abs(x[k]) <= mjMAXVAL);
    return bad;
  };
  if ((m->opt.enableflags & mjENBL_FWDINV) || m->opt.integrator != mjINT_EULER || mjcb_time) {
    mj_step(m, d);
    return;
  }
  if (any_bad(d->qpos, m->nq)) mj_checkPos(m, d);
  if (any_bad(d->qvel, m->nv)) mj_checkVel(m, d);
  mj_forward(m, d);
  if (any_bad(d->qacc, m->nv)) mj_checkAcc(m, d);
  mj_Euler(m, d);
  ++d->timer[mjTIMER_STEP].number;
}

void step_part(PhysicsPart& part) {
  const mjModel* m = part.model.get();
  mjData* d = part.data.get();
  step_model(m, d);
  if (std::string text = take_warning_text(); !text.empty()) part.warning_text = std::move(text);
  bool finite = true;
  for (int k = 0; k < m->nq; ++k) finite &= std::isfinite(d->qpos[k]);
  part.qpos_finite = finite;
}

void step_parts(FlightState& s) {
  std::vector<PhysicsPart>& parts = s.physics.parts;
  const auto step = [&](int begin, int end) {
    for (int p = begin; p < end; ++p) step_part(parts[p]);
  };
  const int count = static_cast<int>(parts.size());
  if (s.pool && count > 1) s.pool->run(count, step, 1);
  else step(0, count);
}

bool merge_parts_if_near(const FlightInput& in, FlightState& s) {
  FlightPhysics& ph = s.physics;
  if (ph.parts.size() < 2) return false;
  // Drones that may touch another drone in the coming step; two of different parts, if any.
  const MonitorState& mon = s.monitor;
  std::vector<int> near;
  for (int i = 0; i < in.drones; ++i)
    if (mon.near_drone[i]) near.push_back(i);
  bool across = false;
  const double reach = 2 * s.drones.radius + 2 * mon.guard;
  for (std::size_t a = 0; a < near.size() && !across; ++a)
    for (std::size_t b = a + 1; b < near.size() && !across; ++b)
      across = ph.part_of[near[a]] != ph.part_of[near[b]] &&
               distance(mon.positions[near[a]], mon.positions[near[b]]) < reach;
  if (!across) return false;
  // Every drone's state into the whole swarm's model, and what the flight has written into its
  // part's model (scattered mass, a crashed hull's collision flags).
  ensure_whole(in, s);
  mjModel* wm = ph.whole_model.get();
  mjData* wd = ph.whole_data.get();
  ContactState& c = s.contacts;
  std::vector<int> whole_hull(in.drones);
  for (int i = 0; i < in.drones; ++i) {
    const PhysicsPart& part = ph.parts[ph.part_of[i]];
    const mjModel* m = part.model.get();
    const mjData* d = part.data.get();
    Airframe& a = s.drones.airframes[i];
    const JointAddress w = joint_address(wm, i);
    std::copy(d->qpos + a.qpos, d->qpos + a.qpos + 7, wd->qpos + w.qpos);
    for (mjtNum* mjData::*field : {&mjData::qvel, &mjData::qacc, &mjData::qacc_warmstart,
                                         &mjData::qfrc_applied})
      std::copy(d->*field + a.qvel, d->*field + a.qvel + 6, wd->*field + w.qvel);
    wm->body_mass[w.body] = m->body_mass[a.body];
    whole_hull[i] = hull_geom(wm, i);
    wm->geom_contype[whole_hull[i]] = m->geom_contype[c.hull_geom[i]];
    wm->geom_conaffinity[whole_hull[i]] = m->geom_conaffinity[c.hull_geom[i]];
    a.body = w.body, a.qpos = w.qpos, a.qvel = w.qvel;
  }
  // The pairs in contact, in the whole model's geom ids (only hulls, obstacles and the ground
  // collide).
  std::set<std::array<int, 3>> touching;
  for (const auto& [p, g1, g2] : c.touching) {
    const auto id = [&](int g) {
      const GeomRole r = ph.parts[p].roles[g];
      if (r.kind == GeomRole::kDrone) return whole_hull[r.index];
      const std::string name = r.kind == GeomRole::kObstacle ? obstacle_name(r.index) : "ground";
      return mj_name2id(wm, mjOBJ_GEOM, name.c_str());
    };
    touching.insert({0, std::min(id(g1), id(g2)), std::max(id(g1), id(g2))});
  }
  c.touching = std::move(touching);
  c.hull_geom = whole_hull;
  wd->time = ph.time();
  wm->opt.disableflags = ph.parts[0].model->opt.disableflags;
  PhysicsPart whole;
  for (int i = 0; i < in.drones; ++i) whole.drones.push_back(i);
  whole.model = std::move(ph.whole_model);
  whole.data = std::move(ph.whole_data);
  assign_roles(in.scene, whole);
  ph.parts.clear();
  ph.parts.push_back(std::move(whole));
  ph.part_of.assign(in.drones, 0);
  s.result.merged_time = ph.time();
  return true;
}

std::pair<const mjModel*, const mjData*> whole_state(const FlightInput& in, FlightState& s) {
  FlightPhysics& ph = s.physics;
  if (ph.parts.size() == 1) return {ph.parts[0].model.get(), ph.parts[0].data.get()};
  ensure_whole(in, s);
  const mjModel* wm = ph.whole_model.get();
  mjData* wd = ph.whole_data.get();
  if (ph.whole_address.empty())
    for (int i = 0; i < in.drones; ++i) {
      const JointAddress w = joint_address(wm, i);
      ph.whole_address.push_back({w.qpos, w.qvel});
    }
  for (int i = 0; i < in.drones; ++i) {
    const mjData* d = ph.data_of(i);
    const Airframe& a = s.drones.airframes[i];
    std::copy(d->qpos + a.qpos, d->qpos + a.qpos + 7, wd->qpos + ph.whole_address[i][0]);
    std::copy(d->qvel + a.qvel, d->qvel + a.qvel + 6, wd->qvel + ph.whole_address[i][1]);
  }
  wd->time = ph.time();
  mj_kinematics(wm, wd);
  mj_comPos(wm, wd);
  mj_camlight(wm, wd);
  return {wm, wd};
}

}  // namespace swarmsim
