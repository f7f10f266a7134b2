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

// How flat the optimum is in chosen free variables q (design quantities):
// the optimal objective of the problem re-solved with q held at q* + dq is
// f* + 1/2 dq^T C dq to second order (its gradient in q is zero at the free
// optimum), with the active set held. C is the inverse of the q block of the
// KKT matrix's inverse (the Schur complement of the problem with q free:
// that block is Z (Z^T H Z)^{-1} Z^T restricted to q, Z the null space of
// the active rows), so one factorization and a solve per quantity give it.
// Holding q_i alone, with the others re-optimized, gives 1 / (C^{-1})_ii.
struct ValueCurvature {
  std::vector<int> variables;  // the quantities asked for, in order
  // Free at the solution; a quantity at an active bound has no curvature (it
  // is determined by its bound) and its row and column of C are zero.
  std::vector<char> free;
  std::vector<std::vector<double>> hessian;  // C: d^2 f* / dq_i dq_j, the NLP's objective per SI unit squared
  // S = C^{-1} (SI; zero rows and columns for the quantities that are not
  // free): a subset held, the others re-optimized, has the Hessian
  // inverse(S restricted to it).
  std::vector<std::vector<double>> inverse;
  std::vector<double> alone;                 // 1 / (C^{-1})_ii: the curvature holding q_i alone (0 if not free)
  // Held alone, how far q_i can move (SI) before the active set changes, up
  // and down, and the bound or row that changes it first (as
  // ParameterSensitivity's): past it the quadratic model does not hold.
  std::vector<double> valid_up, valid_down;
  std::vector<std::string> limit_up, limit_down;
  double objective = 0;                      // f* (the NLP's objective at the solution)
  double residual = 0;                       // largest residual of the KKT solves (scaled)
};

// `x`, `r`: as nlp_sensitivity; `variables`: free NLP variables (not
// parameters). Throws RunError if the KKT matrix is singular.
KITEWAKE_API ValueCurvature value_curvature(BlockNlp& nlp, std::span<const double> x, const NlpResult& r,
                                            std::span<const int> variables, const SensitivityOptions& options = {});

}  // namespace kitewake
