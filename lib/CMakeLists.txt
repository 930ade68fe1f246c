# The library in layers (docs/architecture.md), lowest first: one OBJECT library per folder,
# compiled against the headers of its own folder and of the layers below it only (each layer's
# folder is reached through its own include root, a symbolic link under the build tree), so that
# an include against the order does not compile. The objects make one static library,
# stewartlab::stewartlab, the target programs link; tests/python/test_layering.py checks every
# include against the table of docs/architecture.md.
set(STEWARTLAB_LAYER_ROOTS ${CMAKE_CURRENT_BINARY_DIR}/layers)
set(STEWARTLAB_PUBLIC_DEPENDENCIES Eigen3::Eigen tomlplusplus::tomlplusplus SimTKsimbody
  Threads::Threads)

# The types and the error every layer uses (stewartlab/types.hpp, stewartlab/error.hpp).
add_library(stewartlab_base INTERFACE)
foreach(header IN ITEMS types.hpp error.hpp)
  file(MAKE_DIRECTORY ${STEWARTLAB_LAYER_ROOTS}/base/stewartlab)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/stewartlab/${header}
    ${STEWARTLAB_LAYER_ROOTS}/base/stewartlab/${header} SYMBOLIC)
endforeach()
target_include_directories(stewartlab_base INTERFACE ${STEWARTLAB_LAYER_ROOTS}/base)
target_link_libraries(stewartlab_base INTERFACE ${STEWARTLAB_PUBLIC_DEPENDENCIES})
# stewartlab/version.hpp, generated, is part of the base (the release a law plugin's ABI stamp
# names).
configure_file(stewartlab/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/stewartlab/version.hpp
  @ONLY)
target_include_directories(stewartlab_base INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include)
# Code including Simbody's headers must agree with the library on NDEBUG (the top-level
# CMakeLists.txt): carried by the targets, so that programs linking them, in the tree or
# installed (cmake/stewartlabConfig.cmake.in), get it without asking.
if(STEWARTLAB_SIMBODY_NDEBUG)
  target_compile_definitions(stewartlab_base INTERFACE NDEBUG)
endif()

# stewartlab_layer(NAME ON LOWER SOURCES a.cpp ...): the layer of folder stewartlab/NAME on top of
# layer LOWER (and so of every layer below that). A folder of headers alone has no SOURCES.
set(STEWARTLAB_OBJECT_LAYERS "")
function(stewartlab_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "ON;SOURCES")
  set(root ${STEWARTLAB_LAYER_ROOTS}/${name})
  file(MAKE_DIRECTORY ${root}/stewartlab)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/stewartlab/${name} ${root}/stewartlab/${name}
    SYMBOLIC)
  list(TRANSFORM arg_ON PREPEND stewartlab_)
  if(arg_SOURCES)
    list(TRANSFORM arg_SOURCES PREPEND stewartlab/${name}/)
    add_library(stewartlab_${name} OBJECT ${arg_SOURCES})
    target_include_directories(stewartlab_${name} PUBLIC ${root})
    target_link_libraries(stewartlab_${name} PUBLIC ${arg_ON})
    # -fno-math-errno: nothing here reads errno after a math call, so the compiler may inline
    # sqrt and compute an angle's sine and cosine together (same values, IEEE-rounded).
    target_compile_options(stewartlab_${name} PRIVATE ${STEWARTLAB_WARNINGS} -fno-math-errno)
    set(STEWARTLAB_OBJECT_LAYERS ${STEWARTLAB_OBJECT_LAYERS} stewartlab_${name} PARENT_SCOPE)
  else()
    add_library(stewartlab_${name} INTERFACE)
    target_include_directories(stewartlab_${name} INTERFACE ${root})
    target_link_libraries(stewartlab_${name} INTERFACE ${arg_ON})
  endif()
endfunction()

# Under the sanitizers, the numeric layers are built without AddressSanitizer's use-after-scope
# check: poisoning and unpoisoning their many small fixed-size Eigen temporaries at every scope
# made them about six times slower (200,000 calls of leg_kinematics: 0.62 s with it, 0.11 s
# without, 0.03 s unsanitized), which set the length of CI's sanitizer pass. Every other check
# stays: heap and stack buffer overflows, use after free, leaks, and UndefinedBehaviorSanitizer.
function(stewartlab_fast_sanitized_layers)
  if(STEWARTLAB_SANITIZE)
    foreach(layer IN LISTS ARGV)
      target_compile_options(stewartlab_${layer} PRIVATE -fno-sanitize-address-use-after-scope)
    endforeach()
  endif()
endfunction()

stewartlab_layer(config ON base SOURCES config_diff.cpp key_override.cpp option_spelling.cpp
  toml_reader.cpp)
stewartlab_layer(model ON config)
stewartlab_layer(geometry ON model SOURCES forward_kinematics.cpp leg_kinematics.cpp workspace.cpp)
stewartlab_layer(nominal ON geometry SOURCES inertia_bounds.cpp nominal_terms.cpp)
stewartlab_layer(plant ON nominal SOURCES actuator_stage.cpp closed_chain.cpp plate_plant.cpp
  sensor.cpp simbody_plant.cpp task_space_plant.cpp task_space_terms.cpp)
stewartlab_layer(control ON plant SOURCES computed_torque.cpp ctsmc.cpp leg_pid.cpp
  nominal_feedforward.cpp robust_nonlinear.cpp robust_term.cpp tsm_error.cpp tsmc_prototype.cpp)
stewartlab_layer(laws ON control SOURCES computed_torque_law.cpp ctsmc_law.cpp law_libraries.cpp
  law_plugin_loader.cpp law_registry.cpp leg_pid_law.cpp robust_nonlinear_law.cpp
  shared_law_tables.cpp tsmc_prototype_law.cpp)
stewartlab_layer(sim ON laws SOURCES metrics.cpp requirement_monitor.cpp run_status.cpp
  signal_log.cpp trajectory.cpp closed_loop.cpp)
stewartlab_fast_sanitized_layers(geometry nominal plant control sim)
stewartlab_layer(study ON sim SOURCES controller_names.cpp crosscheck.cpp distribution.cpp
  sampled_loop.cpp sampling_design.cpp search_box.cpp search_objective.cpp trial_sampler.cpp
  uncertainty_spec.cpp visited_inertia.cpp)
stewartlab_layer(parsers ON study SOURCES model_file.cpp requirements_file.cpp study_file.cpp
  study_law_libraries.cpp study_sweep.cpp)
stewartlab_layer(results ON study SOURCES attribute_checksum.cpp gathered_write.cpp hdf5_support.cpp
  output_path.cpp results_file.cpp file_kind.cpp results_merge.cpp results_reader.cpp
  trial_journal.cpp writer_lock.cpp)
stewartlab_layer(runner ON parsers results SOURCES freed_memory_reuse.cpp run_scheduler.cpp
  shard.cpp study_context.cpp study_runner.cpp thread_start.cpp trial_runs.cpp
  worker_threads.cpp)
stewartlab_layer(search ON runner SOURCES search_options.cpp search_replay.cpp
  worst_case_search.cpp)

# Boost.Random and Boost.Math are header-only, used inside these layers alone.
target_link_libraries(stewartlab_plant PRIVATE Boost::headers)
target_link_libraries(stewartlab_study PRIVATE Boost::headers)
# Law libraries' content hashes (SHA-256) and their loading (dlopen, in the C library from glibc
# 2.34 on).
target_link_libraries(stewartlab_laws PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS})
# The results store alone sees HDF5; its journal of finished trials takes CRC-32 from zlib and
# writes its records in CBOR by nlohmann/json.
target_link_libraries(stewartlab_results PRIVATE hdf5::hdf5 ZLIB::ZLIB nlohmann_json::nlohmann_json)
# The worst-case search's optimiser (pagmo2's particle swarm) is seen by the search alone.
target_link_libraries(stewartlab_search PRIVATE Pagmo::pagmo)
# pagmo's shared library builds the data of the benchmark problems it ships (CEC 2013 and 2014)
# when it is loaded: about 70 ms of CPU at every start of every program that links it, `stewartlab
# info` included. Programs link Debian's archive of it instead, which brings only the objects the
# search calls (with the libraries those call); shared objects, such as the Python module, keep
# the shared library, since the archive is not position-independent.
find_library(STEWARTLAB_PAGMO_ARCHIVE NAMES libpagmo.a)
set(program "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")
set(STEWARTLAB_PAGMO_USES_ARCHIVE FALSE)  # for cmake/stewartlabConfig.cmake.in
if(STEWARTLAB_PAGMO_ARCHIVE)
  set(STEWARTLAB_PAGMO_USES_ARCHIVE TRUE)
  find_package(TBB REQUIRED CONFIG)
  set(STEWARTLAB_PAGMO "$<${program}:${STEWARTLAB_PAGMO_ARCHIVE}>" "$<${program}:TBB::tbb>"
    "$<${program}:Boost::serialization>" "$<$<NOT:${program}>:Pagmo::pagmo>")
else()
  message(STATUS "pagmo: no libpagmo.a; programs link the shared library (slower to start)")
  set(STEWARTLAB_PAGMO Pagmo::pagmo)
endif()
# -O3 on the task-space plant's hot files (its right-hand side, the leg kinematics, its stepper)
# gives the same numbers (no fast-math, so no reassociation) a little sooner: on the stepper's
# file alone, the bench loop (bench/plant_bench.cpp) went from 19.1 to 18.5 ms per 5 s.
set_source_files_properties(stewartlab/plant/task_space_terms.cpp
  stewartlab/geometry/leg_kinematics.cpp stewartlab/plant/task_space_plant.cpp
  PROPERTIES COMPILE_OPTIONS -O3)
# The objects go into a shared object too (the Python module, python/bindings).
set(STEWARTLAB_OBJECT_LAYERS ${STEWARTLAB_OBJECT_LAYERS} PARENT_SCOPE)

# The umbrella: every layer's objects in one static library, with all headers.
add_library(stewartlab STATIC)
foreach(layer IN LISTS STEWARTLAB_OBJECT_LAYERS)
  target_sources(stewartlab PRIVATE $<TARGET_OBJECTS:${layer}>)
endforeach()
add_library(stewartlab::stewartlab ALIAS stewartlab)
set(STEWARTLAB_INCLUDE_DIRS $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(stewartlab PUBLIC ${STEWARTLAB_INCLUDE_DIRS})
if(STEWARTLAB_SIMBODY_NDEBUG)
  target_compile_definitions(stewartlab PUBLIC NDEBUG)
endif()

# What a law plugin (stewartlab/laws/law_plugin.hpp) compiles against: the library's headers and
# usage requirements, not its code, which the loading program provides (apps/CMakeLists.txt).
# cmake/stewartlabLawPlugin.cmake's stewartlab_add_law_plugin() links it.
add_library(stewartlab_law_plugin INTERFACE)
add_library(stewartlab::law_plugin ALIAS stewartlab_law_plugin)
set_target_properties(stewartlab_law_plugin PROPERTIES EXPORT_NAME law_plugin)
target_include_directories(stewartlab_law_plugin INTERFACE ${STEWARTLAB_INCLUDE_DIRS})
target_compile_features(stewartlab_law_plugin INTERFACE cxx_std_17)
target_link_libraries(stewartlab_law_plugin INTERFACE ${STEWARTLAB_PUBLIC_DEPENDENCIES})
if(STEWARTLAB_SIMBODY_NDEBUG)
  target_compile_definitions(stewartlab_law_plugin INTERFACE NDEBUG)
endif()
target_link_libraries(stewartlab
  PUBLIC ${STEWARTLAB_PUBLIC_DEPENDENCIES}
  # Installed, HDF5 and zlib are named by their library files, so that a project using the
  # package need not run FindHDF5 (which wants the C language enabled).
  PRIVATE $<BUILD_INTERFACE:hdf5::hdf5> "$<INSTALL_INTERFACE:${HDF5_C_LIBRARIES}>"
  PRIVATE $<BUILD_INTERFACE:ZLIB::ZLIB> "$<INSTALL_INTERFACE:${ZLIB_LIBRARIES}>"
  # Law libraries' content hashes (SHA-256).
  PRIVATE $<BUILD_INTERFACE:OpenSSL::Crypto> "$<INSTALL_INTERFACE:${OPENSSL_CRYPTO_LIBRARY}>"
  # The search's optimiser (found again by the package, cmake/stewartlabConfig.cmake.in), linked
  # as an archive into programs and as a shared library into shared objects: see above.
  PRIVATE ${STEWARTLAB_PAGMO}
  ${CMAKE_DL_LIBS}
)
# The MPI executor (`mpirun -n K stewartlab study ...`, stewartlab/mpi/mpi_study.hpp), for the
# command line and any other program: with MPI when found; without it a study runs on one machine
# (threads, --shard) and says so under mpirun.
if(STEWARTLAB_MPI AND MPI_C_FOUND)
  add_library(stewartlab_mpi STATIC stewartlab/mpi/mpi_study.cpp stewartlab/mpi/run_message.cpp)
  target_link_libraries(stewartlab_mpi PRIVATE MPI::MPI_C)
  # The C API from C++: without these, mpi.h pulls in the deprecated C++ bindings' library.
  set_source_files_properties(stewartlab/mpi/mpi_study.cpp PROPERTIES COMPILE_DEFINITIONS
    "OMPI_SKIP_MPICXX;MPICH_SKIP_MPICXX")
  message(STATUS "MPI: ${MPI_C_LIBRARIES} (mpirun: ${MPIEXEC_EXECUTABLE})")
else()
  add_library(stewartlab_mpi STATIC stewartlab/mpi/mpi_study_none.cpp)
  message(STATUS "MPI: not used (STEWARTLAB_MPI=${STEWARTLAB_MPI}, found: ${MPI_C_FOUND}); "
    "building without it")
endif()
add_library(stewartlab::mpi ALIAS stewartlab_mpi)
target_compile_options(stewartlab_mpi PRIVATE ${STEWARTLAB_WARNINGS})
target_link_libraries(stewartlab_mpi PUBLIC stewartlab)

# Recorded in results files (git_revision): the revision at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE STEWARTLAB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT STEWARTLAB_GIT_REVISION)
  set(STEWARTLAB_GIT_REVISION unknown)
endif()
set_source_files_properties(stewartlab/results/results_file.cpp PROPERTIES COMPILE_DEFINITIONS
  "STEWARTLAB_VERSION=\"${PROJECT_VERSION}\";STEWARTLAB_GIT_REVISION=\"${STEWARTLAB_GIT_REVISION}\"")

# `cmake --install`: the library, its headers and a CMake package, so that another project needs
# only find_package(stewartlab) and target_link_libraries(x stewartlab::stewartlab).
include(CMakePackageConfigHelpers)
set(STEWARTLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stewartlab)
install(TARGETS stewartlab stewartlab_law_plugin EXPORT stewartlabTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The headers a law author, a plant author or an embedding program needs (docs/architecture.md),
# each compiling alone (tests/install/custom_law_test.cmake). Not the internals: HDF5's handles,
# the journal and lock of the results store, the Simbody closed chain, the built-in laws' shared
# pieces, the parsers' and the store's configuration tools, the runner's threads; nor the MPI
# executor, whose library is not installed.
set(internal_headers config/config_diff.hpp config/key_override.hpp config/value_bounds.hpp
  laws/builtin_laws.hpp laws/shared_law_tables.hpp parsers/study_sweep.hpp plant/closed_chain.hpp
  results/attribute_checksum.hpp results/file_kind.hpp results/gathered_write.hpp
  results/hdf5_support.hpp
  results/output_path.hpp results/results_reader.hpp
  results/trial_journal.hpp results/writer_lock.hpp runner/run_scheduler.hpp
  runner/thread_start.hpp runner/worker_threads.hpp)
set(excluded PATTERN mpi EXCLUDE)
foreach(header IN LISTS internal_headers)
  string(REPLACE "." "\\." header "${header}")
  list(APPEND excluded REGEX "/stewartlab/${header}$" EXCLUDE)
endforeach()
install(DIRECTORY stewartlab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" ${excluded})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/stewartlab/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stewartlab)
install(EXPORT stewartlabTargets NAMESPACE stewartlab:: DESTINATION ${STEWARTLAB_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/stewartlabConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfig.cmake INSTALL_DESTINATION ${STEWARTLAB_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)  # 0.x: a minor version may change the interface
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/stewartlabConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/stewartlabLawPlugin.cmake DESTINATION ${STEWARTLAB_CMAKE_DIR})
