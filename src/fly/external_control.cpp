#include "fly/external_control.h"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

namespace swarmsim {
namespace {
// The flight's stack: fly() keeps its big arrays on the heap (MuJoCo's arena, vectors); this
// leaves MuJoCo's and Eigen's frames ample room. Pages are touched only as used.
constexpr std::size_t kStackSize = 8 << 20;
}  // namespace

Eigen::Vector4d rates_to_rotors(const Airframe& a, const TrackerGains& gains,
                                const BodyState& body, double f, const Eigen::Vector3d& rates) {
  const Eigen::Vector3d& w = body.omega;
  const Eigen::Vector3d Jw = a.inertia.cwiseProduct(w);
  const Eigen::Vector3d tau = gains.kw.cwiseProduct(rates - w) + w.cross(Jw);
  return mix_rotors(a, f, tau);
}

SteppedFlight::SteppedFlight(Scene scene, std::vector<Path> paths, FlightOptions options)
    : scene_(std::move(scene)), paths_(std::move(paths)), options_(std::move(options)) {}

SteppedFlight::~SteppedFlight() {
  if (!started_) return;
  cancel_.store(true);  // The flight's loop stops at its next step; its frames unwind normally.
  while (!finished_) resume();
}

void SteppedFlight::entry(unsigned low, unsigned high) {
  auto* self = reinterpret_cast<SteppedFlight*>(
      static_cast<std::uintptr_t>(low) | (static_cast<std::uintptr_t>(high) << 32));
  try {
    self->result_ = fly(self->scene_, self->paths_, self->options_);
  } catch (...) {
    self->error_ = std::current_exception();
  }
  self->finished_ = true;
  self->current_ = nullptr;
  // Returning resumes uc_link, the caller's last resume().
}

void SteppedFlight::resume() { swapcontext(&caller_, &flight_context_); }

bool SteppedFlight::start() {
  if (started_) throw std::logic_error("SteppedFlight::start: started already");
  // The model flown, compiled here once so that the airframes (and the rate loop's gains) are
  // those of the flight; fly() flies a copy of it. fly() names paths that do not fit the scene.
  check_airframe_can_fly(scene_);
  if (paths_.size() == scene_.drones.size()) {
    model_ = compile_flight_model(scene_, paths_, options_.actuated);
    options_.model = model_.get();
    for (std::size_t i = 0; i < scene_.drones.size(); ++i) {
      airframes_.push_back(read_airframe(model_.get(), static_cast<int>(i)));
      gains_.push_back(tracker_gains(airframes_.back(), scene_.flight,
                                     scene_.disturbance.motor_time_constant));
    }
    gravity_ = -model_->opt.gravity[2];
    timestep_ = model_->opt.timestep;
  }
  options_.cancel = &cancel_;
  options_.external_control = [this](ExternalControlStep& x) { on_control(x); };
  options_.frame_interval = std::numeric_limits<double>::max();
  options_.on_frame = [this](const mjModel*, const mjData* d, double t) {
    // Called at t = 0 and at the final state: the last call is the end.
    final_.time = t;
    final_.truth.resize(airframes_.size());
    for (std::size_t i = 0; i < airframes_.size(); ++i) final_.truth[i] = body_state(d, airframes_[i]);
  };
  stack_.reset(new char[kStackSize]);
  getcontext(&flight_context_);
  flight_context_.uc_stack.ss_sp = stack_.get();
  flight_context_.uc_stack.ss_size = kStackSize;
  flight_context_.uc_link = &caller_;
  const auto p = reinterpret_cast<std::uintptr_t>(this);
  makecontext(&flight_context_, reinterpret_cast<void (*)()>(&SteppedFlight::entry), 2,
              static_cast<unsigned>(p & 0xffffffffu), static_cast<unsigned>(p >> 32));
  started_ = true;
  resume();
  if (error_) std::rethrow_exception(error_);
  return !finished_;
}

void SteppedFlight::on_control(ExternalControlStep& x) {
  ++steps_;
  if (hold_ <= 0 && !cancel_.load()) {
    current_ = &x;  // Hand the step over; the caller's advance() comes back here.
    swapcontext(&flight_context_, &caller_);
    current_ = nullptr;
  }
  --hold_;
  if (cancel_.load()) return;
  const std::size_t n = x.rotors.size();
  if (kind_ == CommandKind::kTracker || values_.size() != 4 * n) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (x.frozen[i]) continue;
    const double* v = values_.data() + 4 * i;
    if (kind_ == CommandKind::kRotorThrusts)
      x.rotors[i] = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
    else
      x.rotors[i] = rates_to_rotors(airframes_[i], gains_[i], x.sensed[i], v[0],
                                    Eigen::Vector3d(v[1], v[2], v[3]));
  }
}

bool SteppedFlight::advance(CommandKind kind, const std::vector<double>& values, int repeat) {
  if (!started_) throw std::logic_error("SteppedFlight::advance before start");
  if (finished_) return false;
  kind_ = kind;
  values_ = values;
  hold_ = std::max(1, repeat);
  resume();
  if (error_) std::rethrow_exception(error_);
  return !finished_;
}

}  // namespace swarmsim
