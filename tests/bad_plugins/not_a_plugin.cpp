// A shared library that is not a kitewake plugin: it exports a function, but
// not the kitewake entry symbol.
extern "C" __attribute__((visibility("default"))) int some_other_library_function() { return 42; }
