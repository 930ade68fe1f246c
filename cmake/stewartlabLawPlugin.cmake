# stewartlab_add_law_plugin(NAME SOURCES...): the shared library NAME (lib<NAME>.so) holding
# control laws for `stewartlab study|simulate|laws --plugin` (stewartlab/laws/law_plugin.hpp:
# its sources declare their laws with STEWARTLAB_LAW_PLUGIN). It compiles against stewartlab's
# headers and links nothing of the library: its calls resolve, when it is loaded, to the code of
# the stewartlab command that loads it, which is what makes its laws the command's.
function(stewartlab_add_law_plugin name)
  if(NOT ARGN)
    message(FATAL_ERROR "stewartlab_add_law_plugin(${name}): give its source files")
  endif()
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "lib")
  target_link_libraries(${name} PRIVATE stewartlab::law_plugin)
endfunction()
