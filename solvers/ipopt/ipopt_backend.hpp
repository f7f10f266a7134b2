#pragma once
// The `ipopt` NLP backend: Ipopt 3.11 (Debian 12; MUMPS is its only linear
// solver there) with the exact Hessian or its L-BFGS approximation.

#include <coin/IpIpoptApplication.hpp>

#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::solvers {

class IpoptBackend final : public NlpBackend {
 public:
  explicit IpoptBackend(const Parameters& p);
  static ParameterSpec parameters();
  NlpResult solve(NlpProblem& problem, const NlpWarmStart* warm) const override;

 private:
  // A fresh application with every option applied; throws InputError naming
  // an option Ipopt rejects.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> application(bool exact_hessian, bool warm) const;

  OptionMap options_;  // typed parameters first, then the pass-through map
  bool exact_hessian_;
  bool pord_ = false;  // mumps_pivot_order: pord (MUMPS' automatic choice where PORD cannot order)
  int blas_threads_;
};

}  // namespace kitewake::solvers
