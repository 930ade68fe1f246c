# The installed package, as a project outside the tree uses it: installs the build into a fresh
# prefix, checks that the internals are not installed and compiles every installed header alone
# against it, builds examples/custom_law (a law plugin) against it with find_package(stewartlab)
# and stewartlab_add_law_plugin() alone, and runs the *installed* command with it: `laws
# --plugin` lists its parameters; its study on one thread, on two, under `mpirun -n 2` and as
# shards 1/2 + 2/2 merged gives the same file each time (scripts/compare-results.py); `info` and
# the report read it. Run by ctest: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
# -DCXX=... -DPYTHON=... [-DMPIEXEC=mpirun] [-DLAUNCHER=ccache] -P custom_law_test.cmake
foreach(var IN ITEMS BUILD_DIR SOURCE_DIR WORK_DIR CXX PYTHON)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "custom_law_test.cmake needs -D${var}=...")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}\nexit ${code}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(expect_in text what)
  foreach(needle IN LISTS ARGN)
    string(FIND "${text}" "${needle}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what} lacks \"${needle}\":\n${text}")
    endif()
  endforeach()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(installed IN ITEMS lib/cmake/stewartlab/stewartlabConfig.cmake
        lib/cmake/stewartlab/stewartlabConfigVersion.cmake
        lib/cmake/stewartlab/stewartlabLawPlugin.cmake include/stewartlab/laws/law_plugin.hpp
        include/stewartlab/version.hpp bin/stewartlab)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
set(cli "${prefix}/bin/stewartlab")

# The internals stay out (lib/CMakeLists.txt): HDF5 is private, the closed chain is Simbody's.
foreach(internal IN ITEMS results/hdf5_support.hpp results/results_reader.hpp
        results/trial_journal.hpp results/writer_lock.hpp plant/closed_chain.hpp mpi/mpi_study.hpp)
  if(EXISTS "${prefix}/include/stewartlab/${internal}")
    message(FATAL_ERROR "an internal header is installed: ${internal}")
  endif()
endforeach()

# Each installed header compiles alone: one translation unit per header holding its #include and
# nothing else, against the installed package, built in parallel without optimization.
file(GLOB_RECURSE headers RELATIVE "${prefix}/include" "${prefix}/include/stewartlab/*.hpp")
set(alone "${WORK_DIR}/headers_alone")
set(sources "")
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  file(WRITE "${alone}/${name}.cpp" "#include <${header}>\n")
  list(APPEND sources "${name}.cpp")
endforeach()
list(JOIN sources " " sources)
file(WRITE "${alone}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.20)
project(headers_alone LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(stewartlab REQUIRED CONFIG)
add_library(headers_alone OBJECT ${sources})
target_link_libraries(headers_alone PRIVATE stewartlab::stewartlab)
")
run(${CMAKE_COMMAND} -S "${alone}" -B "${alone}/build" -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
run(${CMAKE_COMMAND} --build "${alone}/build" --parallel 2)

set(example "${WORK_DIR}/build")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/custom_law" -B "${example}"
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
run(${CMAKE_COMMAND} --build "${example}")
set(plugin "${example}/libpd_gravity.so")

run("${cli}" laws pd_gravity --plugin "${plugin}")
expect_in("${out}" "stewartlab laws --plugin" "pd_gravity: task-space PD" "kp " "kd "
  "friction_hat ")

# Four trials of half a second: enough for two ranks and two shards to share.
set(study "${SOURCE_DIR}/examples/custom_law/study.toml" --plugin "${plugin}" --trials 4
  --set run.duration=0.5 --quiet)
set(one "${WORK_DIR}/one.h5")
run("${cli}" study ${study} --threads 1 --out "${one}")
run("${cli}" study ${study} --threads 2 --out "${WORK_DIR}/threads.h5")
set(same "${WORK_DIR}/threads.h5")
if(MPIEXEC)
  run("${MPIEXEC}" -n 2 --oversubscribe --allow-run-as-root "${cli}" study ${study} --threads 1
    --out "${WORK_DIR}/mpi.h5")
  list(APPEND same "${WORK_DIR}/mpi.h5")
endif()
run("${cli}" study ${study} --shard 1/2 --out "${WORK_DIR}/shard1.h5")
run("${cli}" study ${study} --shard 2/2 --out "${WORK_DIR}/shard2.h5")
run("${cli}" merge "${WORK_DIR}/merged.h5" "${WORK_DIR}/shard1.h5" "${WORK_DIR}/shard2.h5")
list(APPEND same "${WORK_DIR}/merged.h5")
foreach(other IN LISTS same)
  run("${PYTHON}" "${SOURCE_DIR}/scripts/compare-results.py" "${one}" "${other}")
endforeach()

run("${cli}" info "${one}")
expect_in("${out}" "stewartlab info" "study \"custom_law\"" "(complete)" "pd_gravity" "tsmc_prototype"
  "computed_torque")
run("${SOURCE_DIR}/apps/report/stewartlab-report" "${one}" --out "${WORK_DIR}/report")
file(READ "${WORK_DIR}/report/index.html" html)
expect_in("${html}" "the report" "<td>pd_gravity</td>" "<td>computed_torque</td>"
  "<td>TSMC prototype</td>")
