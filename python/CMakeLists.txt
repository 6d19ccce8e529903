# The Python package rbfnav: the compiled module rbfnav._core (pybind11)
# and the pure-Python part (python/rbfnav/*.py), assembled in
# ${CMAKE_BINARY_DIR}/python/rbfnav so that PYTHONPATH=build/python imports
# it from the build tree (the tests do); `cmake --install` and
# `pip install .` place the same files.
# NO_EXTRAS: no link-time optimization (GCC 12 warns falsely under it, and
# the engine is a static library built without it) and no stripping.
pybind11_add_module(rbfnav_python MODULE NO_EXTRAS
  src/module.cpp
  src/bind_errors.cpp
  src/bind_maps.cpp
  src/bind_network.cpp
  src/bind_training.cpp
  src/bind_environment.cpp)
set(RBFNAV_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/python/rbfnav")
set_target_properties(rbfnav_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${RBFNAV_PYTHON_PACKAGE_DIR}")
target_compile_definitions(rbfnav_python PRIVATE
  RBFNAV_DEFAULT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
  RBFNAV_DEFAULT_SHARED_MAPS_DIR="${RBFNAV_SHARED_MAPS_DIR}")
target_link_libraries(rbfnav_python PRIVATE rbfnav::experiments rbfnav_warnings)

file(GLOB RBFNAV_PYTHON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rbfnav/*.py")
foreach(source ${RBFNAV_PYTHON_SOURCES})
  get_filename_component(name "${source}" NAME)
  configure_file("${source}" "${RBFNAV_PYTHON_PACKAGE_DIR}/${name}" COPYONLY)
endforeach()

# Installed under the prefix where Debian's python3 finds packages
# (/usr/local/lib/python3.11/dist-packages for the default prefix), unless
# RBFNAV_PYTHON_INSTALL_DIR says otherwise.
set(RBFNAV_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "where cmake --install puts the rbfnav package, relative to the prefix")
install(TARGETS rbfnav_python LIBRARY DESTINATION "${RBFNAV_PYTHON_INSTALL_DIR}/rbfnav" COMPONENT python)
install(FILES ${RBFNAV_PYTHON_SOURCES} DESTINATION "${RBFNAV_PYTHON_INSTALL_DIR}/rbfnav" COMPONENT python)
# The shipped maps beside the package, so that short names (env1, ...) load
# wherever it is installed (__init__.py looks there first).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/maps/" DESTINATION "${RBFNAV_PYTHON_INSTALL_DIR}/rbfnav/maps" COMPONENT python
        FILES_MATCHING PATTERN "*.map" PATTERN "*.yaml" PATTERN "*.pgm" PATTERN "*.png" PATTERN "*.scen")
