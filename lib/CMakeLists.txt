add_library(stewartlab
  stewartlab/control/computed_torque.cpp
  stewartlab/control/ctsmc.cpp
  stewartlab/control/leg_pid.cpp
  stewartlab/control/nominal_feedforward.cpp
  stewartlab/control/robust_nonlinear.cpp
  stewartlab/control/robust_term.cpp
  stewartlab/control/tsm_error.cpp
  stewartlab/control/tsmc_prototype.cpp
  stewartlab/geometry/forward_kinematics.cpp
  stewartlab/geometry/leg_kinematics.cpp
  stewartlab/geometry/workspace.cpp
  stewartlab/io/model_file.cpp
  stewartlab/io/toml_reader.cpp
  stewartlab/nominal/inertia_bounds.cpp
  stewartlab/nominal/nominal_terms.cpp
  stewartlab/plant/closed_chain.cpp
  stewartlab/plant/plate_plant.cpp
  stewartlab/plant/simbody_plant.cpp
  stewartlab/plant/sensor.cpp
  stewartlab/sim/metrics.cpp
  stewartlab/sim/run_status.cpp
  stewartlab/sim/signal_log.cpp
  stewartlab/sim/trajectory.cpp
  stewartlab/sim/trial.cpp
)
add_library(stewartlab::stewartlab ALIAS stewartlab)
target_include_directories(stewartlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(stewartlab PRIVATE ${STEWARTLAB_WARNINGS})
target_link_libraries(stewartlab
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus SimTKsimbody Threads::Threads
)
