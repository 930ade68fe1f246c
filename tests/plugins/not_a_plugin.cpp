// A shared library without the law plugins' entry point (stewartlab_law_plugin_v1).
extern "C" int not_a_stewartlab_plugin() { return 0; }
