# graspsim::sim — replaying plans in Bullet dynamics, controllers, rendering.
# Off-screen rendering (render/): OSMesa (llvmpipe) exports the GL entry points itself; PNG via libpng.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(graspsim_sim SHARED
  dynamics/mass_properties.cpp
  dynamics/convex_decomposition.cpp
  dynamics/decomposition_cache.cpp
  dynamics/hull_shape.cpp
  dynamics/joint_limit.cpp
  dynamics/joint_motor.cpp
  dynamics/joint_space_inertia.cpp
  dynamics/simulation.cpp
  dynamics/lift_frames.cpp
  dynamics/lift_trial.cpp
  dynamics/motor_row_solver.cpp
  render/camera.cpp
  render/draw_list.cpp
  render/image.cpp
  render/plan_overlays.cpp
  render/plan_picture.cpp
  render/renderer.cpp
)
add_library(graspsim::sim ALIAS graspsim_sim)
set_target_properties(graspsim_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME graspsim_sim
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(graspsim_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/graspsim/sim>)
target_link_libraries(graspsim_sim PUBLIC graspsim_planner Eigen3::Eigen PRIVATE PkgConfig::BULLET64 nlohmann_json::nlohmann_json)
target_link_libraries(graspsim_sim PRIVATE PkgConfig::OSMESA PNG::PNG)

install(TARGETS graspsim_sim EXPORT graspsimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspsim/sim FILES_MATCHING PATTERN "*.h")
