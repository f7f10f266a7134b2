#include "kitewake/ocp/nlp_sensitivity.hpp"

#include <fmt/format.h>
#include <umfpack.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "kitewake/core/error.hpp"

namespace kitewake {

namespace {

// A sparse matrix in compressed columns, assembled from triplets (duplicates summed).
struct Csc {
  int n = 0;
  std::vector<int> start, row;
  std::vector<double> value;
};

Csc compress(int n, const std::vector<int>& ri, const std::vector<int>& ci, const std::vector<double>& v) {
  Csc a;
  a.n = n;
  a.start.assign(n + 1, 0);
  a.row.resize(ri.size());
  a.value.resize(ri.size());
  std::vector<int> map(ri.size());
  const int status = umfpack_di_triplet_to_col(n, n, static_cast<int>(ri.size()), ri.data(), ci.data(), v.data(),
                                               a.start.data(), a.row.data(), a.value.data(), map.data());
  if (status != UMFPACK_OK) throw RunError(fmt::format("sensitivity: assembling the KKT matrix failed (UMFPACK {})", status));
  a.row.resize(a.start[n]);
  a.value.resize(a.start[n]);
  return a;
}

// One LU factorization, many right-hand sides.
class Lu {
 public:
  explicit Lu(const Csc& a) : a_(a) {
    int s = umfpack_di_symbolic(a.n, a.n, a.start.data(), a.row.data(), a.value.data(), &symbolic_, nullptr, nullptr);
    if (s == UMFPACK_OK) s = umfpack_di_numeric(a.start.data(), a.row.data(), a.value.data(), symbolic_, &numeric_,
                                                 nullptr, nullptr);
    if (s != UMFPACK_OK)
      throw RunError(s == UMFPACK_WARNING_singular_matrix
                         ? std::string("sensitivity: the KKT matrix at the solution is singular (the active "
                                       "constraints' gradients are dependent, or the reduced Hessian is)")
                         : fmt::format("sensitivity: the KKT factorization failed (UMFPACK {})", s));
  }
  ~Lu() {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  }
  Lu(const Lu&) = delete;
  Lu& operator=(const Lu&) = delete;
  std::vector<double> solve(const std::vector<double>& b) const {
    std::vector<double> x(b.size());
    const int s = umfpack_di_solve(UMFPACK_A, a_.start.data(), a_.row.data(), a_.value.data(), x.data(), b.data(),
                                   numeric_, nullptr, nullptr);
    if (s != UMFPACK_OK) throw RunError(fmt::format("sensitivity: the KKT solve failed (UMFPACK {})", s));
    return x;
  }

 private:
  const Csc& a_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
};

// The largest |K x - b| of a solve.
double solve_residual(const Csc& K, const std::vector<double>& x, const std::vector<double>& b) {
  std::vector<double> res(K.n, 0.0);
  for (int c = 0; c < K.n; ++c)
    for (int e = K.start[c]; e < K.start[c + 1]; ++e) res[K.row[e]] += K.value[e] * x[c];
  double worst = 0;
  for (int k = 0; k < K.n; ++k) worst = std::max(worst, std::abs(res[k] - b[k]));
  return worst;
}

// The NLP evaluated at the solution, in the solver's scaled variables.
struct AtSolution {
  int n = 0, m = 0;
  std::vector<double> y, yl, yu, gl, gu, g, grad, jv, hv;
  const SparsityPattern* jp = nullptr;
  const SparsityPattern* hp = nullptr;
};

AtSolution evaluate_at_solution(BlockNlp& nlp, std::span<const double> x, const NlpResult& r) {
  AtSolution a;
  a.n = nlp.num_variables(), a.m = nlp.num_constraints();
  if (static_cast<int>(r.lambda.size()) != a.m || static_cast<int>(r.z_lower.size()) != a.n ||
      static_cast<int>(r.z_upper.size()) != a.n)
    throw RunError("sensitivity: the solver returned no multipliers for this problem");
  a.y = nlp.to_scaled(x);
  a.yl.resize(a.n), a.yu.resize(a.n), a.gl.resize(a.m), a.gu.resize(a.m), a.g.resize(a.m), a.grad.resize(a.n);
  nlp.bounds(a.yl, a.yu, a.gl, a.gu);
  if (!nlp.constraints(a.y, a.g) || !nlp.gradient(a.y, a.grad))
    throw RunError("sensitivity: the problem cannot be evaluated at the solution: " + nlp.last_error);
  a.jp = &nlp.jacobian_pattern(), a.hp = &nlp.hessian_pattern();
  a.jv.resize(a.jp->nnz()), a.hv.resize(a.hp->nnz());
  if (!nlp.jacobian(a.y, a.jv) || !nlp.hessian(a.y, 1.0, r.lambda, a.hv))
    throw RunError("sensitivity: no derivatives at the solution: " + nlp.last_error);
  return a;
}

// Which bounds and rows are held. At an interior-point solution every
// inequality has slack * |multiplier| about mu, so neither alone decides: an
// inequality is active when its slack is small against its multiplier in
// the same units, slack < |lambda| |J_row|^2 (invariant to the row's
// scaling), inactive when it is large, and weakly active in between (a
// factor weak_factor either way), where the two are of one size; a weakly
// active one is held, as an active one.
struct ActiveSet {
  enum class Var { free, parameter, held };
  std::vector<Var> kind;
  std::vector<int> column;        // a free variable's index in the KKT system, else -1
  std::vector<char> lower_held;   // a held variable: at its lower bound (else upper)
  std::vector<int> row;           // an active row's index in the KKT system, else -1
  std::vector<char> upper_row;    // an inequality nearer its upper bound
  int free = 0, active = 0;
};

ActiveSet classify(const AtSolution& a, const NlpResult& r, const std::set<int>& params,
                   const SensitivityOptions& opt, NlpSensitivity& out) {
  enum class Status { inactive, weak, active };
  const double weak = opt.weak_factor;
  auto status = [&](double slack, double multiplier, double norm2) {
    const double ratio = slack / std::max(std::abs(multiplier) * norm2, 1e-300);
    return ratio < 1 / weak ? Status::active : ratio > weak ? Status::inactive : Status::weak;
  };
  std::vector<double> row_norm2(a.m, 0.0);
  for (std::size_t e = 0; e < a.jp->nnz(); ++e) row_norm2[a.jp->rows[e]] += a.jv[e] * a.jv[e];
  ActiveSet s;
  s.kind.assign(a.n, ActiveSet::Var::free), s.column.assign(a.n, -1), s.lower_held.assign(a.n, 0);
  for (int i = 0; i < a.n; ++i) {
    if (params.count(i)) s.kind[i] = ActiveSet::Var::parameter;
    else if (a.yl[i] == a.yu[i]) s.kind[i] = ActiveSet::Var::held;
    else {
      const bool lower = a.y[i] - a.yl[i] < a.yu[i] - a.y[i];
      const Status st = lower ? status(a.y[i] - a.yl[i], r.z_lower[i], 1.0) : status(a.yu[i] - a.y[i], r.z_upper[i], 1.0);
      if (st != Status::inactive) s.kind[i] = ActiveSet::Var::held, s.lower_held[i] = lower;
      if (st == Status::weak) ++out.weakly_active;
    }
    if (s.kind[i] == ActiveSet::Var::free) s.column[i] = s.free++;
    else if (s.kind[i] == ActiveSet::Var::held) ++out.fixed_variables;
  }
  out.free_variables = s.free;
  s.row.assign(a.m, -1), s.upper_row.assign(a.m, 0);
  for (int k = 0; k < a.m; ++k) {
    Status st = Status::active;
    if (a.gl[k] != a.gu[k]) {
      const bool lower = a.g[k] - a.gl[k] < a.gu[k] - a.g[k];
      st = status(lower ? a.g[k] - a.gl[k] : a.gu[k] - a.g[k], r.lambda[k], row_norm2[k]);
      s.upper_row[k] = !lower;
      if (st == Status::weak) ++out.weakly_active;
    }
    if (st == Status::inactive) continue;
    s.row[k] = s.free + s.active++;
  }
  out.active_rows = s.active;
  return s;
}

// The KKT matrix over (free variables, active rows):
//   [ H_FF  J_AF^T ]
//   [ J_AF  -delta ]
// with -delta on the multipliers' diagonal (Ipopt's delta_c): the OCPs'
// equality rows are dependent where an invariant and periodicity meet, which
// leaves the multipliers undetermined but not the step; a tiny delta picks
// one of them and moves dx by O(delta).
Csc kkt_matrix(const AtSolution& a, const ActiveSet& s, const SensitivityOptions& opt) {
  std::vector<int> ri, ci;
  std::vector<double> vv;
  auto add = [&](int i, int j, double v) { ri.push_back(i), ci.push_back(j), vv.push_back(v); };
  // The Hessian's pattern holds one triangle: each entry stands for (a, b) and (b, a).
  auto hessian_entry = [&](int u, int w, double v) {
    if (s.column[u] >= 0 && s.column[w] >= 0) add(s.column[u], s.column[w], v);
  };
  const SparsityPattern& hp = *a.hp;
  for (std::size_t e = 0; e < hp.nnz(); ++e) {
    hessian_entry(hp.rows[e], hp.cols[e], a.hv[e]);
    if (hp.rows[e] != hp.cols[e]) hessian_entry(hp.cols[e], hp.rows[e], a.hv[e]);
  }
  const SparsityPattern& jp = *a.jp;
  for (std::size_t e = 0; e < jp.nnz(); ++e) {
    const int k = jp.rows[e], i = jp.cols[e];
    if (s.row[k] < 0) continue;
    if (s.column[i] >= 0) add(s.row[k], s.column[i], a.jv[e]), add(s.column[i], s.row[k], a.jv[e]);
  }
  const int dim = s.free + s.active;
  for (int k = s.free; k < dim; ++k) add(k, k, -opt.constraint_regularization);
  return compress(dim, ri, ci, vv);
}

// The step of one parameter p: the KKT system's solution for p's columns of
// H and J (BlockNlp::parameter_columns: a parameter variable has none in the
// patterns), as dy (scaled) and the active rows' multiplier rates; the
// largest residual of the solve goes to `residual`.
struct Step {
  // kkt_solution: the free variables' steps, then the active rows'
  // multiplier rates (per unit SI p).
  std::vector<double> dy, kkt_solution;
  BlockNlp::ParameterColumns columns;
  double dyp = 0;  // a unit SI change of p, scaled
};

Step step_for(BlockNlp& nlp, std::span<const double> x, const NlpResult& r, int p, const AtSolution& a,
              const ActiveSet& s, const Csc& K, const Lu& lu, double& residual) {
  Step st;
  st.dyp = 1.0 / nlp.variables()[p].scale;
  st.columns = nlp.parameter_columns(x, p, 1.0, r.lambda);
  const int dim = s.free + s.active;
  std::vector<double> b(dim, 0.0);
  for (int i = 0; i < a.n; ++i)
    if (s.column[i] >= 0) b[s.column[i]] -= st.columns.hessian[i] * st.dyp;
  for (int k = 0; k < a.m; ++k)
    if (s.row[k] >= 0) b[s.row[k]] -= st.columns.jacobian[k] * st.dyp;
  st.kkt_solution = lu.solve(b);
  residual = std::max(residual, solve_residual(K, st.kkt_solution, b));
  st.dy.assign(a.n, 0.0);
  for (int i = 0; i < a.n; ++i)
    if (s.column[i] >= 0) st.dy[i] = st.kkt_solution[s.column[i]];
  st.dy[p] = st.dyp;
  return st;
}

// Where the active set changes, up and down in p: inactive rows and bounds
// reach their bound at dp = slack / rate; an active row's or held variable's
// multiplier reaches zero at dp = multiplier / rate.
void active_set_range(const BlockNlp& nlp, const NlpResult& r, const std::set<int>& params, const AtSolution& a,
                      const ActiveSet& s, const Step& st, ParameterSensitivity& out) {
  const auto& V = nlp.variables();
  const auto& C = nlp.constraints_info();
  const SparsityPattern& jp = *a.jp;
  const SparsityPattern& hp = *a.hp;
  std::vector<double> dg(a.m, 0.0), dz(a.n, 0.0);
  for (std::size_t e = 0; e < jp.nnz(); ++e)
    if (!params.count(jp.cols[e])) dg[jp.rows[e]] += a.jv[e] * st.dy[jp.cols[e]];
  for (int k = 0; k < a.m; ++k) dg[k] += st.columns.jacobian[k] * st.dyp;
  // d(grad L) for the held variables: H dy + J^T dlambda (their multipliers'
  // rates; dy and dlambda are per unit SI p, like dg).
  for (std::size_t e = 0; e < hp.nnz(); ++e) {
    const int i = hp.rows[e], c = hp.cols[e];
    if (params.count(i) || params.count(c)) continue;
    dz[i] += a.hv[e] * st.dy[c];
    if (i != c) dz[c] += a.hv[e] * st.dy[i];
  }
  for (int i = 0; i < a.n; ++i) dz[i] += st.columns.hessian[i] * st.dyp;
  for (std::size_t e = 0; e < jp.nnz(); ++e)
    if (s.row[jp.rows[e]] >= 0) dz[jp.cols[e]] += a.jv[e] * st.kkt_solution[s.row[jp.rows[e]]];
  out.valid_up = out.valid_down = std::numeric_limits<double>::infinity();
  auto limit = [&](double rate, double room, bool toward_up, const std::string& what) {
    // `room` >= 0 is how far the quantity may move in the direction that
    // changes the active set; `rate` its change per unit SI p.
    if (rate == 0) return;
    const double dp = room / std::abs(rate);
    const bool up = (rate > 0) == toward_up;
    double& v = up ? out.valid_up : out.valid_down;
    if (dp < v) v = dp, (up ? out.limit_up : out.limit_down) = what;
  };
  for (int k = 0; k < a.m; ++k) {
    if (s.row[k] < 0) {  // inactive: how far to each bound
      if (a.gu[k] < 1e19) limit(dg[k], a.gu[k] - a.g[k], true, C[k].name);
      if (a.gl[k] > -1e19) limit(dg[k], a.g[k] - a.gl[k], false, C[k].name);
    } else if (a.gl[k] != a.gu[k]) {  // active inequality: its multiplier to zero
      limit(st.kkt_solution[s.row[k]], std::abs(r.lambda[k]), !s.upper_row[k], C[k].name + " (multiplier)");
    }
  }
  for (int i = 0; i < a.n; ++i) {
    if (s.kind[i] == ActiveSet::Var::free) {
      if (a.yu[i] < 1e19) limit(st.dy[i], a.yu[i] - a.y[i], true, V[i].name);
      if (a.yl[i] > -1e19) limit(st.dy[i], a.y[i] - a.yl[i], false, V[i].name);
    } else if (s.kind[i] == ActiveSet::Var::held && a.yl[i] != a.yu[i]) {
      const bool lower = s.lower_held[i];
      const double z = lower ? r.z_lower[i] : r.z_upper[i];
      // At a lower bound z_L = (grad L)_i >= 0; it leaves when that falls to zero.
      limit(dz[i], std::abs(z), !lower, V[i].name + " (bound multiplier)");
    }
  }
}

}  // namespace

NlpSensitivity nlp_sensitivity(BlockNlp& nlp, std::span<const double> x, const NlpResult& r,
                               std::span<const int> parameters, const SensitivityOptions& opt) {
  const AtSolution a = evaluate_at_solution(nlp, x, r);
  const auto& V = nlp.variables();
  const std::set<int> params(parameters.begin(), parameters.end());
  for (int p : parameters)
    if (p < 0 || p >= a.n || a.yl[p] != a.yu[p])
      throw InputError(fmt::format("sensitivity: variable {} is not fixed by its bounds, so not a parameter",
                                   p >= 0 && p < a.n ? V[p].name : std::to_string(p)));
  NlpSensitivity out;
  const ActiveSet s = classify(a, r, params, opt, out);
  const Csc K = kkt_matrix(a, s, opt);
  const Lu lu(K);
  for (int p : parameters) {
    const Step st = step_for(nlp, x, r, p, a, s, K, lu, out.residual);
    ParameterSensitivity ps;
    ps.variable = p;
    ps.dx.resize(a.n);
    for (int i = 0; i < a.n; ++i) ps.dx[i] = st.dy[i] * V[i].scale;
    // The envelope theorem: d f*/d p = d L / d p = (grad f + J^T lambda)_p.
    double dl = st.columns.gradient;
    for (int k = 0; k < a.m; ++k) dl += st.columns.jacobian[k] * r.lambda[k];
    ps.objective = dl * st.dyp;
    for (int i = 0; i < a.n; ++i)
      if (!params.count(i)) ps.objective_direct += a.grad[i] * st.dy[i];
    ps.objective_direct += st.columns.gradient * st.dyp;
    active_set_range(nlp, r, params, a, s, st, ps);
    out.parameters.push_back(std::move(ps));
  }
  return out;
}

ValueCurvature value_curvature(BlockNlp& nlp, std::span<const double> x, const NlpResult& r,
                               std::span<const int> variables, const SensitivityOptions& opt) {
  const AtSolution a = evaluate_at_solution(nlp, x, r);
  const auto& V = nlp.variables();
  for (int q : variables)
    if (q < 0 || q >= a.n || a.yl[q] == a.yu[q])
      throw InputError(fmt::format("flat directions: variable {} is fixed, not a free quantity",
                                   q >= 0 && q < a.n ? V[q].name : std::to_string(q)));
  NlpSensitivity counts;
  const ActiveSet s = classify(a, r, {}, opt, counts);
  const Csc K = kkt_matrix(a, s, opt);
  const Lu lu(K);
  ValueCurvature out;
  out.variables.assign(variables.begin(), variables.end());
  const int k = static_cast<int>(variables.size()), dim = s.free + s.active;
  std::vector<int> free_q;  // positions in `variables` of the free ones
  for (int i = 0; i < k; ++i) {
    out.free.push_back(s.column[variables[i]] >= 0);
    if (out.free.back()) free_q.push_back(i);
  }
  // S = the free quantities' block of K^{-1}, in the solver's scaled variables.
  const int kf = static_cast<int>(free_q.size());
  Eigen::MatrixXd S(kf, kf);
  out.valid_up.assign(k, 0.0), out.valid_down.assign(k, 0.0), out.limit_up.assign(k, ""), out.limit_down.assign(k, "");
  for (int j = 0; j < kf; ++j) {
    std::vector<double> b(dim, 0.0);
    b[s.column[variables[free_q[j]]]] = 1.0;
    const auto u = lu.solve(b);
    out.residual = std::max(out.residual, solve_residual(K, u, b));
    for (int i = 0; i < kf; ++i) S(i, j) = u[s.column[variables[free_q[i]]]];
    // Held alone at q* + dq: K (dy, dlambda) = (mu e_q, 0) with mu such that
    // dy_q is one SI unit of q, the step's first-order path, whose range
    // the parameters' rule gives (no parameter columns: the hold's own row
    // acts on q alone, which is free).
    const int qj = variables[free_q[j]];
    Step st;
    st.columns.jacobian.assign(a.m, 0.0), st.columns.hessian.assign(a.n, 0.0);
    const double mu = 1.0 / (V[qj].scale * u[s.column[qj]]);
    st.kkt_solution.resize(dim);
    for (int i = 0; i < dim; ++i) st.kkt_solution[i] = mu * u[i];
    st.dy.assign(a.n, 0.0);
    for (int i = 0; i < a.n; ++i)
      if (s.column[i] >= 0) st.dy[i] = st.kkt_solution[s.column[i]];
    ParameterSensitivity range;
    active_set_range(nlp, r, {}, a, s, st, range);
    out.valid_up[free_q[j]] = range.valid_up, out.valid_down[free_q[j]] = range.valid_down;
    out.limit_up[free_q[j]] = range.limit_up, out.limit_down[free_q[j]] = range.limit_down;
  }
  // C = S^{-1} (symmetric; S is the inverse reduced Hessian's block), per SI
  // unit: y = x / scale, so d^2/dx_i dx_j = d^2/dy_i dy_j / (scale_i scale_j).
  const Eigen::MatrixXd C = kf > 0 ? Eigen::MatrixXd(S.inverse()) : Eigen::MatrixXd();
  out.hessian.assign(k, std::vector<double>(k, 0.0));
  out.inverse.assign(k, std::vector<double>(k, 0.0));
  out.alone.assign(k, 0.0);
  for (int i = 0; i < kf; ++i) {
    const int qi = free_q[i];
    const double si = V[variables[qi]].scale;
    out.alone[qi] = 1.0 / S(i, i) / (si * si);
    for (int j = 0; j < kf; ++j) {
      const int qj = free_q[j];
      out.hessian[qi][qj] = 0.5 * (C(i, j) + C(j, i)) / (si * V[variables[qj]].scale);
      out.inverse[qi][qj] = 0.5 * (S(i, j) + S(j, i)) * si * V[variables[qj]].scale;
    }
  }
  double f = 0;
  if (!nlp.objective(a.y, f)) throw RunError("flat directions: the objective cannot be evaluated at the solution");
  out.objective = f;
  return out;
}

}  // namespace kitewake
