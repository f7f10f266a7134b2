#pragma once
// `optimize.flat_directions`: what the optimum determines. For the period
// and each free design parameter, the change of the objective when the
// problem is re-solved with that quantity held 5 % off its optimum and the
// others re-optimized, and the combinations of them along which the
// objective changes least (all held together), each for a step whose
// largest component is 5 %: from the value function's curvature at the
// solution (ocp/nlp_sensitivity.hpp, value_curvature), to second order,
// with the active set held. flat_directions.json and a summary on the
// console; a KKT system that cannot be solved is reported there, not a
// failed run. Private to the commands.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake {

// The relative step of the report (5 %).
inline constexpr double kFlatDirectionStep = 0.05;

// Returns the file's text.
std::string write_flat_directions(const std::filesystem::path& out, PeriodicOcp& ocp, const std::vector<double>& x,
                                  const NlpResult& r);

}  // namespace kitewake
