# stewartlab._core, the compiled half of the Python package, built into
# <build>/python/stewartlab/ (a directory the source package's __init__.py adds to its path, so
# that build products stay in the build tree: scripts/setup.sh's .pth names both).
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)
pybind11_add_module(stewartlab_python MODULE
  module.cpp
  model_bindings.cpp
  plant_bindings.cpp
  law_bindings.cpp
  python_law.cpp
  trial_bindings.cpp
  interruptible_study.cpp
  study_bindings.cpp)
set_target_properties(stewartlab_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/stewartlab)
target_compile_options(stewartlab_python PRIVATE ${STEWARTLAB_WARNINGS})
target_link_libraries(stewartlab_python PRIVATE stewartlab::stewartlab)
# The static library goes into a shared object: its layers' objects are position-independent.
set_target_properties(stewartlab ${STEWARTLAB_OBJECT_LAYERS} PROPERTIES POSITION_INDEPENDENT_CODE ON)
