cmake_minimum_required(VERSION 3.25)
# C is enabled because CMake's FindHDF5 try-compiles a C file.
project(hypan VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Unified supersonic/hypersonic panel aerodynamics")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(HYPAN_ARCH "x86-64-v3" CACHE STRING
    "Target ISA: x86-64-v3 (portable AVX2, default), x86-64-v4 (AVX-512), native, or none")
option(HYPAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYPAN_BUILD_TESTS "Build the test suite" ON)
option(HYPAN_BUILD_BENCHMARKS "Build the Google Benchmark harness" ON)
# The Python module loads into an uninstrumented interpreter: not with the sanitizers.
if(HYPAN_SANITIZE)
  set(_hypan_python_default OFF)
else()
  set(_hypan_python_default ON)
endif()
option(HYPAN_BUILD_PYTHON "Build the Python module into build/python" ${_hypan_python_default})
# The static libraries also go into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(cmake/HypanOptions.cmake)
include(cmake/HypanVersion.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(fmt REQUIRED)
find_package(EXPAT REQUIRED)            # libexpat: the VTK XML (.vtp) mesh reader
find_package(spdlog REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS C)    # Open MPI 4.1: ranks of `mpirun -n N hypan run`   # serial 1.10; the C API behind batch/hdf5_file (RAII)
find_package(Python 3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(batch)
if(HYPAN_BUILD_PYTHON)
  add_subdirectory(batch/python)
endif()
include(cmake/HypanInstall.cmake)

if(HYPAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HYPAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
