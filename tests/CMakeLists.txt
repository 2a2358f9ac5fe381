# Tests: unit (fast, per module), e2e (the graspsim program on real files), consumer (install +
# find_package). Data paths come in through GRASPSIM_SOURCE_DIR.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(unit_tests
  unit/mesh_test.cpp
  unit/kinematics_test.cpp
  unit/robot_test.cpp
  unit/scene_test.cpp
  unit/collision_test.cpp
  unit/retime_test.cpp
)
target_link_libraries(unit_tests PRIVATE graspsim::planner graspsim::sim GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(unit_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
