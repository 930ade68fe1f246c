# A project outside stewartlab's tree that adds its own control law (pd_gravity_law.cpp) as a
# plugin of the stewartlab command. Against an installed stewartlab:
#   cmake -S examples/custom_law -B build-example -DCMAKE_PREFIX_PATH=/where/stewartlab/went
#   cmake --build build-example
#   stewartlab study examples/custom_law/study.toml --plugin build-example/libpd_gravity.so \
#     --out custom.h5
cmake_minimum_required(VERSION 3.20)
project(custom_law LANGUAGES CXX)

find_package(stewartlab 0.1 REQUIRED CONFIG)

stewartlab_add_law_plugin(pd_gravity pd_gravity_law.cpp)
