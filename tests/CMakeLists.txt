include(GoogleTest)

# One test executable per concern; each test file is named after what it checks.
function(stewartlab_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${STEWARTLAB_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    STEWARTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STEWARTLAB_CLI="$<TARGET_FILE:stewartlab-cli>")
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
stewartlab_test(io_test io/model_file_test.cpp)
stewartlab_test(cli_test cli/model_command_test.cpp)
add_dependencies(cli_test stewartlab-cli)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
stewartlab_test(control_test
  control/tsm_error_test.cpp
  control/robust_term_test.cpp
  control/tsmc_prototype_test.cpp
  control/convergence_test.cpp)
stewartlab_test(plant_test
  plant/sensor_test.cpp
  plant/closed_chain_test.cpp
  plant/simbody_plant_test.cpp)
