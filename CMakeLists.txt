cmake_minimum_required(VERSION 3.25)
project(capsflow VERSION 0.1.0 LANGUAGES C CXX)

option(CAPSFLOW_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(CAPSFLOW_ENABLE_MPI "Build the MPI ensemble driver (OpenMPI)" OFF)
option(CAPSFLOW_ENABLE_CUDA "Build the optional CUDA backend" OFF)
option(CAPSFLOW_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(CAPSFLOW_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CAPSFLOW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CAPSFLOW_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The Python module (python/): on by default when pybind11 is found for Python3_EXECUTABLE.
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
option(CAPSFLOW_BUILD_PYTHON "Build the pybind11 module capsflow (python/)" ${pybind11_FOUND})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -g -DNDEBUG")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
# LBFGSpp (header-only, Debian liblbfgspp-dev): the rest state's minimiser (model/rest_state.hpp).
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h PATH_SUFFIXES include REQUIRED)

# Common compile settings for every capsflow target.
add_library(capsflow_options INTERFACE)
target_include_directories(capsflow_options INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_compile_options(capsflow_options INTERFACE -Wall -Wextra)
if(CAPSFLOW_WERROR)
  target_compile_options(capsflow_options INTERFACE -Werror)
endif()
target_link_libraries(capsflow_options INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)
if(CAPSFLOW_NATIVE)
  target_compile_options(capsflow_options INTERFACE -march=native)
  # Highway 1.0.3 (Debian 12) leaves AVX3_DL out of its attainable targets even when the baseline
  # has it (its check reads an undefined HWY_BASELINE), and then stops with "best baseline should
  # be included in dynamic targets" on CPUs with AVX-512 VNNI/VBMI2; asking for AVX3_DL fixes it.
  target_compile_definitions(capsflow_options INTERFACE HWY_WANT_AVX3_DL)
endif()
if(CAPSFLOW_SANITIZE)
  target_compile_options(capsflow_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(capsflow_options INTERFACE -fsanitize=address,undefined)
endif()

# Code version baked into every output file, taken at every build (cmake/write_version.cmake).
# Only base/code_version.cpp includes the header (capsflow_base depends on this target).
set(CAPSFLOW_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/capsflow_version.hpp)
add_custom_target(capsflow_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CAPSFLOW_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CAPSFLOW_VERSION_HEADER} COMMENT "Code version (git describe)" VERBATIM)
# The built-in demo is examples/small.toml's text: reconfigure when it changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS examples/small.toml)
file(READ examples/small.toml CAPSFLOW_DEFAULT_CONFIG)
configure_file(cmake/default_config.hpp.in ${PROJECT_BINARY_DIR}/generated/capsflow_default_config.hpp @ONLY)

# Subsystems, in data-flow order (ARCHITECTURE.md).
add_subdirectory(base)
add_subdirectory(mesh)
add_subdirectory(stokes)
add_subdirectory(membrane)
add_subdirectory(forcing)
add_subdirectory(model)
add_subdirectory(time)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(analysis)
add_subdirectory(theory)
add_subdirectory(apps)
# Optional CUDA back end (gpu/, docs/gpu.md): sm_90 (H100/H200) and sm_80 unless given.
if(CAPSFLOW_ENABLE_CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 80 90)
  endif()
  enable_language(CUDA)
  add_subdirectory(gpu)
endif()
if(CAPSFLOW_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(CAPSFLOW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(CAPSFLOW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
