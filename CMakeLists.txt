cmake_minimum_required(VERSION 3.20)
# C is enabled because CMake's FindHDF5 needs it.
project(stewartlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)  # Simbody 3.7's headers fail under C++20 with g++ 12
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STEWARTLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STEWARTLAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(STEWARTLAB_SANITIZE
  "Instrument stewartlab (not Simbody) with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python bindings (python/bindings). Not with the sanitizers: an instrumented extension
# cannot be loaded into an uninstrumented python3.
option(STEWARTLAB_BUILD_PYTHON "Build the Python module stewartlab._core (pybind11)" ON)
option(STEWARTLAB_MPI "Spread studies over MPI ranks under mpirun (if MPI is found)" ON)
option(STEWARTLAB_SIMBODY_NDEBUG
  "The Simbody found was built with NDEBUG (a Release build from source, scripts/build-simbody.sh)"
  OFF)

# Debian's Simbody is built without NDEBUG and the layout of some of its classes depends on it:
# code compiled with NDEBUG crashes in realizeTopology. CMake's Release and RelWithDebInfo add
# -DNDEBUG, so the default build here is "Optimized" (-O2, Eigen's checks off, asserts kept).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Optimized CACHE STRING "Build type (Optimized, Debug)" FORCE)
endif()
# Under the sanitizers -O1, as AddressSanitizer's documentation advises: at -O2 the instrumented
# Eigen code of the plants takes about twice as long to compile and runs slower, not faster
# (a 5 s task-space run: 3.7 s of CPU at -O2, 2.6 s at -O1).
if(STEWARTLAB_SANITIZE)
  set(optimization -O1)
else()
  set(optimization -O2)
endif()
set(CMAKE_CXX_FLAGS_OPTIMIZED "${optimization} -DEIGEN_NO_DEBUG" CACHE STRING "" FORCE)
set(CMAKE_C_FLAGS_OPTIMIZED "${optimization}" CACHE STRING "" FORCE)
find_package(Simbody REQUIRED CONFIG)
# Code must agree with the Simbody library on NDEBUG. A Release Simbody built from source
# (about 2x faster: the Debian build keeps its internal checks) needs NDEBUG defined here.
if(STEWARTLAB_SIMBODY_NDEBUG)
  if(Simbody_DIR MATCHES "^/usr/")
    message(FATAL_ERROR "STEWARTLAB_SIMBODY_NDEBUG is ON but the Simbody found is the system's "
      "(${Simbody_DIR}), which is built without NDEBUG")
  endif()
  # NDEBUG is carried by the library target (lib/CMakeLists.txt), to everything linking it.
else()
  foreach(flags IN ITEMS CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE})
    string(TOUPPER "${flags}" flags)
    if("${${flags}}" MATCHES "-DNDEBUG")
      message(FATAL_ERROR
        "${flags} defines NDEBUG, which breaks a Simbody built without it (Debian's). "
        "Use CMAKE_BUILD_TYPE=Optimized (the default) or Debug.")
    endif()
  endforeach()
endif()
message(STATUS "Simbody: ${Simbody_DIR} (NDEBUG: ${STEWARTLAB_SIMBODY_NDEBUG})")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Pagmo REQUIRED CONFIG)  # the worst-case search's optimiser (lib/stewartlab/search)
find_package(Threads REQUIRED)
if(STEWARTLAB_MPI)
  find_package(MPI COMPONENTS C)  # optional: without it the build has no MPI (apps/CMakeLists.txt)
endif()

set(STEWARTLAB_WARNINGS -Wall -Wextra -Wpedantic)
include(GNUInstallDirs)
if(STEWARTLAB_SANITIZE)
  # Any finding ends the program (UBSan's recovery off); ASAN_OPTIONS/UBSAN_OPTIONS from
  # scripts/test.sh make ctest see it as a failure.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/stewartlabLawPlugin.cmake)  # stewartlab_add_law_plugin(), for the tests' plugins
add_subdirectory(lib)
add_subdirectory(apps)
if(STEWARTLAB_BUILD_PYTHON AND NOT STEWARTLAB_SANITIZE)
  # Debian's python3 (h5py, NumPy) rather than another one earlier in PATH (pyenv).
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  add_subdirectory(python/bindings)
endif()

if(STEWARTLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(STEWARTLAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
