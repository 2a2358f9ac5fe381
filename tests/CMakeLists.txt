# Tests: unit (fast, per module), render, physics, e2e (the graspsim program on real files),
# consumer (install + find_package). Data paths come in through GRASPSIM_SOURCE_DIR.
find_package(GTest REQUIRED)
include(GoogleTest)

# One gtest executable per label; each test becomes its own ctest entry. The longest test takes
# about 15 s: a 300 s limit turns a hang into one failed test instead of a stalled suite.
function(graspsim_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE graspsim::planner graspsim::sim GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS ${label} TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endfunction()

graspsim_add_gtest(unit_tests unit
  unit/mesh_test.cpp
  unit/kinematics_test.cpp
  unit/robot_test.cpp
  unit/scene_test.cpp
  unit/collision_test.cpp
  unit/retime_test.cpp
  unit/plan_test.cpp
  unit/grasp_test.cpp
  unit/grasp_rrt_test.cpp
  unit/wrench_space_test.cpp
  unit/grasp_force_lp_test.cpp
  unit/lift_criterion_test.cpp
  unit/baselines_test.cpp
  unit/fuzz_test.cpp
  unit/input_test.cpp
)
# The bimanual planner (label bimanual). It needs only the planner library, so that
# tools/test-tsan can build it alone under ThreadSanitizer.
add_executable(bimanual_tests unit/bimanual_test.cpp)
target_link_libraries(bimanual_tests PRIVATE graspsim::planner GTest::gtest_main)
target_compile_definitions(bimanual_tests PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bimanual_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS bimanual TIMEOUT 300 DISCOVERY_TIMEOUT 60)
# Off-screen rendering (OSMesa) and physics validation (Bullet dynamics) run alone with
# ctest -L render / -L physics.
graspsim_add_gtest(render_tests render unit/render_test.cpp)
graspsim_add_gtest(physics_tests physics
  physics/basic_physics_test.cpp
  physics/decomposition_test.cpp
  physics/tracking_test.cpp
  physics/lift_test.cpp
  physics/bimanual_lift_test.cpp
  physics/state_test.cpp
  physics/panda_lift_test.cpp
  physics/bullet_parts_test.cpp
)
# bullet_parts_test.cpp checks the simulator's Bullet subclasses against Bullet's own classes.
target_link_libraries(physics_tests PRIVATE PkgConfig::BULLET64)
# The fuzz pass mutates plan files as JSON.
target_link_libraries(unit_tests PRIVATE nlohmann_json::nlohmann_json)
# Writes the hand-made bimanual plan in tests/physics/data (run by hand; not a test).
add_executable(make_bimanual_plan physics/make_bimanual_plan.cpp)
target_link_libraries(make_bimanual_plan PRIVATE graspsim::planner graspsim::sim GTest::gtest)
target_compile_definitions(make_bimanual_plan PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(e2e_tests e2e/cli_test.cpp e2e/baselines_cli_test.cpp)
target_link_libraries(e2e_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(e2e_tests PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRASPSIM_EXE="$<TARGET_FILE:graspsim>")
add_dependencies(e2e_tests graspsim)
gtest_discover_tests(e2e_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS e2e TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# tools/campaign and tools/report (label campaign): local pool, GNU parallel, Slurm, the page.
add_subdirectory(campaign)

# Benchmarks cannot rot: each runs once, minimally, as a smoke test.
if(GRASPSIM_BUILD_BENCH)
  add_test(NAME bench_collision_smoke COMMAND bench_collision --benchmark_min_time=0.001 --benchmark_repetitions=1)
  add_test(NAME bench_wrench_space_smoke COMMAND bench_wrench_space --benchmark_min_time=0.001 --benchmark_repetitions=1)
  add_test(NAME bench_render_smoke COMMAND bench_render --benchmark_min_time=0.001 --benchmark_repetitions=1)
  add_test(NAME bench_sim_smoke COMMAND bench_sim --benchmark_min_time=0.001 --benchmark_repetitions=1)
  set_tests_properties(bench_collision_smoke bench_wrench_space_smoke bench_render_smoke bench_sim_smoke PROPERTIES LABELS bench)
  if(TARGET bench_ompl_anchor)
    add_test(NAME bench_ompl_anchor_smoke COMMAND bench_ompl_anchor --runs 1 --timeout 5 --grasps 15)
    set_tests_properties(bench_ompl_anchor_smoke PROPERTIES LABELS bench)
  endif()
endif()

# The Python bindings (tools/python), one ctest entry per pytest file, against the graspsim
# program of this build (label python).
if(GRASPSIM_PYTHON)
  file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_file ${_python_tests})
    get_filename_component(_name ${_file} NAME_WE)
    add_test(NAME python_${_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${_name} PROPERTIES LABELS python TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/tools/python;GRASPSIM_EXE=$<TARGET_FILE:graspsim>;PYTHONDONTWRITEBYTECODE=1;\
GRASPSIM_BUILD_DIR=${PROJECT_BINARY_DIR};GRASPSIM_PYTHON_INSTALL_DIR=${GRASPSIM_PYTHON_INSTALL_DIR};GRASPSIM_CMAKE=${CMAKE_COMMAND}")
  endforeach()
else()
  add_test(NAME python_bindings_skipped COMMAND sh -c "echo 'GRASPSIM_PYTHON is off (set by hand, or pybind11-dev, python3-dev, python3-numpy not found): the Python tests are skipped'; exit 77")
  set_tests_properties(python_bindings_skipped PROPERTIES LABELS python SKIP_RETURN_CODE 77)
endif()

# The committed robot model and scene meshes are what their generators write now.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME generated_armar3_urdf_is_current COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/generate-armar3-urdf --check)
  add_test(NAME generated_panda_like_urdf_is_current COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/generate-panda-like-urdf --check)
  add_test(NAME generated_scene_meshes_are_current COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/generate-scene-meshes --check)
  set_tests_properties(generated_armar3_urdf_is_current generated_panda_like_urdf_is_current generated_scene_meshes_are_current
                       PROPERTIES LABELS data)
endif()

# find_package(graspsim) from a downstream project: install into a scratch prefix, then
# configure, build and run a tiny consumer against it.
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_test -DREPO_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES LABELS integration TIMEOUT 300)
