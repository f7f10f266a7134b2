#pragma once
// The `nlopt` NLP backend: NLopt's gradient-based local algorithms through its
// C API (SLSQP by default; DESIGN: AUGLAG+LBFGS is fragile, SLSQP works on
// small problems). Dense: meant for the no-induction case and small problems.

#include <string>

#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::solvers {

class NloptBackend final : public NlpBackend {
 public:
  explicit NloptBackend(const Parameters& p);
  static ParameterSpec parameters();
  NlpResult solve(NlpProblem& problem, const NlpWarmStart* warm) const override;

 private:
  std::string algorithm_;
  double xtol_rel_, ftol_rel_, constraint_tol_, max_time_;
  int max_eval_;
};

}  // namespace kitewake::solvers
