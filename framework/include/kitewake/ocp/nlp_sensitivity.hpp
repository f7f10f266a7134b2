#pragma once
// Post-optimal sensitivity of an NLP's solution to parameters (the implicit
// function theorem on the KKT conditions at the solution, with its active
// set held: sIPOPT's idea). A parameter is an NLP variable fixed by its
// bounds (lower == upper); the solution moves with it as
//   [ H_FF  J_AF^T ] [ dx_F ]     [ H_Fp ]
//   [ J_AF   0     ] [ dl_A ] = - [ J_Ap ] dp,
// F the variables off their bounds, A the active rows (equalities and
// inequalities at a bound), H the Hessian of the Lagrangian, J the
// Jacobian; variables at an active bound stay there. The objective's
// derivative is the Lagrangian's partial derivative in p (the envelope
// theorem), and equals grad f . dx (checked: `objective_direct`).
// The KKT matrix is factorized with UMFPACK (SuiteSparse).
//
// An active set is only locally valid: a bound or row at its bound whose
// multiplier is (near) zero is weakly active, and a first-order step that
// moves it off its bound, or an inactive one onto it, changes the active
// set. Both are reported per parameter, not silently extrapolated.

#include <span>
#include <string>
#include <vector>

#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/ocp/block_nlp.hpp"

namespace kitewake {

struct SensitivityOptions {
  // An inequality is active when slack < |multiplier| |J_row|^2 / weak_factor,
  // inactive when slack > weak_factor times that, weakly active between.
  double weak_factor = 100;
  double constraint_regularization = 1e-10;  // -delta on the multipliers' diagonal (dependent equality rows)
};

struct ParameterSensitivity {
  int variable = -1;              // the parameter's NLP variable
  std::vector<double> dx;         // d x / d p for every variable, SI per SI
  double objective = 0;           // d f / d p (f: the NLP's objective, SI), the envelope theorem
  double objective_direct = 0;    // grad f . dx: equal to `objective` up to round-off
  // How far p can move (SI) before the active set changes, up and down, and
  // the bound or row that changes it first: an inactive one reaching its
  // bound, or an active one whose multiplier reaches zero (0: a weakly
  // active one that the step moves off at once).
  double valid_up = 0, valid_down = 0;
  std::string limit_up, limit_down;
};

struct NlpSensitivity {
  std::vector<ParameterSensitivity> parameters;
  int free_variables = 0, fixed_variables = 0, active_rows = 0;
  int weakly_active = 0;  // bounds and rows at their bound with a multiplier below the tolerance
  double residual = 0;    // largest residual of the KKT solve (scaled)
};

// `x`: the solution (SI); `r`: the solver's result (its multipliers, for the
// scaled problem); `parameters`: NLP variables fixed by their bounds. Throws
// RunError if the KKT matrix is singular (a degenerate active set).
KITEWAKE_API NlpSensitivity nlp_sensitivity(BlockNlp& nlp, std::span<const double> x, const NlpResult& r,
                                            std::span<const int> parameters, const SensitivityOptions& options = {});

}  // namespace kitewake
