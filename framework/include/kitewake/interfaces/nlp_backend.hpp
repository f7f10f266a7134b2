#pragma once
// NLP backend: solves  min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u
// with a sparse constraint Jacobian and, optionally, the exact Hessian of the
// Lagrangian. The problem is plain doubles (the transcription computes the
// derivatives with the AD types inside the components); the backend never
// sees a scalar type or a plugin of another kind.
//
// Error discipline (DESIGN): a callback returns false on failure and keeps the
// exception; the backend stops the solver and the caller rethrows after the
// solver returns. No exception unwinds through Ipopt or NLopt frames.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kitewake/interfaces/component.hpp"

namespace kitewake {

struct SparsityPattern {
  std::vector<int> rows, cols;  // 0-based triplets; values come in the same order
  std::size_t nnz() const { return rows.size(); }
};

struct IterationInfo {
  int iteration = 0;
  double objective = 0;
  double primal_infeasibility = 0;
  double dual_infeasibility = 0;
  double barrier_parameter = 0;  // mu, where the method has one
};

class KITEWAKE_API NlpProblem {
 public:
  virtual ~NlpProblem();
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void bounds(std::span<double> x_lower, std::span<double> x_upper,
                      std::span<double> g_lower, std::span<double> g_upper) const = 0;
  virtual void initial_point(std::span<double> x) const = 0;
  virtual bool objective(std::span<const double> x, double& f) = 0;
  virtual bool gradient(std::span<const double> x, std::span<double> grad) = 0;
  virtual bool constraints(std::span<const double> x, std::span<double> g) = 0;
  virtual const SparsityPattern& jacobian_pattern() const = 0;
  virtual bool jacobian(std::span<const double> x, std::span<double> values) = 0;
  // Hessian of  sigma f + sum lambda_i g_i,  lower triangle (row >= col).
  virtual bool has_hessian() const { return false; }
  virtual const SparsityPattern& hessian_pattern() const;
  virtual bool hessian(std::span<const double> x, double sigma, std::span<const double> lambda,
                       std::span<double> values);
  // Called once per iteration; return false to stop.
  virtual bool on_iteration(const IterationInfo&) { return true; }
};

enum class NlpStatus {
  solved,              // converged to the requested tolerance
  solved_acceptable,   // converged to the acceptable tolerance
  infeasible,          // locally infeasible
  iteration_limit,     // maximum iterations or time reached
  stopped,             // stopped by a callback (on_iteration or a failed evaluation)
  evaluation_error,    // a callback failed (returned false)
  failed,              // any other failure of the solver
};
KITEWAKE_API const char* to_string(NlpStatus s);
inline bool converged(NlpStatus s) {
  return s == NlpStatus::solved || s == NlpStatus::solved_acceptable;
}

struct NlpResult {
  NlpStatus status = NlpStatus::failed;
  std::string solver_status;  // the backend's own status text, e.g. Ipopt's
  int iterations = 0;
  double objective = 0;
  double cpu_seconds = 0;
  double linear_solver_seconds = -1;  // wall time in the linear algebra (factorizations, solves); -1: unknown
  std::vector<double> x;             // the last iterate (the solution if converged)
  std::vector<double> lambda;        // constraint multipliers
  std::vector<double> z_lower, z_upper;  // bound multipliers
};

// Optional warm start: multipliers from a previous solve of the same shape.
struct NlpWarmStart {
  std::vector<double> lambda, z_lower, z_upper;
  // Interior-point methods: the barrier parameter to restart from (0: the
  // backend's own initial value). A homotopy step near the last solution
  // restarts with a small barrier so it is not pushed away from it.
  double barrier = 0;
  // How far such a restart is moved inside its bounds (Ipopt's
  // warm_start_*bound_push), relative; 0: the backend's own distance. A
  // solution of this very problem stays where it is at a tiny distance; a
  // neighbour's solution (another wind speed, say) is not a solution here,
  // and pinned that close to its bounds it crawls along them (the power
  // curve's 12 m/s case: 311 iterations at 1e-9 against 14 at Ipopt's own).
  double bound_push = 1e-9;
};

class KITEWAKE_API NlpBackend : public Component {
 public:
  ComponentKind kind() const final { return ComponentKind::solver; }
  virtual NlpResult solve(NlpProblem& problem, const NlpWarmStart* warm = nullptr) const = 0;
};

}  // namespace kitewake
