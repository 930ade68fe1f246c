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
  stewartlab/io/config_diff.cpp
  stewartlab/io/model_file.cpp
  stewartlab/io/results_file.cpp
  stewartlab/io/study_file.cpp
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
  stewartlab/sim/theorem1.cpp
  stewartlab/sim/trajectory.cpp
  stewartlab/sim/trial.cpp
  stewartlab/study/controller_factory.cpp
  stewartlab/study/study_runner.cpp
  stewartlab/study/thread_start.cpp
  stewartlab/study/trial_sampler.cpp
)
add_library(stewartlab::stewartlab ALIAS stewartlab)
target_include_directories(stewartlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(stewartlab PRIVATE ${STEWARTLAB_WARNINGS})
target_link_libraries(stewartlab
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus SimTKsimbody Threads::Threads
  PRIVATE hdf5::hdf5
)
# Recorded in results files (git_revision): the revision at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE STEWARTLAB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT STEWARTLAB_GIT_REVISION)
  set(STEWARTLAB_GIT_REVISION unknown)
endif()
set_source_files_properties(stewartlab/io/results_file.cpp PROPERTIES COMPILE_DEFINITIONS
  "STEWARTLAB_VERSION=\"${PROJECT_VERSION}\";STEWARTLAB_GIT_REVISION=\"${STEWARTLAB_GIT_REVISION}\"")
