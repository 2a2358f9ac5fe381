cmake_minimum_required(VERSION 3.20)
project(graspsim VERSION 0.1.0 DESCRIPTION "Simultaneous grasp and motion planning testbed" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASPSIM_BUILD_TESTS "Build the test suite" ON)
option(GRASPSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(GRASPSIM_SANITIZE "" CACHE STRING
    "Sanitizers: ON (= address,undefined), or a list such as address,undefined, undefined or thread; empty for none. \
With undefined, float-cast-overflow is added (GCC leaves it out of undefined)")

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRASPSIM_SANITIZE)
  if(GRASPSIM_SANITIZE STREQUAL "ON" OR GRASPSIM_SANITIZE STREQUAL "TRUE")
    set(_sanitizers "address,undefined")
  else()
    set(_sanitizers "${GRASPSIM_SANITIZE}")
  endif()
  # A double converted to an integer it does not fit (a plan's 1e300 read as a count, inf hold
  # seconds as steps) is undefined behaviour that GCC's -fsanitize=undefined does not check.
  if(_sanitizers MATCHES "undefined" AND NOT _sanitizers MATCHES "float-cast-overflow")
    string(APPEND _sanitizers ",float-cast-overflow")
  endif()
  message(STATUS "graspsim: sanitizers ${_sanitizers}")
  add_compile_options(-fsanitize=${_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${_sanitizers})
endif()

include(GNUInstallDirs)
# Shared libraries: their private dependencies (Bullet, urdfdom, assimp, qhull, yaml-cpp) stay private.
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")

find_package(PkgConfig REQUIRED)
# Bullet's double-precision build project-wide: the float build misjudges finger-sized
# distances by millimetres. The define BT_USE_DOUBLE_PRECISION comes with the target.
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Qhull REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
# GLPK solves the lift criterion's grasp force LP (planner/grasp/grasp_force_lp.h). 4.61 is the
# first release with a per-thread environment (the bimanual planner scores on two threads).
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(GLPK 4.61 REQUIRED)

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(tools)

# Python bindings (tools/python): on when pybind11 (pybind11-dev), the Python headers
# (python3-dev) and numpy (python3-numpy) are there. Debian's interpreter by default: a python3
# earlier on PATH (pyenv, a venv) lacks Debian's numpy and pybind11.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter (bindings and tests)")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
set(_graspsim_python_default OFF)
if(Python3_Interpreter_FOUND AND Python3_Development.Module_FOUND AND Python3_NumPy_FOUND)
  # Only with that Python found: pybind11 would otherwise look for one itself, and fail hard.
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(_graspsim_python_default ON)
  endif()
endif()
option(GRASPSIM_PYTHON "Build the Python bindings (needs pybind11-dev, python3-dev, python3-numpy)" ${_graspsim_python_default})
if(GRASPSIM_PYTHON)
  if(NOT _graspsim_python_default)
    message(FATAL_ERROR "GRASPSIM_PYTHON is on, but pybind11, the Python headers or numpy for ${Python3_EXECUTABLE} were not found")
  endif()
  add_subdirectory(tools/python)
elseif(_graspsim_python_default)
  message(STATUS "graspsim: Python bindings off (GRASPSIM_PYTHON=OFF)")
else()
  message(STATUS "graspsim: Python bindings off (pybind11-dev, python3-dev and python3-numpy for ${Python3_EXECUTABLE} not all found)")
endif()

if(GRASPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install and export: find_package(graspsim) gives graspsim::planner and graspsim::sim.
include(CMakePackageConfigHelpers)
install(EXPORT graspsimTargets NAMESPACE graspsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspsim)
configure_package_config_file(cmake/graspsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/graspsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspsim)
install(DIRECTORY robots scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/graspsim PATTERN "README.md" EXCLUDE)
