# A project outside stewartlab's tree that adds its own control law (pd_gravity_law.cpp) and runs
# it in a study beside built-in laws, into one results file. Against an installed stewartlab:
#   cmake -S examples/custom_law -B build-example -DCMAKE_PREFIX_PATH=/where/stewartlab/went
#   cmake --build build-example
#   build-example/custom_law_study examples/custom_law/study.toml --out custom.h5
cmake_minimum_required(VERSION 3.20)
project(custom_law LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(stewartlab 0.1 REQUIRED CONFIG)

# The law's file goes into the executable itself: its static registrar is kept only in an object
# file the linker is given directly (a static library would drop it).
add_executable(custom_law_study run_study.cpp pd_gravity_law.cpp)
target_link_libraries(custom_law_study PRIVATE stewartlab::stewartlab)
