// Fixture plugin: a shared library without chladni_plugin_entry.
extern "C" __attribute__((visibility("default"))) int some_other_function(void) { return 42; }
