# A program that embeds the swarmsim planner through its installed CMake package:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
#   build-embed/embed PREFIX/share/swarmsim/scenes/paper.toml
cmake_minimum_required(VERSION 3.22)
project(swarmsim_embed LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(swarmsim 0.1 REQUIRED)

add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE swarmsim::core)
