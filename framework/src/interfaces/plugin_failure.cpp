// Exceptions that leave a plugin's code name the plugin, its file and the
// function (interfaces/component.hpp: call_plugin).

#include <string>

#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/component.hpp"

namespace kitewake {

std::string plugin_failure_text(const Component& c, const char* function, const char* what) {
  const std::string w = what ? what : "";
  if (w.rfind("plugin '", 0) == 0) return w;  // already named by an inner call
  const auto& id = c.identity();
  const std::string name = id.name.empty() ? std::string("(unregistered)") : id.name;
  return "plugin '" + name + "'" + (id.library.empty() ? std::string() : " (" + id.library + ")") + ", " +
         function + ": " + w;
}

void rethrow_naming_plugin(const Component& c, const char* function) {
  try {
    throw;
  } catch (const TapeBudgetExceeded&) {
    throw;  // the caller's budget, not the plugin's failure
  } catch (const InputError& e) {
    throw InputError(plugin_failure_text(c, function, e.what()));
  } catch (const std::exception& e) {
    throw RunError(plugin_failure_text(c, function, e.what()));
  } catch (...) {
    throw RunError(plugin_failure_text(c, function, "an exception that is not a std::exception"));
  }
}

}  // namespace kitewake
