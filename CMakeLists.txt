cmake_minimum_required(VERSION 3.25)
project(rbfnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RBFNAV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RBFNAV_BUILD_APPS "Build the rbfnav program" ON)
option(RBFNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RBFNAV_WITH_MPI "rbfnav sweep across machines with MPI (OpenMPI: libopenmpi-dev, openmpi-bin)" OFF)
option(RBFNAV_TSAN "Build with ThreadSanitizer (scripts/tsan.sh: the parallel tests, TBB's hand-offs suppressed)" OFF)
option(RBFNAV_FUZZ "Build the libFuzzer targets of every reader (clang only; with ASan + UBSan; scripts/fuzz.sh)" OFF)
set(RBFNAV_WITH_PYTHON AUTO CACHE STRING
    "The Python module (pybind11-dev, python3-dev, python3-numpy): ON, OFF, or AUTO (on where pybind11 is found, off in sanitizer and fuzz builds)")
# Debian's interpreter by default: its python3-numpy and python3-pytest are
# where it looks (another python3 first on PATH, pyenv's say, lacks them).
if(EXISTS /usr/bin/python3)
  set(RBFNAV_PYTHON_DEFAULT /usr/bin/python3)
else()
  find_program(RBFNAV_PYTHON_DEFAULT python3)
endif()
set(RBFNAV_PYTHON "${RBFNAV_PYTHON_DEFAULT}" CACHE FILEPATH "the Python the module is built for and tested with")

find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
# cairo ships no CMake package: pkg-config finds it (libcairo2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# The team's benchmark maps (MovingAI, ROS); tests that need them skip when
# the folder is missing.
set(RBFNAV_SHARED_MAPS_DIR "${PROJECT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "folder of the MovingAI (movingai/) and ROS (ros/) benchmark maps")

# Warnings and sanitizers are applied per target through this interface
# library, never at directory scope, so a parent project is not affected.
add_library(rbfnav_warnings INTERFACE)
target_compile_options(rbfnav_warnings INTERFACE -Wall -Wextra)
if(RBFNAV_SANITIZE)
  # float-cast-overflow: a floating-point value cast to an integer type that
  # cannot hold it (NaN included); GCC's "undefined" leaves it out.
  target_compile_options(rbfnav_warnings INTERFACE
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rbfnav_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
if(RBFNAV_TSAN)
  target_compile_options(rbfnav_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(rbfnav_warnings INTERFACE -fsanitize=thread)
endif()
if(RBFNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RBFNAV_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every rbfnav target; ASan + UBSan, each report
  # fatal, so the fuzzer sees it as a crash.
  target_compile_options(rbfnav_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rbfnav_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

add_subdirectory(kernels)
add_subdirectory(engine)
if(RBFNAV_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
endif()
if(RBFNAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
set(RBFNAV_PYTHON_BUILT OFF)
if(RBFNAV_WITH_PYTHON STREQUAL "AUTO" AND (RBFNAV_SANITIZE OR RBFNAV_TSAN OR RBFNAV_FUZZ))
  message(STATUS "rbfnav: no Python module in a sanitizer or fuzz build")
elseif(RBFNAV_WITH_PYTHON)  # ON or AUTO
  set(Python_EXECUTABLE "${RBFNAV_PYTHON}")
  set(PYBIND11_FINDPYTHON ON)
  if(RBFNAV_WITH_PYTHON STREQUAL "AUTO")
    find_package(pybind11 2.10 CONFIG QUIET)
  else()
    find_package(pybind11 2.10 CONFIG REQUIRED)
  endif()
  if(pybind11_FOUND)
    include(GNUInstallDirs)
    add_subdirectory(python)
    set(RBFNAV_PYTHON_BUILT ON)
  else()
    message(STATUS "rbfnav: no Python module (pybind11 not found: scripts/setup.sh installs pybind11-dev)")
  endif()
endif()
if(RBFNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
option(RBFNAV_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
if(RBFNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/rbfnavInstall.cmake)
