cmake_minimum_required(VERSION 3.22)
project(swarmsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

option(SWARMSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWARMSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SWARMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMSIM_FUZZ "Build only the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

if(SWARMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting malloc's alignment under ASan (__SANITIZE_ADDRESS__) and frees with its
  # own header, while the system's libpagmo (built without ASan) allocated with plain malloc:
  # keep our translation units on the library's convention.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# Every dependency is a Debian package (scripts/deps.sh installs them).
find_package(tomlplusplus 3.3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

if(SWARMSIM_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

include(GNUInstallDirs)
# The Python module (python/, docs/python.md) is found first: it links the project's static
# libraries into a shared module, so they are compiled as position-independent code when it is on.
include(cmake/python.cmake)
add_subdirectory(src)
# cmake --install: the command, its data, docs, man page and the CMake package (README, Install).
include(cmake/install.cmake)
# One line per optional feature: on, or off with the package to install.
include(cmake/features.cmake)

if(SWARMSIM_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SWARMSIM_WITH_PYTHON)
  add_subdirectory(python)  # After the tests: it registers python_tests with ctest.
endif()

if(SWARMSIM_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(bench)
endif()
