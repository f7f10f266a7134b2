#pragma once
// Ipopt's TNLP over a kitewake NlpProblem. Every callback catches whatever the
// problem throws, keeps it and tells Ipopt the evaluation failed (or asks it to
// stop), so no exception unwinds through Ipopt's frames; IpoptBackend
// rethrows it after OptimizeTNLP returns (DESIGN: plugin ABI).

#include <coin/IpTNLP.hpp>
#include <exception>

#include "kitewake/interfaces/nlp_backend.hpp"

namespace kitewake::solvers {

class TnlpAdapter final : public Ipopt::TNLP {
 public:
  TnlpAdapter(NlpProblem& problem, const NlpWarmStart* warm, bool exact_hessian);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  NlpResult& result() { return result_; }
  bool finalized() const { return finalized_; }
  std::exception_ptr error() const { return error_; }
  bool evaluation_failed() const { return evaluation_failed_; }

 private:
  template <class F>
  bool guarded(F&& f);

  NlpProblem& problem_;
  const NlpWarmStart* warm_;
  bool exact_hessian_;
  int n_ = 0, m_ = 0;
  NlpResult result_;
  bool finalized_ = false;
  bool evaluation_failed_ = false;
  std::exception_ptr error_;
};

}  // namespace kitewake::solvers
