// Out-of-line virtual destructors and small definitions: they anchor the type
// information of the exported classes in the framework library, so
// dynamic_cast and catch work the same in every plugin.

#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/component.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"

namespace kitewake {

namespace {
std::string without_nul(std::string message) {
  for (std::size_t at = message.find('\0'); at != std::string::npos; at = message.find('\0', at))
    message.replace(at, 1, "\\x00");
  return message;
}
}  // namespace

InputError::InputError(const std::string& message) : std::runtime_error(without_nul(message)) {}
InputError::InputError(const char* message) : std::runtime_error(message) {}
InputError::~InputError() = default;
PluginError::~PluginError() = default;
RunError::~RunError() = default;
TapeBudgetExceeded::~TapeBudgetExceeded() = default;
Component::~Component() = default;
NlpProblem::~NlpProblem() = default;

const SparsityPattern& NlpProblem::hessian_pattern() const {
  static const SparsityPattern empty;
  return empty;
}

bool NlpProblem::hessian(std::span<const double>, double, std::span<const double>,
                         std::span<double>) {
  return false;
}

const char* to_string(NlpStatus s) {
  switch (s) {
    case NlpStatus::solved: return "solved";
    case NlpStatus::solved_acceptable: return "solved_acceptable";
    case NlpStatus::infeasible: return "infeasible";
    case NlpStatus::iteration_limit: return "iteration_limit";
    case NlpStatus::stopped: return "stopped";
    case NlpStatus::evaluation_error: return "evaluation_error";
    case NlpStatus::failed: return "failed";
  }
  return "unknown";
}

}  // namespace kitewake
