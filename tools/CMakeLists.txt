# The graspsim command-line program and the benchmarks.
add_executable(graspsim
  graspsim/main.cpp
  graspsim/cli_util.cpp
  graspsim/cmd_info.cpp
  graspsim/cmd_kinematics.cpp
  graspsim/cmd_check.cpp
  graspsim/cmd_render.cpp
  graspsim/cmd_plan.cpp
  graspsim/cmd_validate.cpp
  graspsim/cmd_bench.cpp
  graspsim/cmd_quality.cpp
  graspsim/cmd_simulate.cpp
  graspsim/cmd_run.cpp
  graspsim/replay_frames.cpp
  graspsim/bimanual_cli.cpp
  graspsim/cmd_grasps.cpp
  graspsim/cmd_reachability.cpp
  graspsim/baseline_cli.cpp
  graspsim/bench_table2.cpp
  graspsim/ompl_log.cpp
)
target_compile_definitions(graspsim PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspsim PRIVATE graspsim::planner graspsim::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS graspsim EXPORT graspsimTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(GRASPSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_collision bench/bench_collision.cpp)
  target_link_libraries(bench_collision PRIVATE graspsim::planner benchmark::benchmark)
  target_compile_definitions(bench_collision PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(bench_wrench_space bench/bench_wrench_space.cpp)
  target_link_libraries(bench_wrench_space PRIVATE graspsim::planner benchmark::benchmark benchmark::benchmark_main)
  add_executable(bench_render bench/bench_render.cpp)
  target_link_libraries(bench_render PRIVATE graspsim::planner graspsim::sim benchmark::benchmark)
  target_compile_definitions(bench_render PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE graspsim::planner graspsim::sim benchmark::benchmark)
  target_compile_definitions(bench_sim PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # OMPL (Debian libompl-dev) is optional: only this comparison program needs it.
  find_package(ompl QUIET)
  if(OMPL_FOUND)
    # OMPL_LIBRARIES also names the boost serialization/filesystem development libraries, which
    # Debian's libompl-dev does not pull in; libompl itself links them, so it alone is enough.
    list(GET OMPL_LIBRARIES 0 GRASPSIM_OMPL_LIBRARY)
    add_executable(bench_ompl_anchor bench/bench_ompl_anchor.cpp)
    target_include_directories(bench_ompl_anchor SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(bench_ompl_anchor PRIVATE graspsim::planner CLI11::CLI11 ${GRASPSIM_OMPL_LIBRARY})
    target_compile_definitions(bench_ompl_anchor PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  else()
    message(STATUS "OMPL not found: bench_ompl_anchor (our RRT-Connect against OMPL's) is not built")
  endif()
endif()
