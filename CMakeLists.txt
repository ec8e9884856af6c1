# planedem: a LAMMPS plugin for 2D plane-contact DEM with cohesion.
# Configure through tools/setup.sh, which builds LAMMPS and passes its locations:
#   -DLAMMPS_SOURCE_DIR=<lammps>/src  -DLAMMPS_BINARY_DIR=<lammps build>
cmake_minimum_required(VERSION 3.16)
project(planedem VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed; use tools/setup.sh or a build folder.")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

option(PLANEDEM_BUILD_TESTS "Build the GoogleTest suites" ON)
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree src/ folder (headers of the pair style)")
set(LAMMPS_BINARY_DIR "" CACHE PATH "LAMMPS build folder with liblammps.so and lmp")

# --- contact-law core: header-only, no LAMMPS
add_library(planedem_core INTERFACE)
target_include_directories(planedem_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
# sqrt without the errno branch: the law never reads errno, and the root finding is on its hot path
target_compile_options(planedem_core INTERFACE -fno-math-errno)

# --- what the tests, the fuzz drivers and the benchmarks share (support/README.md): the law's
# independent references, the N-element law, the test driver of one contact
add_library(planedem_support INTERFACE)
target_include_directories(planedem_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(planedem_support INTERFACE planedem_core)

# --- core-only benchmark: exact integration against N-point quadrature (bench/quadrature.py,
# docs/quadrature.md); not a test
add_executable(quadrature_bench bench/quadrature_bench.cpp)
target_link_libraries(quadrature_bench PRIVATE planedem_support)

# --- the LAMMPS plugin
set(PLANEDEM_HAVE_LAMMPS OFF)
if(LAMMPS_SOURCE_DIR AND LAMMPS_BINARY_DIR)
  if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/pair.h)
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} has no pair.h")
  endif()
  # looked up again whenever LAMMPS_BINARY_DIR changes (a new LAMMPS build after a change of
  # cmake/lammps.conf): a cached result would link the plugin to the old liblammps.so
  if(NOT "${PLANEDEM_LAMMPS_LIBRARY_DIR}" STREQUAL "${LAMMPS_BINARY_DIR}")
    unset(LAMMPS_LIBRARY CACHE)
  endif()
  find_library(LAMMPS_LIBRARY NAMES lammps PATHS ${LAMMPS_BINARY_DIR} NO_DEFAULT_PATH REQUIRED)
  set(PLANEDEM_LAMMPS_LIBRARY_DIR "${LAMMPS_BINARY_DIR}" CACHE INTERNAL "")
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(PLANEDEM_HAVE_LAMMPS ON)

  add_library(lammps_interface INTERFACE)
  target_include_directories(lammps_interface INTERFACE ${LAMMPS_SOURCE_DIR})
  # same integer sizes as the LAMMPS build: read them from cmake/lammps.conf
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/lammps.conf conf_options
       REGEX "^LAMMPS_CMAKE_OPTIONS=")
  string(REGEX MATCH "-DLAMMPS_SIZES=([a-z]+)" _ "${conf_options}")
  if(NOT CMAKE_MATCH_1)
    set(CMAKE_MATCH_1 smallbig)    # LAMMPS's default
  endif()
  string(TOUPPER "LAMMPS_${CMAKE_MATCH_1}" lammps_sizes_define)
  message(STATUS "planedem: LAMMPS integer sizes ${lammps_sizes_define}")
  target_compile_definitions(lammps_interface INTERFACE ${lammps_sizes_define})
  target_link_libraries(lammps_interface INTERFACE ${LAMMPS_LIBRARY} MPI::MPI_CXX)

  add_library(planedemplugin MODULE
    src/lammps/planedem_plugin.cpp
    src/lammps/fix_plane_history.cpp
    src/lammps/pair_gran_plane_history.cpp
    src/lammps/pair_gran_plane_history_coefficients.cpp
    src/lammps/pair_gran_plane_history_compute.cpp
    src/lammps/pair_gran_plane_history_contacts.cpp
    src/lammps/pair_gran_plane_history_damage.cpp
    src/lammps/pair_gran_plane_history_statistics.cpp
    src/lammps/pair_gran_plane_history_timestep.cpp)
  target_link_libraries(planedemplugin PRIVATE planedem_core lammps_interface)
  set_target_properties(planedemplugin PROPERTIES PREFIX "" SUFFIX ".so"
    LINK_FLAGS "-rdynamic" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

if(PLANEDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
