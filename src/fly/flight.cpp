#include "fly/flight.h"

#include <memory>
#include <utility>

#include "fly/flight_loop.h"
#include "fly/flight_setup.h"
#include "fly/flight_state.h"
#include "fly/flight_verdict.h"

namespace swarmsim {

ModelPtr compile_flight_model(const Scene& scene, const std::vector<Path>& paths, bool actuated) {
  return compile_mjcf(
      scene_mjcf(scene, paths, actuated ? MjcfKind::kFlownActuated : MjcfKind::kFlown));
}

// One flight, in the stages it takes (src/fly/flight_state.h): check the input, set up the
// model, the drones, the time limit, the disturbances and the summary, then control, step,
// check and measure until every drone has settled, then the verdict.
FlightResult fly(const Scene& scene, const std::vector<Path>& paths, const FlightOptions& options) {
  const FlightInput in{scene, scene.flight, paths, options, static_cast<int>(scene.drones.size())};
  FlightState s;
  check_flight_input(in);        // 1
  load_flight_model(in, s);      // 2
  set_up_drones(in, s);          // 3
  set_time_limit(in, s);         // 4
  set_up_disturbances(in, s);    // 5
  set_up_summary(in, s);         // 6
  if (options.threads > 1) s.pool = std::make_unique<StepPool>(options.threads);
  run_flight_loop(in, s);        // 7
  conclude_flight(in, s);        // 8
  return std::move(s.result);
}

}  // namespace swarmsim
