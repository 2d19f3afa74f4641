cmake_minimum_required(VERSION 3.25)
project(telenano VERSION 0.1.0 LANGUAGES CXX)

# Build options. CI turns on TELENANO_WERROR and builds a second tree with
# TELENANO_SANITIZE; TELENANO_FUZZ needs clang (libFuzzer).
option(TELENANO_WERROR "Treat warnings as errors" OFF)
option(TELENANO_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TELENANO_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(TELENANO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TELENANO_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The Python API (python/, pybind11). Off in the sanitizer and fuzz trees: an
# instrumented module cannot load into Debian's uninstrumented interpreter
# (docs/python.md, "Sanitizers").
if(TELENANO_SANITIZE OR TELENANO_FUZZ)
  set(_telenano_python_default OFF)
else()
  set(_telenano_python_default ON)
endif()
option(TELENANO_PYTHON "Build the Python API (python/, needs pybind11-dev, python3-dev, python3-numpy)"
       ${_telenano_python_default})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TelenanoOptions)
include(TelenanoModule)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(src)

if(TELENANO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(TELENANO_PYTHON)
  add_subdirectory(python)
endif()

if(TELENANO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(TELENANO_FUZZ)
  add_subdirectory(fuzz)
endif()
