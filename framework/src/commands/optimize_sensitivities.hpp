#pragma once
// `optimize.sensitivities`: the optimum's derivatives by settings of the
// dynamics that the model carries as parameters (VariableInfo::setting),
// from the KKT system at the solution (ocp/nlp_sensitivity.hpp):
// sensitivities.json and sensitivities.csv with the average outputs, the
// period and the design parameters per unit of each setting, the
// objective's derivative two ways (the envelope theorem and grad f . dx),
// and the range over which the active set holds; tangents.json, every
// variable's d x*/d p by name (a predictor for warm starts). A KKT system
// that cannot be solved is reported in sensitivities.json, not a failed run.
// Private to the commands.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake {

// The theta indices of "dynamics.NAME" entries; InputError (naming the
// setting and what the model carries) for one it does not carry.
std::vector<int> sensitivity_parameters(const KiteDynamics& model, const std::vector<std::string>& names);

// `theta`: from sensitivity_parameters; `r`: the final solve's result at x.
void write_sensitivities(const std::filesystem::path& out, PeriodicOcp& ocp, const std::vector<double>& x,
                         const NlpResult& r, const std::vector<std::string>& names, const std::vector<int>& theta);

}  // namespace kitewake
