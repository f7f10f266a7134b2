// Conformance checks for NLP-backend plugins: published and closed-form optima.

#include <cmath>
#include <cstdio>
#include <limits>

#include "checks.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"

namespace kitewake::testing::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Hock & Schittkowski (1981), problem 71: min x1 x4 (x1 + x2 + x3) + x3
// s.t. x1 x2 x3 x4 >= 25, sum x_i^2 = 40, 1 <= x <= 5; f* = 17.0140173.
class Hs071 : public NlpProblem {
 public:
  int num_variables() const override { return 4; }
  int num_constraints() const override { return 2; }
  void bounds(std::span<double> xl, std::span<double> xu, std::span<double> gl,
              std::span<double> gu) const override {
    for (int i = 0; i < 4; ++i) xl[i] = 1, xu[i] = 5;
    gl[0] = 25, gu[0] = kInf;
    gl[1] = gu[1] = 40;
  }
  void initial_point(std::span<double> x) const override {
    x[0] = 1, x[1] = 5, x[2] = 5, x[3] = 1;
  }
  bool objective(std::span<const double> x, double& f) override {
    f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
  bool gradient(std::span<const double> x, std::span<double> g) override {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
    return true;
  }
  bool constraints(std::span<const double> x, std::span<double> g) override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return true;
  }
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  bool jacobian(std::span<const double> x, std::span<double> v) override {
    v[0] = x[1] * x[2] * x[3], v[1] = x[0] * x[2] * x[3], v[2] = x[0] * x[1] * x[3], v[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) v[4 + i] = 2 * x[i];
    return true;
  }
  bool has_hessian() const override { return true; }
  const SparsityPattern& hessian_pattern() const override { return hess_; }
  bool hessian(std::span<const double> x, double s, std::span<const double> l, std::span<double> v) override {
    // Lower triangle, row-major: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
    v[0] = s * 2 * x[3] + l[1] * 2;
    v[1] = s * x[3] + l[0] * x[2] * x[3];
    v[2] = l[1] * 2;
    v[3] = s * x[3] + l[0] * x[1] * x[3];
    v[4] = l[0] * x[0] * x[3];
    v[5] = l[1] * 2;
    v[6] = s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    v[7] = s * x[0] + l[0] * x[0] * x[2];
    v[8] = s * x[0] + l[0] * x[0] * x[1];
    v[9] = l[1] * 2;
    return true;
  }

 private:
  SparsityPattern jac_{{0, 0, 0, 0, 1, 1, 1, 1}, {0, 1, 2, 3, 0, 1, 2, 3}};
  SparsityPattern hess_{{0, 1, 1, 2, 2, 2, 3, 3, 3, 3}, {0, 0, 1, 0, 1, 2, 0, 1, 2, 3}};
};

// min (x - 1)^2 + (y - 2)^2  s.t.  x + y = 1: by Lagrange, x = 0, y = 1, f = 2.
// `infeasible` adds x^2 <= -1. `failing` makes every objective evaluation fail.
class SmallProblem : public NlpProblem {
 public:
  SmallProblem(bool infeasible, bool failing) : infeasible_(infeasible), failing_(failing) {
    jac_ = infeasible ? SparsityPattern{{0, 0, 1}, {0, 1, 0}} : SparsityPattern{{0, 0}, {0, 1}};
  }
  int num_variables() const override { return 2; }
  int num_constraints() const override { return infeasible_ ? 2 : 1; }
  void bounds(std::span<double> xl, std::span<double> xu, std::span<double> gl,
              std::span<double> gu) const override {
    xl[0] = xl[1] = -10, xu[0] = xu[1] = 10;
    gl[0] = gu[0] = 1;
    if (infeasible_) gl[1] = -kInf, gu[1] = -1;
  }
  void initial_point(std::span<double> x) const override { x[0] = 3, x[1] = -1; }
  bool objective(std::span<const double> x, double& f) override {
    f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    return !failing_;
  }
  bool gradient(std::span<const double> x, std::span<double> g) override {
    g[0] = 2 * (x[0] - 1), g[1] = 2 * (x[1] - 2);
    return !failing_;
  }
  bool constraints(std::span<const double> x, std::span<double> g) override {
    g[0] = x[0] + x[1];
    if (infeasible_) g[1] = x[0] * x[0];
    return true;
  }
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  bool jacobian(std::span<const double> x, std::span<double> v) override {
    v[0] = v[1] = 1;
    if (infeasible_) v[2] = 2 * x[0];
    return true;
  }

 private:
  bool infeasible_, failing_;
  SparsityPattern jac_;
};

// Solves `p` with the backend built at `variant`. A variant other than the
// defaults may refuse a problem it cannot take with an InputError (NLopt's
// CCSAQ and MMA take no equality constraints): noted, and not checked.
bool solve_at(const Component& c, const ParameterVariant& variant, NlpProblem& p, NlpResult& res) {
  auto* b = dynamic_cast<const NlpBackend*>(&c);
  if (!b) {
    ADD_FAILURE() << "not an NLP backend";
    return false;
  }
  try {
    res = b->solve(p);
    return true;
  } catch (const InputError& e) {
    if (variant.overrides.empty()) ADD_FAILURE() << "the defaults refuse the problem: " << e.what();
    else std::printf("[ note ] not checked at %s: %s\n", variant.label.c_str(), e.what());
    return false;
  }
}

}  // namespace

void register_solver_checks(const PluginRegistry& registry, const PluginRecord& record,
                            const std::string& suite) {
  const PluginRecord* r = &record;
  const PluginRegistry* reg = &registry;
  add_test(suite, "hock_schittkowski_71_published_optimum", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
      Hs071 p;
      NlpResult res;
      if (!solve_at(c, v, p, res)) return;
      ASSERT_TRUE(converged(res.status)) << to_string(res.status) << " (" << res.solver_status << ")";
      EXPECT_NEAR(res.objective, 17.0140173, 1e-6);
      ASSERT_EQ(res.x.size(), 4u);
      EXPECT_NEAR(res.x[0], 1.0, 1e-5);
      EXPECT_NEAR(res.x[1], 4.7429994, 1e-5);
      EXPECT_NEAR(res.x[2], 3.8211503, 1e-5);
      EXPECT_NEAR(res.x[3], 1.3794082, 1e-5);
      EXPECT_GT(res.iterations, 0);
    });
  });
  add_test(suite, "equality_constrained_quadratic_closed_form", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
      SmallProblem p(false, false);
      NlpResult res;
      if (!solve_at(c, v, p, res)) return;
      ASSERT_TRUE(converged(res.status)) << to_string(res.status) << " (" << res.solver_status << ")";
      EXPECT_NEAR(res.x[0], 0.0, 1e-6);
      EXPECT_NEAR(res.x[1], 1.0, 1e-6);
      EXPECT_NEAR(res.objective, 2.0, 1e-6);
    });
  });
  add_test(suite, "infeasible_problem_is_not_reported_solved", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
      SmallProblem p(true, false);
      NlpResult res;
      if (!solve_at(c, v, p, res)) return;
      EXPECT_FALSE(converged(res.status)) << res.solver_status;
      EXPECT_EQ(res.x.size(), 2u) << "the last iterate is returned";
    });
  });
  add_test(suite, "failed_evaluation_is_a_status_not_a_crash", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
      SmallProblem p(false, true);
      NlpResult res;
      bool solved = false;
      EXPECT_NO_THROW(solved = solve_at(c, v, p, res));
      if (solved) {
        EXPECT_FALSE(converged(res.status)) << res.solver_status;
      }
    });
  });
}

}  // namespace kitewake::testing::detail
