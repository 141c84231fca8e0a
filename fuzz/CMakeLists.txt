# libFuzzer targets (clang only): configure with CXX=clang++ -DSWARMSIM_FUZZ=ON (scripts/fuzz.sh).
# toml++ is compiled header-only here so that its parser is instrumented too. Its internal
# assertions are off, as in Debian's gcc-built libtomlplusplus (where TOML_ASSUME expands to
# nothing): some of them are preconditions the parser itself reports as syntax errors right
# after (found by this fuzzer: "[/[drone]]", tests/fuzz_regressions/).
set(fuzz_core
  ${PROJECT_SOURCE_DIR}/src/common/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/src/common/file_safe.cpp
  ${PROJECT_SOURCE_DIR}/src/common/text_file.cpp
  ${PROJECT_SOURCE_DIR}/src/common/utf8.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/planner_settings.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_validation.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/toml_lexer.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/paths_io.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/feasibility.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/cost.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/reference.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/schedule.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/segment_index.cpp
  ${PROJECT_SOURCE_DIR}/src/plan/swarm_planner.cpp
)
foreach(name scene_fuzzer paths_fuzzer)
  add_executable(${name} ${name}.cpp ${fuzz_core})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  get_target_property(toml_inc tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(${name} SYSTEM PRIVATE ${toml_inc})
  target_compile_definitions(${name} PRIVATE TOML_HEADER_ONLY=1
                             SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A function-like macro: CMake's compile definitions cannot carry it, an option can.
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1
                         "-DTOML_ASSERT(expr)=static_assert(true)")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
endforeach()
