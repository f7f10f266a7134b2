#pragma once
// Symbol visibility. Everything is hidden by default (-fvisibility=hidden);
// the framework's classes and the plugin entry point are exported explicitly so
// that type information (for dynamic_cast and exceptions) is shared across the
// framework library and every plugin.
#define KITEWAKE_API __attribute__((visibility("default")))
