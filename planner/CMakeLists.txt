# graspsim::planner — model, kinematics, scenes, collision world, grasp analysis, planners.
add_library(graspsim_planner SHARED
  core/yaml_reader.cpp
  core/text_file.cpp
  core/arguments.cpp
  core/termination.cpp
  geometry/mesh.cpp
  geometry/shape.cpp
  robot/robot_model.cpp
  robot/urdf_loader.cpp
  robot/kinematics.cpp
  robot/robot.cpp
  scene/scene.cpp
  collision/collision_world.cpp
  plan/plan.cpp
  plan/plan_check.cpp
  plan/plan_validation.cpp
  motion/tree.cpp
  grasp/approach_sphere.cpp
  grasp/wrench_space.cpp
  grasp/object_wrench_space.cpp
  grasp/contact_quality.cpp
  grasp/hand_closing.cpp
  grasp/contact_patch.cpp
  grasp/grasp_evaluation.cpp
  grasp/grasp_force_lp.cpp
  grasp/lift_criterion.cpp
  grasp/bimanual_evaluation.cpp
  grasp/approach.cpp
  motion/motion_validator.cpp
  motion/path_pruning.cpp
  motion/simultaneous_motion.cpp
  planners/grasp_rrt.cpp
  planners/plan_request.cpp
  planners/plan_record.cpp
  planners/planning_arm.cpp
  planners/bimanual_grasp_rrt.cpp
  motion/ik.cpp
  motion/rrt_connect.cpp
  motion/reachability.cpp
  grasp/grasp_planner.cpp
  planners/baseline_common.cpp
  planners/stepwise_rrt.cpp
  planners/ik_rrt.cpp
  control/retime.cpp
  control/cartesian.cpp
  control/lift_motion.cpp
)
add_library(graspsim::planner ALIAS graspsim_planner)
set_target_properties(graspsim_planner PROPERTIES EXPORT_NAME planner OUTPUT_NAME graspsim_planner
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(graspsim_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/graspsim>)
# The bimanual planner runs its two searches on std::jthreads.
find_package(Threads REQUIRED)
target_link_libraries(graspsim_planner
  PUBLIC Eigen3::Eigen
  PRIVATE Threads::Threads PkgConfig::BULLET64 urdfdom::urdfdom_model assimp::assimp yaml-cpp Qhull::qhull_r nanoflann::nanoflann
          nlohmann_json::nlohmann_json GLPK::glpk)
# core/yaml_reader.h (yaml-cpp) is used only inside the library: not installed.

install(TARGETS graspsim_planner EXPORT graspsimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspsim
        FILES_MATCHING PATTERN "*.h" PATTERN "yaml_reader.h" EXCLUDE)
