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
  stewartlab/io/attribute_checksum.cpp
  stewartlab/io/hdf5_support.cpp
  stewartlab/io/key_override.cpp
  stewartlab/io/config_diff.cpp
  stewartlab/io/file_kind.cpp
  stewartlab/io/model_file.cpp
  stewartlab/io/output_path.cpp
  stewartlab/io/results_file.cpp
  stewartlab/io/results_merge.cpp
  stewartlab/io/results_reader.cpp
  stewartlab/io/study_file.cpp
  stewartlab/io/study_sweep.cpp
  stewartlab/io/toml_reader.cpp
  stewartlab/io/trial_journal.cpp
  stewartlab/laws/computed_torque_law.cpp
  stewartlab/laws/ctsmc_law.cpp
  stewartlab/laws/law_registry.cpp
  stewartlab/laws/leg_pid_law.cpp
  stewartlab/laws/robust_nonlinear_law.cpp
  stewartlab/laws/shared_law_tables.cpp
  stewartlab/laws/tsmc_prototype_law.cpp
  stewartlab/io/writer_lock.cpp
  stewartlab/nominal/inertia_bounds.cpp
  stewartlab/nominal/nominal_terms.cpp
  stewartlab/plant/actuator_stage.cpp
  stewartlab/plant/closed_chain.cpp
  stewartlab/plant/plate_plant.cpp
  stewartlab/plant/simbody_plant.cpp
  stewartlab/plant/sensor.cpp
  stewartlab/plant/task_space_plant.cpp
  stewartlab/plant/task_space_terms.cpp
  stewartlab/sim/metrics.cpp
  stewartlab/sim/run_status.cpp
  stewartlab/sim/sampled_loop.cpp
  stewartlab/sim/signal_log.cpp
  stewartlab/sim/trajectory.cpp
  stewartlab/sim/trial.cpp
  stewartlab/study/crosscheck.cpp
  stewartlab/study/study_runner.cpp
  stewartlab/study/thread_start.cpp
  stewartlab/study/trial_sampler.cpp
  stewartlab/study/distribution.cpp
  stewartlab/study/sampling_design.cpp
  stewartlab/study/shard.cpp
  stewartlab/study/uncertainty_spec.cpp
  stewartlab/study/visited_inertia.cpp
)
add_library(stewartlab::stewartlab ALIAS stewartlab)
target_include_directories(stewartlab PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Code including Simbody's headers must agree with the library on NDEBUG (the top-level
# CMakeLists.txt): carried by the target, so that programs linking it, in the tree or installed
# (cmake/stewartlabConfig.cmake.in), get it without asking.
if(STEWARTLAB_SIMBODY_NDEBUG)
  target_compile_definitions(stewartlab PUBLIC NDEBUG)
endif()
# -fno-math-errno: nothing here reads errno after a math call, so the compiler may inline sqrt
# and compute an angle's sine and cosine together (same values, IEEE-rounded). -O3 on the
# task-space plant's hot files (its right-hand side, the leg kinematics, its stepper) gives the
# same numbers (no fast-math, so no reassociation) a little sooner: on the stepper's file alone,
# the bench loop (bench/plant_bench.cpp) went from 19.1 to 18.5 ms per 5 s.
target_compile_options(stewartlab PRIVATE ${STEWARTLAB_WARNINGS} -fno-math-errno)
set_source_files_properties(stewartlab/plant/task_space_terms.cpp
  stewartlab/geometry/leg_kinematics.cpp stewartlab/plant/task_space_plant.cpp
  PROPERTIES COMPILE_OPTIONS -O3)
target_link_libraries(stewartlab
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus SimTKsimbody Threads::Threads
  # Installed, HDF5 is named by its library files, so that a project using the package need not
  # run FindHDF5 (which wants the C language enabled).
  PRIVATE $<BUILD_INTERFACE:hdf5::hdf5> "$<INSTALL_INTERFACE:${HDF5_C_LIBRARIES}>"
  # The journal of finished trials: CRC-32 from zlib, records in CBOR by nlohmann/json.
  PRIVATE $<BUILD_INTERFACE:ZLIB::ZLIB> "$<INSTALL_INTERFACE:${ZLIB_LIBRARIES}>"
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
  # Boost.Random and Boost.Math are header-only and used inside the library alone.
  PRIVATE $<BUILD_INTERFACE:Boost::headers>
)
# Recorded in results files (git_revision): the revision at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE STEWARTLAB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT STEWARTLAB_GIT_REVISION)
  set(STEWARTLAB_GIT_REVISION unknown)
endif()
set_source_files_properties(stewartlab/io/results_file.cpp PROPERTIES COMPILE_DEFINITIONS
  "STEWARTLAB_VERSION=\"${PROJECT_VERSION}\";STEWARTLAB_GIT_REVISION=\"${STEWARTLAB_GIT_REVISION}\"")

# `cmake --install`: the library, its headers and a CMake package, so that another project needs
# only find_package(stewartlab) and target_link_libraries(x stewartlab::stewartlab).
include(CMakePackageConfigHelpers)
set(STEWARTLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stewartlab)
install(TARGETS stewartlab EXPORT stewartlabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY stewartlab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT stewartlabTargets NAMESPACE stewartlab:: DESTINATION ${STEWARTLAB_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/stewartlabConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfig.cmake INSTALL_DESTINATION ${STEWARTLAB_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)  # 0.x: a minor version may change the interface
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfigVersion.cmake DESTINATION ${STEWARTLAB_CMAKE_DIR})
