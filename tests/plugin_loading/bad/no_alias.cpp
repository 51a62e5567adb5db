// A shared library that is not a railcar plugin: it exports no alias.
extern "C" __attribute__((visibility("default"))) int not_a_plugin() { return 42; }
