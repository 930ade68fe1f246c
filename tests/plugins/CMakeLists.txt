# Law plugins for tests/python/test_law_plugins.py, built in this directory: the example's law
# (examples/custom_law) as the command loads it, the same law with the other NDEBUG setting (an
# ABI stamp the command refuses), one that registers a built-in law's name, and a shared library
# that is no plugin (no entry point).
stewartlab_add_law_plugin(test_pd_gravity ${PROJECT_SOURCE_DIR}/examples/custom_law/pd_gravity_law.cpp)
stewartlab_add_law_plugin(test_other_ndebug
  ${PROJECT_SOURCE_DIR}/examples/custom_law/pd_gravity_law.cpp)
# -U after the target's -D NDEBUG (flags follow definitions on the compiler's command line).
target_compile_options(test_other_ndebug PRIVATE
  $<IF:$<BOOL:${STEWARTLAB_SIMBODY_NDEBUG}>,-UNDEBUG,-DNDEBUG>)
stewartlab_add_law_plugin(test_clashing_law clashing_law_plugin.cpp)
add_library(test_not_a_plugin MODULE not_a_plugin.cpp)
