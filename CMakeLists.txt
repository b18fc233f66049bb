cmake_minimum_required(VERSION 3.22)
project(brash VERSION 0.1.0 LANGUAGES CXX C)

# ---------------------------------------------------------------------------
# Every option of the project, in one place.
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release (default) or Debug" FORCE)
endif()
# A Debug build is the sanitizer build unless -DBRASH_SANITIZE=OFF is given.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_brash_sanitize_default ON)
else()
  set(_brash_sanitize_default OFF)
endif()
option(BRASH_BUILD_TESTS      "Build the GoogleTest suites (ctest)"                 ON)
option(BRASH_BUILD_BENCHMARKS "Build the Google Benchmark programs (bench_*)"       ON)
option(BRASH_SANITIZE         "AddressSanitizer + UndefinedBehaviorSanitizer"       ${_brash_sanitize_default})
option(BRASH_OPENMP           "Thread the particle kernels with OpenMP"             ON)
option(BRASH_MPI              "MPI (Open MPI): brash study spreads its runs over ranks" ON)
option(BRASH_NATIVE           "Tune for the building machine (-march=native)"       OFF)
option(BRASH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors"                 OFF)
option(BRASH_FUZZ             "libFuzzer targets for the scene and mesh readers (clang; scripts/fuzz.sh)" OFF)
# The Python module (python/, pybind11) needs an unsanitized build (the interpreter is not built with ASan).
if(BRASH_SANITIZE OR BRASH_FUZZ)
  set(_brash_python_default OFF)
else()
  set(_brash_python_default ON)
endif()
option(BRASH_PYTHON           "The Python module `brash` (pybind11; python/)"      ${_brash_python_default})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Release: -O3; no fused multiply-add contraction, so results do not depend on how the compiler
# schedules arithmetic (bit-identical histories for any thread count, docs/design/ARCHITECTURE.md "Threads").
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG")
set(CMAKE_CXX_FLAGS_DEBUG "-O1 -g")
add_compile_options(-ffp-contract=off)
# errno is never read: without it a square root is one instruction and loops over contacts vectorize
# (dem/src/contact_batch.cpp); results are unchanged.
add_compile_options(-fno-math-errno)
if(BRASH_NATIVE)
  add_compile_options(-march=native)
endif()

set(BRASH_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
if(BRASH_WARNINGS_AS_ERRORS)
  list(APPEND BRASH_WARNING_FLAGS -Werror)
endif()

if(BRASH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(BRASH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BRASH_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# Dependencies (Debian 12 packages; scripts/setup.sh installs them).
# ---------------------------------------------------------------------------
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(Gmsh REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
if(BRASH_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
set(BRASH_HAVE_MPI OFF)
if(BRASH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(BRASH_HAVE_MPI ON)
  else()
    message(STATUS "MPI not found (libopenmpi-dev): brash builds without it and runs on one rank")
  endif()
endif()

function(brash_target_defaults target)
  target_compile_options(${target} PRIVATE ${BRASH_WARNING_FLAGS})
  if(BRASH_OPENMP)
    target_link_libraries(${target} PUBLIC OpenMP::OpenMP_CXX)
  endif()
endfunction()

# ---------------------------------------------------------------------------
# Libraries and program.
# ---------------------------------------------------------------------------
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
add_subdirectory(apps)
if(BRASH_PYTHON)
  # Debian's interpreter, the one with python3-numpy and python3-h5py (not another python3 on PATH).
  if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

if(BRASH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BRASH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()
if(BRASH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Install rules and the Debian package (cpack -G DEB).
include(cmake/Packaging.cmake)
