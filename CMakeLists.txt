cmake_minimum_required(VERSION 3.20)
project(ccbn VERSION 0.1.0 LANGUAGES C CXX)

# Capacity-constrained blue-noise sampling on surfaces.
# Targets, arrows one way:
#   ccbn_core (no GL)  <-  ccbn_render (GL 3.3, no GL library)  <-  ccbn_scene (core -> scenes)
#   ccbn_headless (render + OSMesa)  <-  ccbn (command line)
#   ccbn-viewer (render + scene + GLFW + ImGui + libGL)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The core also goes into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
# All executables side by side: the viewer finds the command line next to it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CCBN_BUILD_TESTS "Build the test suite" ON)
option(CCBN_BUILD_VIEWER "Build the GLFW/ImGui viewer" ON)
option(CCBN_BUILD_PYTHON "Build the Python module when pybind11 and the Python headers are found" ON)
set(CCBN_SANITIZE "" CACHE STRING "Sanitizers for every target: '', 'address,undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party/cmake)
include(CcbnWarnings)
include(CcbnSanitizers)
include(CcbnDependencies)

add_subdirectory(src/core)
add_subdirectory(src/render)
add_subdirectory(src/scene)
add_subdirectory(src/report)
add_subdirectory(src/headless)
add_subdirectory(src/live)
add_subdirectory(src/cli)
if(CCBN_BUILD_VIEWER)
  add_subdirectory(src/viewer)
endif()
# (Not under sanitizers: an instrumented module cannot load into Debian's python3.)
if(CCBN_BUILD_PYTHON AND TARGET pybind11::module AND NOT CCBN_SANITIZE)
  add_subdirectory(src/python)
endif()

if(CCBN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
