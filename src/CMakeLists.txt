# The pipeline, one folder a stage, data flowing one way: scene -> plan -> peers -> planners
# (the registry) -> the rest: model (MJCF) -> fly -> record on top of plan, the experiment
# (bench) and the command on top of planners. Libraries: swarmsim_core (scene + plan),
# swarmsim_peers (pagmo2 and OMPL wrappers), swarmsim_planners (every planner by name),
# swarmsim_fly (model + fly), swarmsim_record, swarmsim_experiment.

# The version the commands print and the package exports (project(VERSION) at the top).
configure_file(common/version.h.in common/version.h @ONLY)

# scene + plan: the paper's model and its planners.
add_library(swarmsim_core
  common/atomic_file.cpp
  common/file_safe.cpp
  common/text_file.cpp
  common/utf8.cpp
  scene/generate.cpp
  scene/planner_settings.cpp
  scene/scene.cpp
  scene/scene_reader.cpp
  scene/scene_validation.cpp
  scene/toml_lexer.cpp
  plan/algorithm.cpp
  plan/bee_colony.cpp
  plan/cost.cpp
  plan/feasibility.cpp
  plan/free_space.cpp
  plan/particle_swarm.cpp
  plan/paths_io.cpp
  plan/random_search.cpp
  plan/reference.cpp
  plan/cmaes_shortcut.cpp
  plan/shortcut.cpp
  plan/schedule.cpp
  plan/segment_index.cpp
  plan/sine_cosine.cpp
  plan/swarm_planner.cpp
  plan/tangent_graph.cpp
)
# Headers are included as "plan/cost.h" from this folder; installed, from include/swarmsim.
target_include_directories(swarmsim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/swarmsim>)
target_link_libraries(swarmsim_core PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_options(swarmsim_core PRIVATE -Wall -Wextra)
# The cost and sine-cosine kernels are written to vectorise: -O3, sqrt without errno (its
# arguments are >= 0), and no floating-point traps (selects become blends). Neither option
# reorders arithmetic: results are the same as without them.
set_source_files_properties(plan/cost.cpp plan/sine_cosine.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")

# peers: pagmo2 optimisers and OMPL's RRT* on the same problem (docs/peers.md), on top of plan,
# each behind an option that is on when found. Without either the library has no sources and is
# an interface library over swarmsim_core.
find_package(pagmo QUIET)
option(SWARMSIM_WITH_PAGMO "pagmo2 peer optimisers (pagmo-pso, -abc, -sade, -de, -cmaes)" ${pagmo_FOUND})
find_package(ompl QUIET)
option(SWARMSIM_WITH_OMPL "OMPL peer planner (ompl-rrtstar)" ${ompl_FOUND})
if(SWARMSIM_WITH_PAGMO OR SWARMSIM_WITH_OMPL)
  add_library(swarmsim_peers)
  target_link_libraries(swarmsim_peers PUBLIC swarmsim_core)
  target_compile_options(swarmsim_peers PRIVATE -Wall -Wextra)
else()
  add_library(swarmsim_peers INTERFACE)
  target_link_libraries(swarmsim_peers INTERFACE swarmsim_core)
endif()
if(SWARMSIM_WITH_PAGMO)
  find_package(pagmo 2.18 REQUIRED)
  target_sources(swarmsim_peers PRIVATE peers/pagmo_algorithms.cpp)
  target_link_libraries(swarmsim_peers PRIVATE Pagmo::pagmo)
  target_compile_definitions(swarmsim_peers PUBLIC SWARMSIM_HAVE_PAGMO)
endif()
if(SWARMSIM_WITH_OMPL)
  find_package(ompl 1.5 REQUIRED)
  target_sources(swarmsim_peers PRIVATE peers/ompl_rrtstar.cpp)
  target_include_directories(swarmsim_peers SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # Only libompl itself: its config also lists Boost .so links that Debian's runtime packages
  # do not install, and libompl.so brings its own dependencies.
  list(GET OMPL_LIBRARIES 0 SWARMSIM_OMPL_LIBRARY)
  target_link_libraries(swarmsim_peers PRIVATE ${SWARMSIM_OMPL_LIBRARY})
  target_compile_definitions(swarmsim_peers PUBLIC SWARMSIM_HAVE_OMPL)
endif()

# planners: the registry (make_algorithm, the name lists), above plan and peers; everything that
# picks a planner by name links this.
add_library(swarmsim_planners
  planners/registry.cpp
)
target_link_libraries(swarmsim_planners PUBLIC swarmsim_core swarmsim_peers)
target_compile_options(swarmsim_planners PRIVATE -Wall -Wextra)

# record: off-screen video and posters of a flight, on top of model + fly: it renders the model a
# flight flies and finds the drones in it by the model's names (drone_name and ModelPtr, from
# model/mjcf.h), so it links swarmsim_fly, the library that compiles model/. OSMesa is loaded at
# run time (dlopen), so swarmsim builds and flies without it; `fly --video` then says how to
# install it.
find_package(mujoco 2.2 REQUIRED)
add_library(swarmsim_record
  record/camera_framing.cpp
  record/ffmpeg_pipe.cpp
  record/markers.cpp
  record/offscreen_context.cpp
  record/record_options.cpp
  record/recorder.cpp
  record/renderer.cpp
  record/renderer_decorations.cpp
  record/renderer_text.cpp
  record/side_by_side.cpp
  record/trails.cpp
  record/video_encoder.cpp
)
target_link_libraries(swarmsim_record PUBLIC swarmsim_fly mujoco::mujoco PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(swarmsim_record PRIVATE -Wall -Wextra)
find_library(SWARMSIM_OSMESA_LIBRARY NAMES OSMesa)

# experiment: the paper's Monte-Carlo comparison on top of plan (swarmsim bench), validation,
# campaigns and their scheduler (one worker pool for all three; the campaign's transports).
add_library(swarmsim_experiment
  experiment/campaign_figures.cpp
  experiment/campaign_jobs.cpp
  experiment/campaign_log.cpp
  experiment/campaign_manifest.cpp
  experiment/campaign_readback.cpp
  experiment/campaign_results.cpp
  experiment/campaign_run.cpp
  experiment/campaign_spec.cpp
  experiment/campaign_store.cpp
  experiment/campaign_summary.cpp
  experiment/campaign_tally.cpp
  experiment/campaign_time_left.cpp
  experiment/csv_output.cpp
  experiment/figures.cpp
  experiment/gnuplot.cpp
  experiment/local_transport.cpp
  experiment/protocol.cpp
  experiment/rank_messages.cpp
  experiment/scheduler.cpp
  experiment/segment_check.cpp
  experiment/statistics.cpp
  experiment/summary.cpp
  experiment/tables.cpp
  experiment/validation.cpp
  experiment/worker_pool.cpp
)
target_link_libraries(swarmsim_experiment PUBLIC swarmsim_planners swarmsim_fly Threads::Threads)
target_compile_options(swarmsim_experiment PRIVATE -Wall -Wextra)
# The campaign's ranks (experiment/ranks.h): under mpirun/srun with OpenMPI from Debian
# (experiment/mpi_ranks.cpp, the one file that calls MPI); without MPI, one rank on local
# threads (experiment/single_rank.cpp).
find_package(MPI QUIET COMPONENTS CXX)
option(SWARMSIM_WITH_MPI "campaign on MPI ranks (mpirun -n K swarmsim campaign ...)" ${MPI_CXX_FOUND})
if(SWARMSIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(swarmsim_experiment PRIVATE experiment/mpi_ranks.cpp)
  target_link_libraries(swarmsim_experiment PRIVATE MPI::MPI_CXX)
else()
  target_sources(swarmsim_experiment PRIVATE experiment/single_rank.cpp)
endif()

# model + fly: the MuJoCo scene of a plan (MJCF from models/quadrotor.xml, embedded at build
# time) and the physics-in-the-loop flight with its logs and verdict.
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann 1.4 REQUIRED)  # the flight's nearest-drone lists (libnanoflann-dev)
set(SWARMSIM_QUADROTOR_MODEL ${PROJECT_SOURCE_DIR}/models/quadrotor.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SWARMSIM_QUADROTOR_MODEL})
file(READ ${SWARMSIM_QUADROTOR_MODEL} SWARMSIM_QUADROTOR_XML)
configure_file(model/quadrotor_template.cpp.in model/quadrotor_template.cpp @ONLY)
add_library(swarmsim_fly
  model/mjcf.cpp
  model/quadrotor_body.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/model/quadrotor_template.cpp
  fly/airframe_limits.cpp
  fly/atmosphere.cpp
  fly/disturbance.cpp
  fly/estimator.cpp
  fly/external_control.cpp
  fly/flight.cpp
  fly/flight_contacts.cpp
  fly/flight_control.cpp
  fly/flight_log.cpp
  fly/flight_loop.cpp
  fly/flight_parts.cpp
  fly/flight_monitor.cpp
  fly/flight_setup.cpp
  fly/flight_verdict.cpp
  fly/fluid_drag.cpp
  fly/metrics.cpp
  fly/step_pool.cpp
  fly/tracker.cpp
  fly/turbulence.cpp
)
target_link_libraries(swarmsim_fly PUBLIC swarmsim_core mujoco::mujoco Eigen3::Eigen
                      PRIVATE nanoflann::nanoflann)
target_compile_options(swarmsim_fly PRIVATE -Wall -Wextra)

add_executable(swarmsim
  cli/main.cpp
  cli/args.cpp
  cli/scene_options.cpp
  cli/cmd_plan.cpp
  cli/cmd_fly.cpp
  cli/cmd_compare.cpp
  cli/cmd_bench.cpp
  cli/cmd_validate.cpp
  cli/cmd_scene.cpp
  cli/cmd_campaign.cpp
)
target_link_libraries(swarmsim PRIVATE swarmsim_planners swarmsim_fly swarmsim_record swarmsim_experiment)
target_compile_options(swarmsim PRIVATE -Wall -Wextra)
