add_executable(planner_benchmark planner_benchmark.cpp)
target_link_libraries(planner_benchmark PRIVATE swarmsim_planners benchmark::benchmark)
target_compile_definitions(planner_benchmark PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE swarmsim_fly swarmsim_record benchmark::benchmark)
target_compile_definitions(render_benchmark PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(flight_benchmark flight_benchmark.cpp)
target_link_libraries(flight_benchmark PRIVATE swarmsim_fly benchmark::benchmark)
target_compile_definitions(flight_benchmark PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
