# stewartlab._core, the compiled half of the Python package, built into
# <build>/python/stewartlab/ (a directory the source package's __init__.py adds to its path, so
# that build products stay in the build tree: scripts/setup.sh's .pth names both).
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)
# The bindings, for the module and for the stewartlab command's embedded interpreter (its Python
# laws, apps/stewartlab/python_law_host.cpp). Against the library's headers only: each program
# links the library once, its own way (the command whole).
add_library(stewartlab_bindings STATIC
  core.cpp
  model_bindings.cpp
  plant_bindings.cpp
  law_bindings.cpp
  law_file_import.cpp
  python_law.cpp
  closed_loop_bindings.cpp
  interruptible_job.cpp
  interruptible_study.cpp
  search_bindings.cpp
  study_bindings.cpp)
target_include_directories(stewartlab_bindings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stewartlab_bindings PUBLIC pybind11::pybind11 stewartlab::law_plugin)
target_compile_options(stewartlab_bindings PRIVATE ${STEWARTLAB_WARNINGS})
set_target_properties(stewartlab_bindings PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

pybind11_add_module(stewartlab_python MODULE module.cpp)
set_target_properties(stewartlab_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/stewartlab)
target_compile_options(stewartlab_python PRIVATE ${STEWARTLAB_WARNINGS})
target_link_libraries(stewartlab_python PRIVATE stewartlab_bindings stewartlab::stewartlab)
# The static library goes into a shared object: its layers' objects are position-independent.
set_target_properties(stewartlab ${STEWARTLAB_OBJECT_LAYERS} PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The command's Python laws (--python-law, a study's python_laws): an embedded interpreter.
target_sources(stewartlab-cli PRIVATE ${PROJECT_SOURCE_DIR}/apps/stewartlab/python_law_host.cpp)
target_link_libraries(stewartlab-cli PRIVATE stewartlab_bindings pybind11::embed)
