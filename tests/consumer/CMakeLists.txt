# A downstream project: finds an installed graspsim and uses both libraries.
cmake_minimum_required(VERSION 3.20)
project(graspsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(graspsim 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE graspsim::planner graspsim::sim)
