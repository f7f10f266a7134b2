#include "tnlp_adapter.hpp"

#include <algorithm>
#include <span>

namespace kitewake::solvers {

TnlpAdapter::TnlpAdapter(NlpProblem& problem, const NlpWarmStart* warm, bool exact_hessian)
    : problem_(problem), warm_(warm), exact_hessian_(exact_hessian) {
  n_ = problem.num_variables();
  m_ = problem.num_constraints();
  result_.x.assign(n_, 0.0);
  result_.lambda.assign(m_, 0.0);
  result_.z_lower.assign(n_, 0.0);
  result_.z_upper.assign(n_, 0.0);
  problem.initial_point(result_.x);  // the last iterate, should Ipopt fail before it starts
}

template <class F>
bool TnlpAdapter::guarded(F&& f) {
  if (error_) return false;
  try {
    const bool ok = f();
    if (!ok) evaluation_failed_ = true;
    return ok;
  } catch (...) {
    error_ = std::current_exception();
    return false;
  }
}

bool TnlpAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                               Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  return guarded([&] {
    n = n_;
    m = m_;
    nnz_jac_g = static_cast<Ipopt::Index>(problem_.jacobian_pattern().nnz());
    nnz_h_lag = exact_hessian_ ? static_cast<Ipopt::Index>(problem_.hessian_pattern().nnz()) : 0;
    index_style = C_STYLE;
    return true;
  });
}

bool TnlpAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                  Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  return guarded([&] {
    problem_.bounds({x_l, static_cast<std::size_t>(n)}, {x_u, static_cast<std::size_t>(n)},
                    {g_l, static_cast<std::size_t>(m)}, {g_u, static_cast<std::size_t>(m)});
    // Ipopt's infinity is +-1e19 (nlp_lower/upper_bound_inf).
    auto clip = [](double* v, std::size_t k) {
      for (std::size_t i = 0; i < k; ++i) v[i] = std::clamp(v[i], -1e20, 1e20);
    };
    clip(x_l, n), clip(x_u, n), clip(g_l, m), clip(g_u, m);
    return true;
  });
}

bool TnlpAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                     Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                     bool init_lambda, Ipopt::Number* lambda) {
  return guarded([&] {
    if (init_x) problem_.initial_point({x, static_cast<std::size_t>(n)});
    auto fill = [](Ipopt::Number* dst, const std::vector<double>* src, Ipopt::Index k) {
      for (Ipopt::Index i = 0; i < k; ++i)
        dst[i] = (src && static_cast<Ipopt::Index>(src->size()) == k) ? (*src)[i] : 0.0;
    };
    if (init_z) {
      fill(z_L, warm_ ? &warm_->z_lower : nullptr, n);
      fill(z_U, warm_ ? &warm_->z_upper : nullptr, n);
    }
    if (init_lambda) fill(lambda, warm_ ? &warm_->lambda : nullptr, m);
    return true;
  });
}

bool TnlpAdapter::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) {
  return guarded([&] { return problem_.objective({x, static_cast<std::size_t>(n)}, f); });
}

bool TnlpAdapter::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) {
  return guarded([&] {
    return problem_.gradient({x, static_cast<std::size_t>(n)}, {g, static_cast<std::size_t>(n)});
  });
}

bool TnlpAdapter::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
  return guarded([&] {
    return problem_.constraints({x, static_cast<std::size_t>(n)}, {g, static_cast<std::size_t>(m)});
  });
}

bool TnlpAdapter::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index,
                             Ipopt::Index nele, Ipopt::Index* iRow, Ipopt::Index* jCol,
                             Ipopt::Number* values) {
  return guarded([&] {
    if (!values) {
      const auto& p = problem_.jacobian_pattern();
      std::copy(p.rows.begin(), p.rows.end(), iRow);
      std::copy(p.cols.begin(), p.cols.end(), jCol);
      return true;
    }
    return problem_.jacobian({x, static_cast<std::size_t>(n)}, {values, static_cast<std::size_t>(nele)});
  });
}

bool TnlpAdapter::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                         Ipopt::Index m, const Ipopt::Number* lambda, bool, Ipopt::Index nele,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!exact_hessian_) return false;
  return guarded([&] {
    if (!values) {
      const auto& p = problem_.hessian_pattern();
      std::copy(p.rows.begin(), p.rows.end(), iRow);
      std::copy(p.cols.begin(), p.cols.end(), jCol);
      return true;
    }
    return problem_.hessian({x, static_cast<std::size_t>(n)}, obj_factor,
                            {lambda, static_cast<std::size_t>(m)}, {values, static_cast<std::size_t>(nele)});
  });
}

void TnlpAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                    const Ipopt::Number* z_L, const Ipopt::Number* z_U,
                                    Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                                    Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  finalized_ = true;
  if (x) result_.x.assign(x, x + n);
  if (z_L) result_.z_lower.assign(z_L, z_L + n);
  if (z_U) result_.z_upper.assign(z_U, z_U + n);
  if (lambda) result_.lambda.assign(lambda, lambda + m);
  result_.objective = obj_value;
}

bool TnlpAdapter::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj,
                                        Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                                        Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                        Ipopt::Index, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  if (error_) return false;
  try {
    return problem_.on_iteration(IterationInfo{iter, obj, inf_pr, inf_du, mu});
  } catch (...) {
    error_ = std::current_exception();
    return false;
  }
}

}  // namespace kitewake::solvers
