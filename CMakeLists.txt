cmake_minimum_required(VERSION 3.20)
project(sixdof VERSION 0.1.0 LANGUAGES C CXX)  # C is needed by FindHDF5

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SIXDOF_BUILD_TESTS "Build the GoogleTest suite" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)  # HL: dimension scales in the batch store
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # JSON output: ic --format json, bench --json
# Random123 (header-only): the Philox generator of the Monte-Carlo samples (sweeps/philox.hpp).
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
# The batch store compresses its chunks with libdeflate (batch/chunk_codec.hpp).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# Optional: MPI (OpenMPI) to share batches across ranks (docs/batch.md, "Running under MPI").
option(SIXDOF_WITH_MPI "Build the MPI batch engine when an MPI library is found" ON)
if(SIXDOF_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
# Optional: the `sixdof` Python module (pybind11 and NumPy; docs/python.md).
# Debian's interpreter by default: the python3 first on PATH may be another
# build without NumPy, and the module must match the interpreter that loads it.
option(SIXDOF_WITH_PYTHON "Build the Python module when pybind11, Python 3 and NumPy are found" ON)
# Not in the sanitizer builds (SIXDOF_FUZZ, scripts/sanitize.sh): an
# instrumented extension would need the ASan runtime preloaded into python.
if(SIXDOF_WITH_PYTHON AND NOT SIXDOF_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND AND Python3_NumPy_FOUND)
    find_package(pybind11 2.6 CONFIG)  # after Python3: pybind11 then uses FindPython's targets
  endif()
  if(NOT pybind11_FOUND)
    message(STATUS "sixdof: Python module not built (needs pybind11-dev, python3-dev and python3-numpy)")
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# No FMA contraction anywhere: the lane path (core/lanes/) is bit-identical to
# the scalar path only if both round a*b+c the same way (a no-op on the
# x86-64 baseline, which has no FMA; it matters with -march=native).
add_compile_options(-ffp-contract=off)

# libFuzzer targets in tests/fuzz (clang only): every library is built with
# coverage, ASan and UBSan (scripts/sanitize.sh, scripts/fuzz.sh, docs/reliability.md).
option(SIXDOF_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(SIXDOF_FUZZ)
  include(tests/fuzz/instrument.cmake)
endif()

# Where the NESC data lives when neither --data nor $SIXDOF_DATA is given:
# ../shared/nesc next to the checkout.
set(SIXDOF_DEFAULT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/nesc" CACHE PATH "Default NESC data directory")
set(SIXDOF_CASES_DIR "${CMAKE_SOURCE_DIR}/reference/cases" CACHE PATH "Scenario catalog directory")

# The revision stored in every batch store (docs/batch.md).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SIXDOF_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SIXDOF_GIT_REVISION)
  set(SIXDOF_GIT_REVISION "unknown")
endif()

add_subdirectory(io)  # shared I/O layer, used by reference, outputs, sweeps, batch and cli
add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(outputs)
add_subdirectory(sweeps)
add_subdirectory(batch)
add_subdirectory(cli)
add_subdirectory(bench)
if(SIXDOF_WITH_PYTHON AND NOT SIXDOF_FUZZ AND pybind11_FOUND)
  add_subdirectory(python)
endif()

if(SIXDOF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIXDOF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
