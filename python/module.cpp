// swarmsim._core: the pybind11 binding of the library (the pure-Python package swarmsim, in
// python/swarmsim/, wraps it). Everything here calls the library the command line calls
// (src/cli/cmd_*.cpp): load_scene / parse_scene, generate_scene_toml, make_algorithm and
// plan_swarm, paths_json and parse_paths, fly, flight_csv and summary_json, validate_plan and
// validation_json, the Recorder; InputError becomes ValueError with the CLI's one-line message.
// Long work runs with the GIL released and checks for Ctrl-C (KeyboardInterrupt) from its
// progress callbacks with the GIL taken back.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/numbering.h"
#include "common/version.h"
#include "experiment/validation.h"
#include "fly/external_control.h"
#include "fly/flight.h"
#include "plan/feasibility.h"
#include "plan/paths_io.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"
#include "record/record_options.h"
#include "record/recorder.h"
#include "scene/generate.h"
#include "scene/scene.h"

namespace py = pybind11;
using namespace swarmsim;

namespace {

using Array = py::array_t<double>;

// Thrown from a progress callback when Python has a pending KeyboardInterrupt (or another
// signal's exception): the work stops and the binding re-raises it.
struct Interrupted {};

// Checks for Ctrl-C with the GIL taken back; true (and the Python error kept set) when there is
// one.
bool python_interrupted() {
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

Array vec3_array(Vec3 v) {
  Array a(3);
  auto m = a.mutable_unchecked<1>();
  m(0) = v.x, m(1) = v.y, m(2) = v.z;
  return a;
}

Vec3 to_vec3(const Array& a, const char* what) {
  auto b = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!b || b.size() != 3)
    throw InputError("python", what, "must be three numbers");
  const double* d = b.data();
  return {d[0], d[1], d[2]};
}

Array points_array(const std::vector<Vec3>& points) {
  Array a({static_cast<py::ssize_t>(points.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    m(i, 0) = points[i].x, m(i, 1) = points[i].y, m(i, 2) = points[i].z;
  return a;
}

std::vector<Vec3> to_points(const py::handle& h, const char* what) {
  auto b = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!b || b.ndim() != 2 || b.shape(1) != 3)
    throw InputError("python", what, "must be a (k, 3) array of points (m)");
  std::vector<Vec3> out(b.shape(0));
  const double* d = b.data();
  for (py::ssize_t i = 0; i < b.shape(0); ++i) out[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return out;
}

std::vector<Path> to_paths(const py::list& list) {
  std::vector<Path> paths;
  for (const py::handle& h : list) paths.push_back(to_points(h, "waypoints"));
  return paths;
}

// The log as a (T, n, F) array of log_fields() (fly/flight_log.h): rows come time by time,
// drones 0..n-1 within each instant.
Array log_array(const FlightLog& log, int n) {
  const py::ssize_t F = kLogFields;
  const py::ssize_t T = n > 0 ? static_cast<py::ssize_t>(log.size()) / n : 0;
  Array a({T, static_cast<py::ssize_t>(n), F});
  double* out = a.mutable_data();
  for (py::ssize_t k = 0; k < T * n; ++k) {
    const auto v = log_values(log[k]);
    std::copy(v.begin(), v.end(), out + k * F);
  }
  return a;
}

// The flight options the CLI's fly takes (scene_options.cpp: --no-drag, --turbulence,
// --max-time, --disturbance-seed), applied the same way: the scene to fly (its schedule's speed
// in that turbulence, apply_schedule_speed) and the options. A plan's schedule made at
// schedule_speed (m/s; 0: none said) must run at that speed, as paths.json's reader checks.
Scene scene_to_fly(const Scene& given, bool no_drag, const std::string& turbulence,
                   double schedule_speed) {
  Scene scene = given;
  validate_scene(scene);
  if (no_drag) scene.flight.drag = false;
  if (!turbulence.empty()) apply_turbulence_level(turbulence, scene.disturbance);
  apply_schedule_speed(scene);
  check_airframe_can_fly(scene);
  if (schedule_speed > 0)
    if (const std::string rule = schedule_speed_rule(scene, schedule_speed); !rule.empty())
      throw InputError("plan", "schedule.cruise_speed", rule);
  return scene;
}

FlightOptions flight_options(const Scene& scene, py::object disturbance_seed, double max_time) {
  FlightOptions options;
  if (!(max_time >= 0 && max_time <= 1e7))
    throw InputError("command line", "--max-time", "must be a number in [0, 1e7]");
  options.max_time = max_time;
  options.disturbance_seed =
      disturbance_seed.is_none() ? scene.disturbance.seed : disturbance_seed.cast<std::uint64_t>();
  return options;
}

struct PyFlight {
  FlightResult result;
  int drones = 0;
};

PyFlight run_fly(const Scene& given, const py::list& waypoints, py::object disturbance_seed,
                 double max_time, bool no_drag, const std::string& turbulence,
                 const std::string& algorithm, py::object plan_seed, const std::string& paths_file,
                 const std::vector<double>& departures, double schedule_speed,
                 const std::string& video, const std::string& poster, const std::string& camera,
                 double timelapse, int width, int height, int fps) {
  const Scene scene = scene_to_fly(given, no_drag, turbulence, schedule_speed);
  FlightOptions options = flight_options(scene, disturbance_seed, max_time);
  options.departures = departures;
  const std::vector<Path> paths = to_paths(waypoints);
  RecordOptions record;
  record.video = video, record.poster = poster;
  record.camera = parse_camera(camera, static_cast<int>(scene.drones.size()));
  record.timelapse = timelapse, record.width = width, record.height = height, record.fps = fps;
  validate_record_options(record);
  prepare_record_outputs(record);
  PlanSource source;
  source.paths_file = paths_file;
  source.algorithm = algorithm;
  source.has_seed = !plan_seed.is_none();
  if (source.has_seed) source.seed = plan_seed.cast<std::uint64_t>();
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  options.cancel = &cancel;
  options.on_progress = [&](double, double) {
    if (!interrupted && python_interrupted()) interrupted = true, cancel = true;
  };
  PyFlight out;
  out.drones = static_cast<int>(scene.drones.size());
  bool recorded = true;
  {
    py::gil_scoped_release release;
    std::unique_ptr<Recorder> recorder;
    if (record.any()) {
      recorder = std::make_unique<Recorder>(
          record, FlyingSpace{scene.lower, scene.upper, paths, options.departures}, scene.name);
      options.frame_interval = recorder->frame_interval();
      options.on_frame = [&](const mjModel* m, const mjData* d, double t) {
        recorder->on_frame(m, d, t);
      };
    }
    out.result = fly(scene, paths, options);
    if (recorder) recorded = recorder->finish();
  }
  if (interrupted) throw py::error_already_set();
  out.result.summary.plan = source;
  if (!recorded)
    throw std::runtime_error("the video or poster could not be made (the reason is printed above)");
  return out;
}

// Validation trials as numpy arrays: trial x drone.
py::dict run_validate(const Scene& given, const py::list& waypoints, int trials,
                      std::uint64_t seed, int threads, const std::string& turbulence,
                      bool no_drag, const std::string& paths_file,
                      const std::vector<double>& departures, double schedule_speed) {
  const Scene scene = scene_to_fly(given, no_drag, turbulence, schedule_speed);
  if (trials < 1 || trials > 1000000)
    throw InputError("command line", "--trials", "must be an integer in [1, 1000000]");
  if (threads < 0 || threads > 1024)
    throw InputError("command line", "--threads", "must be an integer in [0, 1024]");
  const std::vector<Path> paths = to_paths(waypoints);
  ValidationOptions options;
  options.trials = trials, options.seed = seed, options.threads = threads;
  options.departures = departures;
  // The trials run on a thread of their own while this one (Python's, which alone sees
  // signals) checks for Ctrl-C every 50 ms; on one, the running flights stop at their next step.
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  options.cancel = &cancel;
  ValidationRun run;
  {
    py::gil_scoped_release release;
    auto work = std::async(std::launch::async, [&] { return validate_plan(scene, paths, options); });
    while (work.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready)
      if (!interrupted && python_interrupted()) interrupted = true, cancel = true;
    run = work.get();
  }
  if (interrupted) throw py::error_already_set();
  const py::ssize_t K = static_cast<py::ssize_t>(run.trials.size());
  const py::ssize_t n = static_cast<py::ssize_t>(scene.drones.size());
  Array reached({K, n}), arrival({K, n}), clearance({K, n}), ground({K, n}), separation({K, n}),
      cross({K, n}), tilt({K, n}), contacts({K, n}), pass({K, n});
  py::array_t<std::uint64_t> seeds(K);
  py::array_t<bool> formation_pass(K);
  py::list reasons;
  for (py::ssize_t k = 0; k < K; ++k) {
    const TrialRecord& t = run.trials[k];
    seeds.mutable_at(k) = t.seed;
    formation_pass.mutable_at(k) = t.pass;
    reasons.append(py::cast(t.reasons));
    for (py::ssize_t i = 0; i < n; ++i) {
      const DroneSummary& s = t.drones[i];
      reached.mutable_at(k, i) = s.reached_goal;
      arrival.mutable_at(k, i) = s.arrival_time >= 0 ? s.arrival_time : NAN;
      clearance.mutable_at(k, i) = s.min_clearance;
      ground.mutable_at(k, i) = s.min_ground_clearance;
      separation.mutable_at(k, i) = s.min_separation;
      cross.mutable_at(k, i) = s.max_cross_track;
      tilt.mutable_at(k, i) = s.max_tilt_deg;
      contacts.mutable_at(k, i) =
          s.contacts.drone_obstacle + s.contacts.drone_ground + s.contacts.drone_drone;
      pass.mutable_at(k, i) = s.failures.empty();
    }
  }
  py::dict d;
  d["seed"] = seeds, d["formation_pass"] = formation_pass, d["reached"] = reached;
  d["arrival_time"] = arrival, d["min_clearance"] = clearance;
  d["min_ground_clearance"] = ground, d["min_separation"] = separation;
  d["max_cross_track"] = cross, d["max_tilt_deg"] = tilt, d["contacts"] = contacts;
  d["drone_pass"] = pass, d["reasons"] = reasons;
  d["validation_json"] = validation_json(scene, run, options, paths_file);
  d["trials_csv"] = trials_csv(run);
  d["text"] = validation_text(scene, run);
  return d;
}

// Sim: the stepped flight (fly/external_control.h) as the Python side drives it.
class PySim {
 public:
  PySim(const Scene& given, const py::list& waypoints, bool no_drag, const std::string& turbulence,
        double max_time, const std::vector<double>& departures, double schedule_speed)
      : scene_(scene_to_fly(given, no_drag, turbulence, schedule_speed)), paths_(to_paths(waypoints)),
        max_time_(max_time), departures_(departures) {}

  // Starts a new flight with disturbance seed `seed` (None: the scene's); true while it runs.
  bool reset(py::object seed) {
    FlightOptions options = flight_options(scene_, seed, max_time_);
    options.departures = departures_;
    flight_.reset();  // Ends the previous one.
    flight_ = std::make_unique<SteppedFlight>(scene_, paths_, options);
    py::gil_scoped_release release;
    return flight_->start();
  }

  bool step(int kind, const py::object& values, int repeat) {
    need();
    std::vector<double> v;
    const std::size_t n = scene_.drones.size();
    if (kind != 0) {
      auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
      if (!a || a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(n) || a.shape(1) != 4)
        throw InputError("python", kind == 1 ? "rotor_thrusts" : "thrust_and_rates",
                         "must be an array of shape (" + std::to_string(n) + ", 4)");
      v.assign(a.data(), a.data() + 4 * n);
    }
    if (repeat < 1) throw InputError("python", "action_repeat", "must be >= 1");
    bool running;
    {
      // The flight runs in this thread (a coroutine) and never calls Python. Ctrl-C is seen by
      // Python between steps.
      py::gil_scoped_release release;
      running = flight_->advance(static_cast<CommandKind>(kind), v, repeat);
    }
    return running;
  }

  // The observation of the current step, or of the final state after the end, as one (n, 59)
  // block (the package's sim.py names its columns, OBS_COLUMNS); one allocation a step.
  static constexpr int K = 59;
  Array observation() const {
    Array block({static_cast<py::ssize_t>(scene_.drones.size()), static_cast<py::ssize_t>(K)});
    fill_observation(block);
    return block;
  }
  // Writes the observation into `block`, an (n, 59) C-contiguous float64 array. With ideal
  // sensors the sensed columns are left as they are (the package shows the true ones).
  void fill_observation(Array& block) const {
    need();
    const bool done = flight_->finished();
    const std::size_t n = scene_.drones.size();
    if (block.ndim() != 2 || block.shape(0) != static_cast<py::ssize_t>(n) || block.shape(1) != K ||
        !(block.flags() & py::array::c_style))
      throw std::invalid_argument("the observation block must be a C-contiguous (n, 59) array");
    const ExternalControlStep* x = done ? &flight_->final_state() : &flight_->step();
    const bool sensed = sensor_noise();
    double* out = block.mutable_data();
    auto body = [](const BodyState& b, double* o, double* rot) {
      for (int j = 0; j < 3; ++j) o[j] = b.position[j], o[3 + j] = b.velocity[j];
      const Eigen::Quaterniond e(b.R);
      o[6] = e.w(), o[7] = e.x(), o[8] = e.y(), o[9] = e.z();
      for (int j = 0; j < 3; ++j) o[10 + j] = b.omega[j];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) rot[3 * r + c] = b.R(r, c);
    };
    for (std::size_t i = 0; i < n; ++i) {
      double* o = out + i * K;
      body(x->truth[i], o, o + 41);
      if (!done) {
        if (sensed) body(x->sensed[i], o + 13, o + 50);
        const ReferenceState& r = x->reference[i];
        for (int j = 0; j < 3; ++j)
          o[26 + j] = r.position[j], o[29 + j] = r.velocity[j], o[32 + j] = r.acceleration[j];
        for (int j = 0; j < 4; ++j) o[35 + j] = x->rotors[i][j];
        o[39] = r.done, o[40] = x->frozen[i] != 0;
      } else {
        if (sensed) body(x->truth[i], o + 13, o + 50);
        std::fill(o + 26, o + 39, NAN);
        o[39] = 1, o[40] = 0;
      }
    }
  }
  // The observation dict (python/swarmsim/sim.py, Sim's docstring): views of `block`, the
  // sensed fields the true ones' very arrays with ideal sensors.
  py::dict observation_dict(const Array& block) const {
    const py::ssize_t n = block.shape(0), row = K * static_cast<py::ssize_t>(sizeof(double));
    const double* base = block.data();
    const py::dtype f8 = py::dtype::of<double>();
    auto view = [&](int column, py::ssize_t width) {
      return py::array(f8, {n, width}, {row, py::ssize_t(sizeof(double))}, base + column, block);
    };
    auto rotation = [&](int column) {
      return py::array(f8, {n, py::ssize_t(3), py::ssize_t(3)},
                       {row, py::ssize_t(3 * sizeof(double)), py::ssize_t(sizeof(double))},
                       base + column, block);
    };
    py::dict d;
    d["time"] = time();
    static const char* const kTruth[] = {"position", "velocity", "quaternion", "angular_velocity"};
    static const char* const kSensed[] = {"sensed_position", "sensed_velocity", "sensed_quaternion",
                                          "sensed_angular_velocity"};
    static const int kColumn[] = {0, 3, 6, 10}, kWidth[] = {3, 3, 4, 3};
    const bool sensed = sensor_noise();
    for (int k = 0; k < 4; ++k) {
      py::array v = view(kColumn[k], kWidth[k]);
      d[kTruth[k]] = v;
      d[kSensed[k]] = sensed ? view(13 + kColumn[k], kWidth[k]) : v;
    }
    d["reference_position"] = view(26, 3);
    d["reference_velocity"] = view(29, 3);
    d["reference_acceleration"] = view(32, 3);
    d["tracker_rotor_thrusts"] = view(35, 4);
    py::array r = rotation(41);
    d["rotation"] = r;
    d["sensed_rotation"] = sensed ? rotation(50) : r;
    py::array_t<bool> done(n), frozen(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      done.mutable_data()[i] = base[i * K + 39] > 0.5;
      frozen.mutable_data()[i] = base[i * K + 40] > 0.5;
    }
    d["reference_done"] = done;
    d["frozen"] = frozen;
    return d;
  }
  double time() const {
    need();
    return flight_->finished() ? flight_->final_state().time : flight_->step().time;
  }
  // Minus the mean distance of the drones from their references (m), during the flight.
  double reward() const {
    need();
    if (flight_->finished()) return NAN;
    const ExternalControlStep& x = flight_->step();
    double sum = 0;
    for (std::size_t i = 0; i < x.truth.size(); ++i)
      sum += (x.truth[i].position - Eigen::Vector3d(x.reference[i].position.x,
                                                    x.reference[i].position.y,
                                                    x.reference[i].position.z)).norm();
    return -sum / std::max<std::size_t>(1, x.truth.size());
  }

  bool finished() const { return flight_ && flight_->finished(); }
  FlightResult& result() {
    need();
    if (!flight_->finished()) throw std::logic_error("the flight has not ended");
    return flight_->result();
  }
  long long steps() const { return flight_ ? flight_->steps_taken() : 0; }
  py::dict airframe() const {
    need();
    const Airframe& a = flight_->airframes().at(0);
    const TrackerGains& g = flight_->gains().at(0);
    py::dict d;
    d["mass"] = a.mass;
    d["inertia"] = Array(3, a.inertia.data());
    d["thrust_min"] = a.thrust_min, d["thrust_max"] = a.thrust_max;
    d["gravity"] = flight_->gravity(), d["timestep"] = flight_->timestep();
    d["rate_gain"] = Array(3, g.kw.data());
    Array mix({4, 4});
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) mix.mutable_at(r, c) = a.mix(r, c);
    d["mix"] = mix;
    return d;
  }
  int drones() const { return static_cast<int>(scene_.drones.size()); }
  bool sensor_noise() const { return scene_.disturbance.sensor_noise.any(); }
  // What summary.json's "plan" names (as fly's).
  void set_plan_source(const std::string& algorithm, py::object seed, const std::string& paths) {
    source_.algorithm = algorithm;
    source_.paths_file = paths;
    source_.has_seed = !seed.is_none();
    if (source_.has_seed) source_.seed = seed.cast<std::uint64_t>();
  }
  const PlanSource& plan_source() const { return source_; }

 private:
  void need() const {
    if (!flight_) throw std::logic_error("call reset() first");
  }
  Scene scene_;
  std::vector<Path> paths_;
  double max_time_;
  std::vector<double> departures_;  // The plan's schedule (s a drone; empty: all at 0).
  PlanSource source_;
  std::unique_ptr<SteppedFlight> flight_;
};

// The module's doc and version, and InputError as ValueError, Ctrl-C as KeyboardInterrupt.
void bind_errors(py::module_& m) {
  m.doc() = "swarmsim's C++ library (the swarmsim package wraps it)";
  m.attr("__version__") = kVersion;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

// A [planner] setting of two named values, read and set by its name (planner.KEY's rule).
template <class E>
auto choice_getter(E PlannerSettings::*member) {
  return [member](const PlannerSettings& p) { return std::string(to_string(p.*member)); };
}
template <class E>
auto choice_setter(const char* key, E PlannerSettings::*member, std::pair<const char*, E> a,
                   std::pair<const char*, E> b) {
  return [=](PlannerSettings& p, const std::string& v) {
    if (v != a.first && v != b.first)
      throw InputError("scene", std::string("planner.") + key, choice_rule(a.first, b.first, v));
    p.*member = v == a.first ? a.second : b.second;
  };
}

// The scene's settings: planner, flight and disturbance.
void bind_settings(py::module_& m) {
  py::class_<PlannerSettings>(m, "PlannerSettings")
      .def_readwrite("waypoints", &PlannerSettings::waypoints)
      .def_readwrite("alpha", &PlannerSettings::alpha)
      .def_readwrite("safety_distance", &PlannerSettings::safety_distance)
      .def_readwrite("population", &PlannerSettings::population)
      .def_readwrite("iterations", &PlannerSettings::iterations)
      .def_readwrite("beta", &PlannerSettings::beta)
      .def_readwrite("gamma", &PlannerSettings::gamma)
      .def_readwrite("mu", &PlannerSettings::mu)
      .def_readwrite("failure_threshold", &PlannerSettings::failure_threshold)
      .def_property_readonly("boundary", [](const PlannerSettings& p) { return to_string(p.boundary); })
      .def_property_readonly("cost", [](const PlannerSettings& p) { return to_string(p.cost); })
      .def_property("deconfliction", choice_getter(&PlannerSettings::deconfliction),
                    choice_setter("deconfliction", &PlannerSettings::deconfliction,
                                  {"space", Deconfliction::kSpace}, {"time", Deconfliction::kTime}))
      .def_property("paper_cost", choice_getter(&PlannerSettings::paper_cost),
                    choice_setter("paper_cost", &PlannerSettings::paper_cost,
                                  {"report", PaperCost::kReport}, {"skip", PaperCost::kSkip}))
      .def_readwrite("max_delay", &PlannerSettings::max_delay)
      .def_readwrite("seed", &PlannerSettings::seed)
      .def_readwrite("drone_radius", &PlannerSettings::drone_radius)
      .def_readwrite("clearance_margin", &PlannerSettings::clearance_margin)
      .def_readwrite("ompl_seconds", &PlannerSettings::ompl_seconds)
      .def_readwrite("ompl_iterations", &PlannerSettings::ompl_iterations)
      .def_readwrite("tangent_rescue", &PlannerSettings::tangent_rescue)
      .def_readwrite("recommended_population", &PlannerSettings::recommended_population)
      .def_readwrite("recommended_iterations", &PlannerSettings::recommended_iterations);

  py::class_<FlightSettings>(m, "FlightSettings")
      .def_readwrite("cruise_speed", &FlightSettings::cruise_speed)
      .def_readwrite("goal_tolerance", &FlightSettings::goal_tolerance)
      .def_readwrite("drag", &FlightSettings::drag)
      .def_readwrite("added_mass_moment", &FlightSettings::added_mass_moment)
      .def_readwrite("timestep", &FlightSettings::timestep)
      .def_readwrite("max_accel", &FlightSettings::max_accel)
      .def_readwrite("position_bandwidth", &FlightSettings::position_bandwidth)
      .def_readwrite("attitude_bandwidth", &FlightSettings::attitude_bandwidth)
      .def_readwrite("max_time", &FlightSettings::max_time)
      .def_readwrite("corridor", &FlightSettings::corridor)
      .def_readwrite("max_climb_rate", &FlightSettings::max_climb_rate)
      .def_readwrite("max_descent_rate", &FlightSettings::max_descent_rate)
      .def_readwrite("tilt_limit_deg", &FlightSettings::tilt_limit_deg)
      .def_readwrite("max_tilt_rate_deg", &FlightSettings::max_tilt_rate_deg)
      .def_readwrite("reference_smoothing", &FlightSettings::reference_smoothing);

  py::class_<DisturbanceSettings>(m, "DisturbanceSettings")
      .def_property_readonly("wind", [](const DisturbanceSettings& d) { return vec3_array(d.wind); })
      .def_readonly("turbulence", &DisturbanceSettings::turbulence)
      .def_readonly("turbulence_w20", &DisturbanceSettings::turbulence_w20)
      .def_readonly("motor_time_constant", &DisturbanceSettings::motor_time_constant)
      .def_readonly("thrust_scatter", &DisturbanceSettings::thrust_scatter)
      .def_readonly("mass_scatter", &DisturbanceSettings::mass_scatter)
      .def_readonly("isa_density", &DisturbanceSettings::isa_density)
      .def_readwrite("seed", &DisturbanceSettings::seed)
      .def("any", &DisturbanceSettings::any)
      .def("random", &DisturbanceSettings::random)
      .def("describe", [](const DisturbanceSettings& d) { return describe(d); });
}

// A scene: its geometry as arrays, its settings, copy, validate, translated, certificate rules.
void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "SceneData")
      .def(py::init<>())
      .def_readwrite("name", &Scene::name)
      .def_readonly("source", &Scene::source)
      .def_property_readonly("lower", [](const Scene& s) { return vec3_array(s.lower); })
      .def_property_readonly("upper", [](const Scene& s) { return vec3_array(s.upper); })
      .def_property_readonly("starts", [](const Scene& s) {
        std::vector<Vec3> v;
        for (const Drone& d : s.drones) v.push_back(d.start);
        return points_array(v);
      })
      .def_property_readonly("goals", [](const Scene& s) {
        std::vector<Vec3> v;
        for (const Drone& d : s.drones) v.push_back(d.goal);
        return points_array(v);
      })
      .def_property_readonly("obstacle_centers", [](const Scene& s) {
        std::vector<Vec3> v;
        for (const Obstacle& o : s.obstacles) v.push_back(o.center);
        return points_array(v);
      })
      .def_property_readonly("obstacle_radii", [](const Scene& s) {
        Array a(static_cast<py::ssize_t>(s.obstacles.size()));
        for (std::size_t k = 0; k < s.obstacles.size(); ++k) a.mutable_at(k) = s.obstacles[k].radius;
        return a;
      })
      .def_property_readonly("drone_count", [](const Scene& s) { return s.drones.size(); })
      .def_readwrite("planner", &Scene::planner)
      .def_readwrite("flight", &Scene::flight)
      .def_readwrite("disturbance", &Scene::disturbance)
      .def("copy", [](const Scene& s) { return Scene(s); })
      .def("validate", [](const Scene& s) { validate_scene(s); })
      .def("translated", [](const Scene& s, const Array& shift) {
        return translated(s, to_vec3(shift, "shift"));
      })
      .def("certificate_rules", [](const Scene& s) {
        const CertificateRules r = certificate_rules(s);
        py::dict d;
        d["obstacle_margin"] = r.obstacle_margin, d["ground_margin"] = r.ground_margin;
        d["separation"] = r.separation;
        return d;
      })
      .def("headwind_headroom", [](const Scene& s) {
        validate_scene(s);
        return headwind_headroom(s);
      });
}

// Scenes from files, text and the generator; the planner names; seed text.
void bind_scene_files(py::module_& m) {
  m.def("load_scene", [](const std::string& path) { return load_scene(path); });
  m.def("parse_scene", [](const std::string& text, const std::string& source) {
    return parse_scene(text, source);
  });
  m.def("generate_scene_toml",
        [](const std::string& family, int drones, int obstacles, std::uint64_t seed,
           py::object space, int levels) {
          // The CLI's ranges and messages (cmd_scene.cpp, args.cpp).
          GenerateOptions o;
          o.family = family, o.drones = drones, o.obstacles = obstacles, o.seed = seed;
          o.levels = levels;
          if (!space.is_none()) {
            const Vec3 s = to_vec3(space.cast<Array>(), "--space");
            for (int a = 0; a < 3; ++a)
              if (!(s[a] >= 100 && s[a] <= 100000))
                throw InputError("command line", "--space", "three sizes in [100, 100000] m");
            o.space = s;
          }
          return std::make_pair(generate_scene_toml(o), generate_command(o));
        },
        py::arg("family"), py::arg("drones"), py::arg("obstacles"), py::arg("seed"),
        py::arg("space") = py::none(), py::arg("levels") = 2);
  m.def("scene_family_names", &scene_family_names);
  m.def("algorithm_names", [] {
    std::vector<std::string> v = algorithm_names();
    for (const auto& n : extra_algorithm_names()) v.push_back(n);
    return v;
  });
  m.def("seed_text", &seed_text);
}

// A plan: SwarmPlan, plan, the feasibility certificate and paths files.
void bind_plan(py::module_& m) {
  py::class_<SwarmPlan>(m, "SwarmPlan")
      .def_readonly("scene", &SwarmPlan::scene)
      .def_readonly("algorithm", &SwarmPlan::algorithm)
      .def_readonly("seed", &SwarmPlan::seed)
      .def_readonly("seconds", &SwarmPlan::seconds)
      .def("waypoints", [](const SwarmPlan& p) {
        py::list l;
        for (const DronePlan& d : p.drones) l.append(points_array(d.path));
        return l;
      })
      .def("curves", [](const SwarmPlan& p) {
        py::list l;
        for (const DronePlan& d : p.drones) l.append(Array(d.curve.size(), d.curve.data()));
        return l;
      })
      .def("drone_seconds", [](const SwarmPlan& p) {
        std::vector<double> v;
        for (const DronePlan& d : p.drones) v.push_back(d.seconds);
        return v;
      })
      .def("convergence_csv", [](const SwarmPlan& p) { return convergence_csv(p); });

  m.def("plan",
        [](const Scene& given, const std::string& algo, py::object seed, py::object population,
           py::object iterations) {
          // As cmd_plan.cpp: the overrides, the algorithm by name, the seed (default the
          // scene's), then plan_swarm, which asks for Ctrl-C between drones and inside the tangent
          // graph's search.
          Scene scene = given;
          if (!population.is_none()) scene.planner.population = population.cast<int>();
          if (!iterations.is_none()) scene.planner.iterations = iterations.cast<int>();
          if (scene.planner.population < 2 || scene.planner.population > 1000000)
            throw InputError("command line", "--population", "must be an integer in [2, 1000000]");
          if (scene.planner.iterations < 1 || scene.planner.iterations > 1000000)
            throw InputError("command line", "--iterations", "must be an integer in [1, 1000000]");
          validate_scene(scene);
          apply_schedule_speed(scene);  // As the CLI readies a scene to plan.
          const auto algorithm = make_algorithm(algo, scene.planner);
          const std::uint64_t s = seed.is_none() ? scene.planner.seed : seed.cast<std::uint64_t>();
          SwarmPlan plan;
          try {
            py::gil_scoped_release release;
            plan = plan_swarm(scene, *algorithm, s, {}, [] { return python_interrupted(); });
          } catch (const PlanStopped&) {
            throw py::error_already_set();
          }
          return std::make_pair(plan, paths_json(plan, scene));
        },
        py::arg("scene"), py::arg("algo") = "isca", py::arg("seed") = py::none(),
        py::arg("population") = py::none(), py::arg("iterations") = py::none());

  m.def("feasibility", [](const Scene& scene, const py::list& waypoints) {
    const std::vector<DroneFeasibility> f = check_feasibility(scene, to_paths(waypoints));
    py::list l;
    for (const DroneFeasibility& d : f) {
      py::dict x;
      x["certified"] = d.certified, x["why"] = d.why;
      x["min_clearance"] = d.min_clearance, x["min_separation"] = d.min_separation;
      l.append(x);
    }
    return l;
  });

  m.def("parse_paths", [](const std::string& text, const std::string& source, const Scene& given,
                          const std::string& turbulence) {
    // The speed the scene schedules at, in the turbulence it is to be flown in (none given: its
    // own), as the CLI's fly readies the scene before it reads --paths.
    Scene scene = given;
    if (!turbulence.empty()) apply_turbulence_level(turbulence, scene.disturbance);
    apply_schedule_speed(scene);
    PathsFileInfo info;
    const std::vector<Path> paths = parse_paths(text, source, scene, &info);
    py::list l;
    for (const Path& p : paths) l.append(points_array(p));
    return py::make_tuple(l, info.algorithm,
                          info.has_seed ? py::object(py::int_(info.seed)) : py::object(py::none()),
                          info.departures, info.schedule_speed);
  });
}

// A flight: its result, fly, validate and the trial seeds.
void bind_flight(py::module_& m) {
  py::class_<PyFlight>(m, "FlightResult")
      .def_property_readonly("log", [](const PyFlight& f) { return log_array(f.result.log, f.drones); })
      .def("csv", [](const PyFlight& f) { return flight_csv(f.result.log); })
      .def("summary_json", [](const PyFlight& f) { return summary_json(f.result.summary); })
      .def("summary_text", [](const PyFlight& f) { return summary_text(f.result.summary); })
      .def_property_readonly("mjcf", [](const PyFlight& f) { return f.result.mjcf; })
      .def_property_readonly("sim_time", [](const PyFlight& f) { return f.result.sim_time; })
      .def_property_readonly("steps", [](const PyFlight& f) { return f.result.steps; })
      .def_property_readonly("wall_seconds", [](const PyFlight& f) { return f.result.wall_seconds; })
      .def_property_readonly("parts", [](const PyFlight& f) { return f.result.parts; })
      .def_property_readonly("merged_time", [](const PyFlight& f) { return f.result.merged_time; })
      .def_property_readonly("error", [](const PyFlight& f) { return f.result.error; })
      .def_property_readonly("passed", [](const PyFlight& f) { return f.result.summary.pass; });
  m.attr("LOG_FIELDS") = py::cast(log_fields());

  m.def("fly", &run_fly, py::arg("scene"), py::arg("waypoints"), py::arg("disturbance_seed"),
        py::arg("max_time"), py::arg("no_drag"), py::arg("turbulence"), py::arg("algorithm"),
        py::arg("plan_seed"), py::arg("paths_file"), py::arg("departures"),
        py::arg("schedule_speed"), py::arg("video"),
        py::arg("poster"),
        py::arg("camera"), py::arg("timelapse"), py::arg("width"), py::arg("height"),
        py::arg("fps"));
  m.def("validate", &run_validate, py::arg("scene"), py::arg("waypoints"), py::arg("trials"),
        py::arg("seed"), py::arg("threads"), py::arg("turbulence"), py::arg("no_drag"),
        py::arg("paths_file"), py::arg("departures"), py::arg("schedule_speed"));
  m.def("trial_seed", &trial_seed);
}

// Sim: a flight stepped by a controller of one's own.
void bind_sim(py::module_& m) {
  py::class_<PySim>(m, "SimCore")
      .def(py::init<const Scene&, const py::list&, bool, const std::string&, double,
                    const std::vector<double>&, double>())
      .def("reset", &PySim::reset)
      .def("step", &PySim::step)
      .def("observation", &PySim::observation)
      .def("time", &PySim::time)
      .def("reward", &PySim::reward)
      .def("step_observe", [](PySim& s, int kind, const py::object& values, int repeat,
                              py::object block) {
        // step, then the observation (into `block` when given, else a new one), time and
        // reward: one call a step.
        // With a block (inplace_observation), the observation is written into it and the
        // caller keeps its own dict of views; without, a new block and dict.
        const bool running = s.step(kind, values, repeat);
        if (block.is_none()) {
          const Array b = s.observation();
          return py::make_tuple(running, s.observation_dict(b), s.time(), s.reward());
        }
        Array b = block.cast<Array>();
        s.fill_observation(b);
        return py::make_tuple(running, block, s.time(), s.reward());
      })
      .def("observation_dict", &PySim::observation_dict)
      .def("finished", &PySim::finished)
      .def("steps", &PySim::steps)
      .def("airframe", &PySim::airframe)
      .def("drones", &PySim::drones)
      .def("set_plan_source", &PySim::set_plan_source)
      .def("sensor_noise", &PySim::sensor_noise)
      .def("result", [](PySim& s) {
        PyFlight f;
        f.result = s.result();
        f.result.summary.plan = s.plan_source();
        f.drones = s.drones();
        return f;
      });
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  // One step a concept, in the order the types are first used.
  bind_errors(m);
  bind_settings(m);
  bind_scene(m);
  bind_scene_files(m);
  bind_plan(m);
  bind_flight(m);
  bind_sim(m);
}
