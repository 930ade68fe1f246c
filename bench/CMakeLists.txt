function(stewartlab_benchmark name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${STEWARTLAB_WARNINGS})
  target_compile_definitions(${name} PRIVATE STEWARTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE stewartlab::stewartlab benchmark::benchmark)
endfunction()

stewartlab_benchmark(nominal_bench nominal_bench.cpp allocation_counter.cpp)
stewartlab_benchmark(plant_bench plant_bench.cpp)
