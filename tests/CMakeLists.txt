include(GoogleTest)

# One test executable per concern; each test file is named after what it checks.
function(stewartlab_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${STEWARTLAB_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    STEWARTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STEWARTLAB_CLI="$<TARGET_FILE:stewartlab-cli>")
  if(STEWARTLAB_SANITIZE)  # the comparisons of numbers skip (support/sanitized.hpp)
    target_compile_definitions(${name} PRIVATE STEWARTLAB_SANITIZED)
  endif()
  target_link_libraries(${name} PRIVATE stewartlab::stewartlab GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

stewartlab_test(geometry_test
  geometry/rotation_test.cpp
  geometry/leg_kinematics_test.cpp
  geometry/forward_kinematics_test.cpp)
stewartlab_test(nominal_test
  nominal/nominal_terms_test.cpp
  nominal/inertia_bounds_test.cpp)
stewartlab_test(config_test config/config_diff_test.cpp)
stewartlab_test(fuzz_test config/toml_fuzz_test.cpp)
stewartlab_test(parsers_test parsers/model_file_test.cpp parsers/study_file_test.cpp)
stewartlab_test(results_test results/trial_journal_test.cpp results/recorded_trials_test.cpp)
stewartlab_test(cli_test cli/model_command_test.cpp cli/laws_command_test.cpp cli/study_command_test.cpp)
add_dependencies(cli_test stewartlab-cli)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
stewartlab_test(control_test
  control/tsm_error_test.cpp
  control/robust_term_test.cpp
  control/tsmc_prototype_test.cpp
  control/convergence_test.cpp)
stewartlab_test(plant_test
  plant/sensor_test.cpp
  plant/actuator_stage_test.cpp
  plant/actuator_friction_test.cpp
  plant/closed_chain_test.cpp
  plant/simbody_plant_test.cpp
  plant/task_space_terms_test.cpp
  plant/task_space_plant_test.cpp)
stewartlab_test(sim_test
  sim/metrics_test.cpp
  sim/requirement_monitor_test.cpp
  sim/trajectory_test.cpp
  sim/closed_loop_test.cpp
  sim/actuator_trial_test.cpp)
stewartlab_test(laws_test
  laws/law_registry_test.cpp
  laws/theory_bounds_test.cpp)
stewartlab_test(study_test
  study/trial_sampler_test.cpp
  study/distribution_test.cpp
  study/uncertainty_file_test.cpp
  study/plant_sources_test.cpp
  study/crosscheck_test.cpp
  study/sampled_loop_test.cpp
  study/paper_study_test.cpp
  study/visited_inertia_test.cpp
  study/control_rate_test.cpp
  study/study_keys_doc_test.cpp)
stewartlab_test(runner_test runner/study_runner_test.cpp runner/run_scheduler_test.cpp
  runner/freed_memory_reuse_test.cpp)

# Python tests of the results files, with an interpreter that has h5py and NumPy (Debian's
# python3-h5py lives in /usr/bin/python3, which a pyenv python3 earlier in PATH lacks).
set(STEWARTLAB_PYTHON "" CACHE FILEPATH "Python interpreter with h5py, NumPy, SciPy and pandas")
if(NOT STEWARTLAB_PYTHON)
  foreach(candidate /usr/bin/python3 python3)
    execute_process(COMMAND ${candidate} -c "import h5py, numpy, scipy, pandas" RESULT_VARIABLE missing
      OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(STEWARTLAB_PYTHON ${candidate} CACHE FILEPATH "" FORCE)
      break()
    endif()
  endforeach()
endif()
# The modules that test Python code alone (the report, the statistics, the reader), on inputs
# the C++ commands make as in the other modules: not rerun under the sanitizers, which do not
# instrument Python.
set(python_only_modules report stats results_reader sweep_ratios viewer figures layering
    search_report)
foreach(module IN ITEMS results_file report stats uncertainty_designs results_format_doc
    crash_safety damaged_files output_paths results_reader study_sweeps shards mpi
    actuators control_model sweep_ratios viewer figures slurm summary layering law_plugins
    python_law_command requirements search search_resume search_report)
  if(module STREQUAL "mpi" AND NOT (STEWARTLAB_MPI AND MPI_C_FOUND))
    continue()  # a build without MPI (configure said so)
  endif()
  if(module STREQUAL "python_law_command" AND NOT (STEWARTLAB_BUILD_PYTHON AND NOT STEWARTLAB_SANITIZE))
    continue()  # the command embeds Python only with the bindings
  endif()
  if(module STREQUAL "slurm" AND STEWARTLAB_SANITIZE)
    continue()  # the recipes' shell and Slurm's scheduling: no C++ path the plain pass misses
  endif()
  if(STEWARTLAB_SANITIZE AND module IN_LIST python_only_modules)
    continue()
  endif()
  if(STEWARTLAB_PYTHON)
    add_test(NAME python.${module}
      COMMAND ${STEWARTLAB_PYTHON} -m unittest -v test_${module}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${module} PROPERTIES ENVIRONMENT
      "STEWARTLAB_CLI=$<TARGET_FILE:stewartlab-cli>;STEWARTLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      TIMEOUT 900)
    if(STEWARTLAB_SANITIZE)  # shorter randomised loops, no report (results_support.py)
      set_property(TEST python.${module} APPEND PROPERTY ENVIRONMENT "STEWARTLAB_SANITIZED=1")
    endif()
  else()
    # Fails loudly rather than skipping: the results-file contract would go untested.
    add_test(NAME python.${module} COMMAND sh -c
      "echo 'no Python interpreter with h5py, numpy, scipy and pandas (install python3-h5py python3-numpy python3-scipy python3-pandas)' >&2; exit 1")
  endif()
endforeach()

# The pytest modules, with the source package and the build's compiled module on the path: the
# bindings, and the examples of README.md and docs/guide/ run as written against this build with
# docs/reference/laws.md against the registry (tests/docs). Not in the sanitizer build, which
# builds no bindings (the top-level CMakeLists.txt).
function(stewartlab_pytest name directory module)
  add_test(NAME ${name}
    COMMAND ${STEWARTLAB_PYTHON} -m pytest -q -p no:cacheprovider ${module}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${directory})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${PROJECT_BINARY_DIR}/python;STEWARTLAB_CLI=$<TARGET_FILE:stewartlab-cli>;STEWARTLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};STEWARTLAB_BUILD_DIR=${PROJECT_BINARY_DIR}"
    TIMEOUT 900)
endfunction()
if(TARGET stewartlab_python)
  stewartlab_pytest(python.bindings python
    "test_bindings.py;test_register_law.py;test_python_law_studies.py")
  stewartlab_pytest(python.study_processes python test_study_processes.py)
  stewartlab_pytest(python.search_api python test_search_api.py)
  stewartlab_pytest(python.doc_examples docs test_doc_examples.py)
  set_tests_properties(python.doc_examples PROPERTIES COST 40)  # seconds, as the list below
endif()
# The report re-runs a search's worst evaluation through the bindings: this build's, which the
# test then requires (tests/python/test_search_report.py).
if(TARGET stewartlab_python AND TEST python.search_report)
  set_property(TEST python.search_report APPEND PROPERTY ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${PROJECT_BINARY_DIR}/python;STEWARTLAB_BUILD_DIR=${PROJECT_BINARY_DIR}")
endif()

if(TEST python.python_law_command)
  set_property(TEST python.python_law_command APPEND PROPERTY ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(STEWARTLAB_MPI AND MPI_C_FOUND)
    set_property(TEST python.python_law_command APPEND PROPERTY ENVIRONMENT
      "STEWARTLAB_MPIEXEC=${MPIEXEC_EXECUTABLE}")
  endif()
endif()
add_subdirectory(plugins)
if(TEST python.law_plugins)
  set_property(TEST python.law_plugins APPEND PROPERTY ENVIRONMENT
    "STEWARTLAB_TEST_PLUGINS=${CMAKE_CURRENT_BINARY_DIR}/plugins")
endif()

# The viewer's screenshots, kept for a person to look at.
if(TEST python.viewer)
  set_property(TEST python.viewer APPEND PROPERTY ENVIRONMENT
    "STEWARTLAB_ARTIFACT_DIR=${CMAKE_CURRENT_BINARY_DIR}/artifacts")
endif()

# mpirun as CI's root, on 2 cores (--oversubscribe in the test). Under the sanitizers, OpenMPI's
# own allocations that it never frees (MPI_Finalize keeps them for the process's life) would be
# reported as leaks at exit: leak detection is off for this test alone; memory errors still fail.
if(TEST python.mpi)
  set_property(TEST python.mpi APPEND PROPERTY ENVIRONMENT
    "STEWARTLAB_MPIEXEC=${MPIEXEC_EXECUTABLE};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;STEWARTLAB_RANK_TIMEOUT=10")
  if(STEWARTLAB_SANITIZE)
    set_property(TEST python.mpi APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()

# The Slurm recipes on a private one-node Slurm (tests/python/slurm_cluster.py); their MPI
# script needs a build with MPI.
if(TEST python.slurm)
  if(STEWARTLAB_MPI AND MPI_C_FOUND)
    set_property(TEST python.slurm APPEND PROPERTY ENVIRONMENT "STEWARTLAB_MPI_BUILD=1")
  endif()
  set_tests_properties(python.slurm PROPERTIES TIMEOUT 600)
endif()

# The out-of-tree example against the installed package (tests/install/custom_law_test.cmake);
# it builds with this build's compiler and launcher (ccache), in a prefix under the build tree.
# Not in the sanitizer build: an installed library built with the sanitizers needs its consumers
# built with them too, which the example (like any outside project) is not.
if(NOT STEWARTLAB_SANITIZE)
  add_test(NAME install.custom_law COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/custom_law_install -DPYTHON=${STEWARTLAB_PYTHON}
    -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    "-DMPIEXEC=$<$<AND:$<BOOL:${STEWARTLAB_MPI}>,$<BOOL:${MPI_C_FOUND}>>:${MPIEXEC_EXECUTABLE}>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/custom_law_test.cmake)
  set_tests_properties(install.custom_law PROPERTIES TIMEOUT 1200)
endif()

# The longest registered tests first (seconds measured on 2 cores), so that a parallel ctest on a
# fresh clone, which has no timings of its own yet, does not end waiting for one of them alone
# (the GoogleTest cases are discovered at test time and not listed). Under the sanitizers the
# order differs: the tests that run many simulations there cost ten times as much.
if(STEWARTLAB_SANITIZE)
  set(test_costs python.crash_safety:220 python.mpi:140 python.damaged_files:120
      python.search:110 python.results_file:80 python.output_paths:80 python.shards:75
      python.study_sweeps:65 python.uncertainty_designs:40 python.summary:40
      python.requirements:25 python.law_plugins:25)
else()
  set(test_costs python.report:150 python.damaged_files:110 python.crash_safety:90
      python.mpi:90 python.output_paths:60 python.slurm:60
      install.custom_law:90 python.bindings:35 python.study_processes:55 python.study_sweeps:30
      python.sweep_ratios:25 python.viewer:40 python.summary:60 python.figures:30
      python.search_report:50 python.search:20)
endif()
foreach(entry IN LISTS test_costs)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 seconds)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${seconds})
  endif()
endforeach()
