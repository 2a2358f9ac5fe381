# The Python bindings (issue 20): the package graspsim (graspsim/__init__.py) around the
# extension module graspsim._graspsim (graspsim_module.cpp, pybind11). In the build tree the
# package is assembled in build/tools/python/graspsim: PYTHONPATH=build/tools/python.
pybind11_add_module(graspsim_python MODULE graspsim_module.cpp)
set_target_properties(graspsim_python PROPERTIES OUTPUT_NAME _graspsim
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/graspsim)
target_link_libraries(graspsim_python PRIVATE graspsim::planner graspsim::sim)
# The package's Python files beside the module (copied again whenever they change).
configure_file(graspsim/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/graspsim/__init__.py COPYONLY)

# Installed into the Python path of the prefix: Debian's python3 reads
# <prefix>/lib/python3.X/dist-packages for /usr/local, /usr/lib/python3/dist-packages for /usr;
# other interpreters <prefix>/lib/python3.X/site-packages. For any other prefix, put that
# directory on PYTHONPATH.
if(NOT GRASPSIM_PYTHON_INSTALL_DIR)
  set(_pyver "python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr" AND Python3_SITEARCH MATCHES "^/usr/")
    string(REGEX REPLACE "^/usr/" "" _pydir "${Python3_SITEARCH}")
  elseif(Python3_SITEARCH MATCHES "dist-packages")
    set(_pydir "lib/${_pyver}/dist-packages")
  else()
    set(_pydir "lib/${_pyver}/site-packages")
  endif()
  set(GRASPSIM_PYTHON_INSTALL_DIR "${_pydir}" CACHE STRING "Where cmake --install puts the graspsim package (relative: to the prefix)")
endif()
message(STATUS "graspsim: Python bindings for ${Python3_EXECUTABLE}, installed into <prefix>/${GRASPSIM_PYTHON_INSTALL_DIR}")
# The module finds the installed libraries relative to itself, so that the package works from
# any prefix (cmake --install --prefix P), not only the one configured.
file(RELATIVE_PATH _libdir_from_module "/prefix/${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(graspsim_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_libdir_from_module};${CMAKE_INSTALL_FULL_LIBDIR}")
install(TARGETS graspsim_python LIBRARY DESTINATION ${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim)
install(FILES graspsim/__init__.py DESTINATION ${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim)
