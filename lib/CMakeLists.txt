add_library(stewartlab
  stewartlab/geometry/forward_kinematics.cpp
  stewartlab/geometry/leg_kinematics.cpp
  stewartlab/geometry/workspace.cpp
  stewartlab/io/model_file.cpp
  stewartlab/io/toml_reader.cpp
  stewartlab/nominal/inertia_bounds.cpp
  stewartlab/nominal/nominal_terms.cpp
)
add_library(stewartlab::stewartlab ALIAS stewartlab)
target_include_directories(stewartlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(stewartlab PRIVATE ${STEWARTLAB_WARNINGS})
target_link_libraries(stewartlab
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus SimTKsimbody Threads::Threads
)
