#include "kitewake/ocp/nlp_sensitivity.hpp"

#include <fmt/format.h>
#include <umfpack.h>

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

}  // namespace

NlpSensitivity nlp_sensitivity(BlockNlp& nlp, std::span<const double> x, const NlpResult& r,
                               std::span<const int> parameters, const SensitivityOptions& opt) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  if (static_cast<int>(r.lambda.size()) != m || static_cast<int>(r.z_lower.size()) != n ||
      static_cast<int>(r.z_upper.size()) != n)
    throw RunError("sensitivity: the solver returned no multipliers for this problem");
  const std::vector<double> y = nlp.to_scaled(x);
  std::vector<double> yl(n), yu(n), gl(m), gu(m), g(m), grad(n);
  nlp.bounds(yl, yu, gl, gu);
  if (!nlp.constraints(y, g) || !nlp.gradient(y, grad))
    throw RunError("sensitivity: the problem cannot be evaluated at the solution: " + nlp.last_error);
  const SparsityPattern& jp = nlp.jacobian_pattern();
  const SparsityPattern& hp = nlp.hessian_pattern();
  std::vector<double> jv(jp.nnz()), hv(hp.nnz());
  if (!nlp.jacobian(y, jv) || !nlp.hessian(y, 1.0, r.lambda, hv))
    throw RunError("sensitivity: no derivatives at the solution: " + nlp.last_error);
  const auto& V = nlp.variables();
  const auto& C = nlp.constraints_info();
  const std::set<int> params(parameters.begin(), parameters.end());
  for (int p : parameters)
    if (p < 0 || p >= n || yl[p] != yu[p])
      throw InputError(fmt::format("sensitivity: variable {} is not fixed by its bounds, so not a parameter",
                                   p >= 0 && p < n ? V[p].name : std::to_string(p)));

  NlpSensitivity out;
  // Which bounds and rows are active. At an interior-point solution every
  // inequality has slack * |multiplier| about mu, so neither alone decides:
  // an inequality is active when its slack is small against its multiplier
  // in the same units, slack < |lambda| |J_row|^2 (invariant to the row's
  // scaling), inactive when it is large, and weakly active in between
  // (a factor kWeak either way), where the two are of one size.
  const double kWeak = opt.weak_factor;
  std::vector<double> row_norm2(m, 0.0);
  for (std::size_t e = 0; e < jp.nnz(); ++e) row_norm2[jp.rows[e]] += jv[e] * jv[e];
  enum class Status { inactive, weak, active };
  auto status = [&](double slack, double multiplier, double norm2) {
    const double ratio = slack / std::max(std::abs(multiplier) * norm2, 1e-300);
    return ratio < 1 / kWeak ? Status::active : ratio > kWeak ? Status::inactive : Status::weak;
  };
  // Variables: free (index in the KKT system), or held (parameters, fixed,
  // at an active bound, strongly or weakly).
  enum class Var { free, parameter, held };
  std::vector<Var> kind(n, Var::free);
  std::vector<int> col(n, -1);
  std::vector<char> lower_held(n, 0);
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (params.count(i)) kind[i] = Var::parameter;
    else if (yl[i] == yu[i]) kind[i] = Var::held;
    else {
      const bool lower = y[i] - yl[i] < yu[i] - y[i];
      const Status st = lower ? status(y[i] - yl[i], r.z_lower[i], 1.0) : status(yu[i] - y[i], r.z_upper[i], 1.0);
      if (st != Status::inactive) kind[i] = Var::held, lower_held[i] = lower;
      if (st == Status::weak) ++out.weakly_active;
    }
    if (kind[i] == Var::free) col[i] = nf++;
    else if (kind[i] == Var::held) ++out.fixed_variables;
  }
  out.free_variables = nf;
  // Rows: active (equalities, inequalities at a bound) get a multiplier row.
  std::vector<int> arow(m, -1);
  std::vector<char> upper_row(m, 0);
  int na = 0;
  for (int k = 0; k < m; ++k) {
    Status st = Status::active;
    if (gl[k] != gu[k]) {
      const bool lower = g[k] - gl[k] < gu[k] - g[k];
      st = status(lower ? g[k] - gl[k] : gu[k] - g[k], r.lambda[k], row_norm2[k]);
      upper_row[k] = !lower;
      if (st == Status::weak) ++out.weakly_active;
    }
    if (st == Status::inactive) continue;
    arow[k] = nf + na++;
  }
  out.active_rows = na;

  // The KKT matrix over (free variables, active rows), and the columns of
  // the parameters in H and J for the right-hand sides.
  std::vector<int> ri, ci;
  std::vector<double> vv;
  auto add = [&](int a, int b, double v) { ri.push_back(a), ci.push_back(b), vv.push_back(v); };
  // The Hessian's pattern holds one triangle: each entry stands for (a, b) and (b, a).
  auto hessian_entry = [&](int u, int w, double v) {
    if (col[u] >= 0 && col[w] >= 0) add(col[u], col[w], v);
  };
  for (std::size_t e = 0; e < hp.nnz(); ++e) {
    hessian_entry(hp.rows[e], hp.cols[e], hv[e]);
    if (hp.rows[e] != hp.cols[e]) hessian_entry(hp.cols[e], hp.rows[e], hv[e]);
  }
  for (std::size_t e = 0; e < jp.nnz(); ++e) {
    const int k = jp.rows[e], i = jp.cols[e];
    if (arow[k] < 0) continue;
    if (col[i] >= 0) add(arow[k], col[i], jv[e]), add(col[i], arow[k], jv[e]);
  }
  const int dim = nf + na;
  // -delta on the diagonal of the multiplier block (Ipopt's delta_c): the
  // OCPs' equality rows are dependent where an invariant and periodicity
  // meet, which leaves the multipliers undetermined but not the step; a tiny
  // delta picks one of them and moves dx by O(delta).
  for (int k = nf; k < dim; ++k) add(k, k, -opt.constraint_regularization);
  const Csc K = compress(dim, ri, ci, vv);
  const Lu lu(K);

  for (int p : parameters) {
    ParameterSensitivity s;
    s.variable = p;
    const double dyp = 1.0 / V[p].scale;  // a unit SI change of p
    // The parameter's columns of H, J and grad f (BlockNlp::parameter_columns:
    // a parameter variable has none in the patterns).
    const BlockNlp::ParameterColumns pc = nlp.parameter_columns(x, p, 1.0, r.lambda);
    std::vector<double> b(dim, 0.0);
    for (int i = 0; i < n; ++i)
      if (col[i] >= 0) b[col[i]] -= pc.hessian[i] * dyp;
    for (int k = 0; k < m; ++k)
      if (arow[k] >= 0) b[arow[k]] -= pc.jacobian[k] * dyp;
    const std::vector<double> sol = lu.solve(b);
    // Residual of the solve, K sol - b.
    std::vector<double> res(dim, 0.0);
    for (int c = 0; c < dim; ++c)
      for (int e = K.start[c]; e < K.start[c + 1]; ++e) res[K.row[e]] += K.value[e] * sol[c];
    for (int k = 0; k < dim; ++k) out.residual = std::max(out.residual, std::abs(res[k] - b[k]));
    std::vector<double> dy(n, 0.0);
    for (int i = 0; i < n; ++i)
      if (col[i] >= 0) dy[i] = sol[col[i]];
    dy[p] = dyp;
    s.dx.resize(n);
    for (int i = 0; i < n; ++i) s.dx[i] = dy[i] * V[i].scale;
    // The envelope theorem: d f*/d p = d L / d p = (grad f + J^T lambda)_p.
    double dl = pc.gradient;
    for (int k = 0; k < m; ++k) dl += pc.jacobian[k] * r.lambda[k];
    s.objective = dl * dyp;
    for (int i = 0; i < n; ++i)
      if (!params.count(i)) s.objective_direct += grad[i] * dy[i];
    s.objective_direct += pc.gradient * dyp;
    // Where the active set changes, up and down in p: inactive rows and
    // bounds reach their bound at dp = slack / rate; an active row's or held
    // variable's multiplier reaches zero at dp = multiplier / rate.
    std::vector<double> dg(m, 0.0), dz(n, 0.0);
    for (std::size_t e = 0; e < jp.nnz(); ++e)
      if (!params.count(jp.cols[e])) dg[jp.rows[e]] += jv[e] * dy[jp.cols[e]];
    for (int k = 0; k < m; ++k) dg[k] += pc.jacobian[k] * dyp;
    // d(grad L) for the held variables: H dy + J^T dlambda (their multipliers'
    // rates; the rates dy and dlambda are per unit SI p, like dg).
    for (std::size_t e = 0; e < hp.nnz(); ++e) {
      const int a = hp.rows[e], c = hp.cols[e];
      if (params.count(a) || params.count(c)) continue;
      dz[a] += hv[e] * dy[c];
      if (a != c) dz[c] += hv[e] * dy[a];
    }
    for (int i = 0; i < n; ++i) dz[i] += pc.hessian[i] * dyp;
    for (std::size_t e = 0; e < jp.nnz(); ++e)
      if (arow[jp.rows[e]] >= 0) dz[jp.cols[e]] += jv[e] * sol[arow[jp.rows[e]]];
    s.valid_up = s.valid_down = std::numeric_limits<double>::infinity();
    auto limit = [&](double rate, double room, bool toward_up, const std::string& what) {
      // `room` >= 0 is how far the quantity may move in the direction that
      // changes the active set; `rate` its change per unit SI p.
      if (rate == 0) return;
      const double dp = room / std::abs(rate);
      const bool up = (rate > 0) == toward_up;
      double& v = up ? s.valid_up : s.valid_down;
      if (dp < v) v = dp, (up ? s.limit_up : s.limit_down) = what;
    };
    for (int k = 0; k < m; ++k) {
      if (arow[k] < 0) {  // inactive: how far to each bound
        if (gu[k] < 1e19) limit(dg[k], gu[k] - g[k], true, C[k].name);
        if (gl[k] > -1e19) limit(dg[k], g[k] - gl[k], false, C[k].name);
      } else if (gl[k] != gu[k]) {  // active inequality: its multiplier to zero
        const double dlam = sol[arow[k]];
        limit(dlam, std::abs(r.lambda[k]), !upper_row[k], C[k].name + " (multiplier)");
      }
    }
    for (int i = 0; i < n; ++i) {
      if (kind[i] == Var::free) {
        if (yu[i] < 1e19) limit(dy[i], yu[i] - y[i], true, V[i].name);
        if (yl[i] > -1e19) limit(dy[i], y[i] - yl[i], false, V[i].name);
      } else if (kind[i] == Var::held && yl[i] != yu[i]) {
        const bool lower = lower_held[i];
        const double z = lower ? r.z_lower[i] : r.z_upper[i];
        // At a lower bound z_L = (grad L)_i >= 0; it leaves when that falls to zero.
        limit(dz[i], std::abs(z), !lower, V[i].name + " (bound multiplier)");
      }
    }
    out.parameters.push_back(std::move(s));
  }
  return out;
}

}  // namespace kitewake
