#pragma once
// A C++ control-law plugin: a shared library that `stewartlab study|simulate|laws --plugin
// LIB.so` (or a study file's `plugins = [...]`) loads, whose laws join the program's registry.
// Its source declares its laws once:
//   std::vector<stewartlab::LawEntry> my_laws() { return {my_law_entry()}; }
//   STEWARTLAB_LAW_PLUGIN(my_laws)
// Built by the installed package's CMake function stewartlab_add_law_plugin(NAME SOURCES...),
// the library is not linked with libstewartlab: its calls into the library resolve, when it is
// loaded, to the code of the program that loads it (the stewartlab command exports all of it),
// so that its laws and the program share one registry, one Simbody and one set of types.
//
// The ABI stamp. A plugin and the program must agree on stewartlab's version, on NDEBUG (which
// changes the layout of Simbody's classes) and on the C++ ABI. The loader (law_libraries.hpp)
// compares the plugin's stamp, a C string, with its own before it calls anything else of the
// plugin, and refuses a mismatch (exit 2) instead of crashing inside it.
#include <vector>

#include "stewartlab/laws/law_registry.hpp"
#include "stewartlab/version.hpp"

#define STEWARTLAB_PLUGIN_STRINGIFY_(x) #x
#define STEWARTLAB_PLUGIN_STRINGIFY(x) STEWARTLAB_PLUGIN_STRINGIFY_(x)
#ifdef NDEBUG
#define STEWARTLAB_PLUGIN_NDEBUG "NDEBUG on"
#else
#define STEWARTLAB_PLUGIN_NDEBUG "NDEBUG off"
#endif
// The stamp of the code including this header (the plugin's, or the loading program's).
#define STEWARTLAB_LAW_PLUGIN_ABI                                                    \
  "stewartlab " STEWARTLAB_VERSION_STRING "; " STEWARTLAB_PLUGIN_NDEBUG "; C++ ABI " \
  STEWARTLAB_PLUGIN_STRINGIFY(__GXX_ABI_VERSION) "; libstdc++ cxx11 ABI "            \
  STEWARTLAB_PLUGIN_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)

extern "C" {
// What the entry point returns. `abi` stays the first member, a C string, in every version, so
// that any loader can read a plugin's stamp; `laws` is called only when the stamps are equal.
struct StewartlabLawPlugin {
  const char* abi;
  std::vector<stewartlab::LawEntry> (*laws)();
};
}

// The entry point's name, which the loader looks up.
#define STEWARTLAB_LAW_PLUGIN_ENTRY "stewartlab_law_plugin_v1"

// Declares the plugin's one entry point; `laws_function` returns its laws' registry entries.
#define STEWARTLAB_LAW_PLUGIN(laws_function)                                              \
  extern "C" __attribute__((visibility("default"))) const StewartlabLawPlugin*            \
  stewartlab_law_plugin_v1() {                                                            \
    static const StewartlabLawPlugin plugin{STEWARTLAB_LAW_PLUGIN_ABI, &(laws_function)}; \
    return &plugin;                                                                       \
  }
