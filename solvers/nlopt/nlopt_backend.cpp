#include "nlopt_backend.hpp"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <exception>
#include <memory>
#include <vector>

#include "kitewake/core/error.hpp"

namespace kitewake::solvers {

namespace {

// One row of NLopt's constraints: sign * (g[row] - bound), an equality
// (g = g_l) or an inequality (g - g_u <= 0, g_l - g <= 0) of g_l <= g <= g_u.
struct Row {
  int row;
  double sign;
  double bound;
};

struct Bridge;

// The rows of one NLopt constraint block (the equalities or the inequalities).
struct RowBlock {
  Bridge* bridge;
  std::vector<Row> rows;
};

// The problem as NLopt sees it. Callbacks catch everything and force NLopt to
// stop, so no exception crosses NLopt's C frames.
struct Bridge {
  NlpProblem* problem = nullptr;
  nlopt_opt opt = nullptr;
  int n = 0, m = 0;
  std::vector<double> g, jac_values, dense_jacobian;
  std::exception_ptr error;
  bool failed = false;

  bool evaluate_constraints(const double* x, bool with_jacobian) {
    std::span<const double> xs(x, n);
    if (!problem->constraints(xs, g)) return false;
    if (!with_jacobian) return true;
    const auto& p = problem->jacobian_pattern();
    jac_values.resize(p.nnz());
    if (!problem->jacobian(xs, jac_values)) return false;
    dense_jacobian.assign(static_cast<std::size_t>(m) * n, 0.0);
    for (std::size_t k = 0; k < p.nnz(); ++k)
      dense_jacobian[static_cast<std::size_t>(p.rows[k]) * n + p.cols[k]] += jac_values[k];
    return true;
  }
};

template <class F>
void guarded(Bridge& b, F&& f) {
  if (b.error || b.failed) return;
  try {
    if (!f()) {
      b.failed = true;
      nlopt_force_stop(b.opt);
    }
  } catch (...) {
    b.error = std::current_exception();
    nlopt_force_stop(b.opt);
  }
}

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  auto& b = *static_cast<Bridge*>(data);
  double f = HUGE_VAL;
  guarded(b, [&] {
    std::span<const double> xs(x, n);
    if (!b.problem->objective(xs, f)) return false;
    return !grad || b.problem->gradient(xs, {grad, n});
  });
  return f;
}

void rows_cb(unsigned count, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& block = *static_cast<RowBlock*>(data);
  Bridge& b = *block.bridge;
  std::fill(result, result + count, 0.0);
  guarded(b, [&] {
    if (!b.evaluate_constraints(x, grad != nullptr)) return false;
    for (unsigned k = 0; k < count; ++k) {
      const Row& r = block.rows[k];
      result[k] = r.sign * (b.g[r.row] - r.bound);
      if (grad)
        for (unsigned j = 0; j < n; ++j)
          grad[k * n + j] = r.sign * b.dense_jacobian[static_cast<std::size_t>(r.row) * n + j];
    }
    return true;
  });
}

const char* result_text(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "NLOPT_SUCCESS";
    case NLOPT_STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED: return "NLOPT_FTOL_REACHED";
    case NLOPT_XTOL_REACHED: return "NLOPT_XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
    case NLOPT_FAILURE: return "NLOPT_FAILURE";
    case NLOPT_INVALID_ARGS: return "NLOPT_INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP: return "NLOPT_FORCED_STOP";
    default: return "unknown NLopt result";
  }
}

}  // namespace

ParameterSpec NloptBackend::parameters() {
  ParameterSpec s("NLopt gradient-based local optimization (dense derivatives).");
  s.enumeration("algorithm", {"slsqp", "ccsaq", "mma"}, "slsqp",
                "NLopt algorithm: SLSQP (equalities and inequalities), or CCSAQ / MMA "
                "(inequalities and bounds only).");
  s.real("xtol_rel", 1e-10, "1", "Relative tolerance on the variables.").above(0);
  s.real("ftol_rel", 1e-14, "1", "Relative tolerance on the objective.").above(0);
  s.real("constraint_tol", 1e-8, "1",
         "Constraint tolerance: also the largest violation a result may have to count as solved.")
      .above(0);
  s.integer("max_eval", 2000, "Maximum number of objective evaluations.").at_least(1);
  s.real("max_time", 0.0, "s", "Wall-time limit; 0 for none.").at_least(0);
  return s;
}

NloptBackend::NloptBackend(const Parameters& p)
    : algorithm_(p.get_string("algorithm")),
      xtol_rel_(p.get_real("xtol_rel")),
      ftol_rel_(p.get_real("ftol_rel")),
      constraint_tol_(p.get_real("constraint_tol")),
      max_time_(p.get_real("max_time")),
      max_eval_(static_cast<int>(p.get_int("max_eval"))) {}

NlpResult NloptBackend::solve(NlpProblem& problem, const NlpWarmStart*) const {
  Bridge b;
  b.problem = &problem;
  b.n = problem.num_variables();
  b.m = problem.num_constraints();
  std::vector<double> xl(b.n), xu(b.n), gl(b.m), gu(b.m);
  b.g.resize(b.m);
  problem.bounds(xl, xu, gl, gu);
  RowBlock equalities{&b, {}}, inequalities{&b, {}};
  for (int r = 0; r < b.m; ++r) {
    if (gl[r] == gu[r]) equalities.rows.push_back({r, 1.0, gl[r]});
    else {
      if (std::isfinite(gu[r])) inequalities.rows.push_back({r, 1.0, gu[r]});
      if (std::isfinite(gl[r])) inequalities.rows.push_back({r, -1.0, gl[r]});
    }
  }
  const nlopt_algorithm alg = algorithm_ == "slsqp"   ? NLOPT_LD_SLSQP
                              : algorithm_ == "ccsaq" ? NLOPT_LD_CCSAQ
                                                      : NLOPT_LD_MMA;
  if (alg != NLOPT_LD_SLSQP && !equalities.rows.empty())
    throw InputError(fmt::format("nlopt: algorithm '{}' cannot handle the problem's {} equality "
                                 "constraints; use slsqp", algorithm_, equalities.rows.size()));
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(alg, b.n), &nlopt_destroy);
  b.opt = opt.get();
  nlopt_set_lower_bounds(b.opt, xl.data());
  nlopt_set_upper_bounds(b.opt, xu.data());
  nlopt_set_min_objective(b.opt, objective_cb, &b);
  if (!equalities.rows.empty()) {
    std::vector<double> tol(equalities.rows.size(), constraint_tol_);
    nlopt_add_equality_mconstraint(b.opt, tol.size(), rows_cb, &equalities, tol.data());
  }
  if (!inequalities.rows.empty()) {
    std::vector<double> tol(inequalities.rows.size(), constraint_tol_);
    nlopt_add_inequality_mconstraint(b.opt, tol.size(), rows_cb, &inequalities, tol.data());
  }
  nlopt_set_xtol_rel(b.opt, xtol_rel_);
  nlopt_set_ftol_rel(b.opt, ftol_rel_);
  nlopt_set_maxeval(b.opt, max_eval_);
  if (max_time_ > 0) nlopt_set_maxtime(b.opt, max_time_);

  NlpResult r;
  r.x.resize(b.n);
  problem.initial_point(r.x);
  for (int i = 0; i < b.n; ++i) r.x[i] = std::clamp(r.x[i], xl[i], xu[i]);
  const std::clock_t c0 = std::clock();
  double f = HUGE_VAL;
  const nlopt_result res = nlopt_optimize(b.opt, r.x.data(), &f);
  r.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  if (b.error) std::rethrow_exception(b.error);  // after NLopt has returned

  r.objective = f;
  r.iterations = nlopt_get_numevals(b.opt);
  r.solver_status = result_text(res);
  r.lambda.assign(b.m, 0.0);
  // Largest violation of the constraints at the result.
  double violation = 0;
  if (b.m > 0 && !b.failed && b.evaluate_constraints(r.x.data(), false))
    for (int k = 0; k < b.m; ++k) violation = std::max({violation, gl[k] - b.g[k], b.g[k] - gu[k]});
  if (b.failed) r.status = NlpStatus::evaluation_error;
  else if (res == NLOPT_FORCED_STOP) r.status = NlpStatus::stopped;
  else if (res == NLOPT_MAXEVAL_REACHED || res == NLOPT_MAXTIME_REACHED) r.status = NlpStatus::iteration_limit;
  else if (violation > 10 * constraint_tol_) r.status = NlpStatus::infeasible;
  else if (res == NLOPT_SUCCESS || res == NLOPT_FTOL_REACHED || res == NLOPT_XTOL_REACHED ||
           res == NLOPT_STOPVAL_REACHED)
    r.status = NlpStatus::solved;
  else if (res == NLOPT_ROUNDOFF_LIMITED) r.status = NlpStatus::solved_acceptable;
  else r.status = NlpStatus::failed;
  if (violation > 0) r.solver_status += fmt::format(" (max constraint violation {:.3g})", violation);
  return r;
}

}  // namespace kitewake::solvers
