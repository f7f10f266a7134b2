// Post-optimal sensitivities (ocp/nlp_sensitivity.hpp) on small NLPs with a
// known parametric solution, solved by the ipopt plugin: d x*/d p, d f*/d p
// (the envelope theorem against grad f . dx), and the range of p over which
// the active set holds, all in closed form.
#include "kitewake/ocp/nlp_sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "components.hpp"
#include "kitewake/core/error.hpp"

using namespace kitewake;

namespace {

// min (x1 - p)^2 + (x2 - 2p)^2  s.t.  x1 + x2 <= 1.
class Distance final : public NlpBlockT<Distance> {
 public:
  int num_inputs() const override { return 3; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    out[0] = (in[0] - in[2]) * (in[0] - in[2]) + (in[1] - 2.0 * in[2]) * (in[1] - 2.0 * in[2]);
  }
};
class Sum final : public NlpBlockT<Sum> {
 public:
  explicit Sum(double factor = 1) : factor_(factor) {}
  int num_inputs() const override { return 2; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    out[0] = (in[0] + in[1]) * factor_;
  }

 private:
  double factor_;  // the row written factor times larger (its bound too)
};

// min exp(x1) - p x1 + (x2 - p)^2 + 2 x3  s.t.  x3^2 - p = 0,  x1 >= 0.5,  x3 >= 0.
class Mixed final : public NlpBlockT<Mixed> {
 public:
  int num_inputs() const override { return 4; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    using std::exp;
    out[0] = exp(in[0]) - in[3] * in[0] + (in[1] - in[3]) * (in[1] - in[3]) + 2.0 * in[2];
  }
};
class Square final : public NlpBlockT<Square> {
 public:
  int num_inputs() const override { return 2; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    out[0] = in[0] * in[0] - in[1];
  }
};

struct Solved {
  std::vector<double> x;
  NlpResult r;
};

Solved solve(BlockNlp& nlp) {
  kitewake::testing::YamlComponents c("solver: {type: ipopt, print_level: 0, tol: 1.0e-12}\n");
  auto solver = c.make<NlpBackend>("solver", ComponentKind::solver);
  Solved s;
  s.r = solver->solve(nlp);
  EXPECT_TRUE(converged(s.r.status)) << s.r.solver_status;
  s.x = nlp.to_si(s.r.x);
  return s;
}

}  // namespace

TEST(NlpSensitivity, ActiveInequalityInClosedForm) {
  // At p = 1 the constraint is active: x* = ((1 - p)/2, (1 + p)/2), f* =
  // (1 - 3p)^2 / 2, d f*/d p = 9p - 3 = 6, its multiplier 3p - 1 reaches
  // zero at p = 1/3: the active set holds for p down to 1/3 (2/3 below 1).
  // p as a variable fixed by its bounds, and as a parameter (no columns).
  for (bool parameter : {false, true}) {
  SCOPED_TRACE(parameter ? "parameter" : "fixed variable");
  BlockNlp nlp;
  const int x1 = nlp.add_variable({"x1", -1e20, 1e20, 1, 0.3});
  const int x2 = nlp.add_variable({"x2", -1e20, 1e20, 2, 0.2});  // scaled, to check the units
  const int p = nlp.add_variable({"p", 1, 1, 1.5, 1, parameter});
  const int row = nlp.add_constraint({"sum", -1e20, 1, 1});
  nlp.add_block(std::make_shared<Distance>(), {x1, x2, p}, {BlockNlp::kObjective});
  nlp.add_block(std::make_shared<Sum>(), {x1, x2}, {row});
  nlp.finalize();
  const Solved s = solve(nlp);
  EXPECT_NEAR(s.x[x1], 0.0, 1e-8);
  EXPECT_NEAR(s.x[x2], 1.0, 1e-8);
  const auto sens = nlp_sensitivity(nlp, s.x, s.r, std::vector<int>{p});
  ASSERT_EQ(sens.parameters.size(), 1u);
  const auto& d = sens.parameters[0];
  EXPECT_EQ(sens.active_rows, 1);
  EXPECT_NEAR(d.dx[x1], -0.5, 1e-7);
  EXPECT_NEAR(d.dx[x2], 0.5, 1e-7);
  EXPECT_NEAR(d.dx[p], 1.0, 1e-15);
  EXPECT_NEAR(d.objective, 6.0, 1e-7);
  EXPECT_NEAR(d.objective_direct, d.objective, 1e-9);  // the envelope theorem
  EXPECT_NEAR(d.valid_down, 2.0 / 3.0, 1e-6);
  EXPECT_EQ(d.limit_down, "sum (multiplier)");
  EXPECT_TRUE(std::isinf(d.valid_up));
  }
}

TEST(NlpSensitivity, ActiveBoundAndNonlinearEqualityInClosedForm) {
  // At p = 1: x1 = 0.5 on its bound (ln p < 0.5), x2 = p, x3 = sqrt(p):
  // dx = (0, 1, 1/(2 sqrt p)), f* = e^0.5 - 0.5 p + 2 sqrt(p), d f*/d p =
  // -0.5 + 1/sqrt(p) = 0.5; the bound's multiplier e^0.5 - p reaches zero at
  // p = e^0.5 (0.6487 above 1); x3 reaches its bound 0 at p = 0 (1 below).
  BlockNlp nlp;
  const int x1 = nlp.add_variable({"x1", 0.5, 1e20, 1, 1});
  const int x2 = nlp.add_variable({"x2", -1e20, 1e20, 1, 0});
  const int x3 = nlp.add_variable({"x3", 0, 1e20, 0.5, 2});
  const int p = nlp.add_variable({"p", 1, 1, 1, 1});
  const int row = nlp.add_constraint({"square", 0, 0, 1});
  nlp.add_block(std::make_shared<Mixed>(), {x1, x2, x3, p}, {BlockNlp::kObjective});
  nlp.add_block(std::make_shared<Square>(), {x3, p}, {row});
  nlp.finalize();
  const Solved s = solve(nlp);
  const auto sens = nlp_sensitivity(nlp, s.x, s.r, std::vector<int>{p});
  const auto& d = sens.parameters[0];
  EXPECT_EQ(sens.fixed_variables, 1);  // x1 on its bound
  EXPECT_NEAR(d.dx[x1], 0.0, 1e-15);
  EXPECT_NEAR(d.dx[x2], 1.0, 1e-7);
  EXPECT_NEAR(d.dx[x3], 0.5, 1e-7);
  EXPECT_NEAR(d.objective, 0.5, 1e-7);
  EXPECT_NEAR(d.objective_direct, d.objective, 1e-9);
  EXPECT_NEAR(d.valid_up, std::exp(0.5) - 1, 1e-6);
  EXPECT_EQ(d.limit_up, "x1 (bound multiplier)");
  EXPECT_NEAR(d.valid_down, 2.0, 1e-6);  // x3 = sqrt(p) falls at 0.5 per unit p from 1: its bound at dp = 2
  EXPECT_EQ(d.limit_down, "x3");
}

TEST(NlpSensitivity, AFreeVariableIsNotAParameter) {
  BlockNlp nlp;
  const int x1 = nlp.add_variable({"x1", -1e20, 1e20, 1, 0});
  const int x2 = nlp.add_variable({"x2", -1e20, 1e20, 1, 0});
  const int p = nlp.add_variable({"p", 0, 2, 1, 1});
  nlp.add_block(std::make_shared<Distance>(), {x1, x2, p}, {BlockNlp::kObjective});
  nlp.finalize();
  const Solved s = solve(nlp);
  EXPECT_THROW(nlp_sensitivity(nlp, s.x, s.r, std::vector<int>{p}), InputError);
}

// The same problem at p = 1/3, where the unconstrained optimum (p, 2p) just
// touches x1 + x2 <= 1 and the multiplier 3p - 1 is zero: weakly active.
// Above 1/3 the constraint holds x on it, x* = ((1 - p)/2, (1 + p)/2); below
// it the optimum is (p, 2p). The classification must say weak, the step is
// the active branch's, and its range must end at once downwards (where the
// re-solved optima leave the branch) and never upwards; the row written
// 1000 times larger (and its bound) must change none of it (the test for
// activity compares the slack with |multiplier| |row|^2).
TEST(NlpSensitivity, WeaklyActiveInequalityAgainstResolvesOnBothSides) {
  for (const double factor : {1.0, 1000.0}) {
    SCOPED_TRACE("row factor " + std::to_string(factor));
    auto build = [&](BlockNlp& nlp, double p_value, int& x1, int& x2, int& p) {
      x1 = nlp.add_variable({"x1", -1e20, 1e20, 1, 0.3});
      x2 = nlp.add_variable({"x2", -1e20, 1e20, 2, 0.2});
      p = nlp.add_variable({"p", p_value, p_value, 1, p_value});
      const int row = nlp.add_constraint({"sum", -1e20, factor, 1});
      nlp.add_block(std::make_shared<Distance>(), {x1, x2, p}, {BlockNlp::kObjective});
      nlp.add_block(std::make_shared<Sum>(factor), {x1, x2}, {row});
      nlp.finalize();
    };
    const double p0 = 1.0 / 3.0, h = 1e-3;
    int x1 = 0, x2 = 0, p = 0;
    BlockNlp nlp;
    build(nlp, p0, x1, x2, p);
    const Solved s = solve(nlp);
    const auto sens = nlp_sensitivity(nlp, s.x, s.r, std::vector<int>{p});
    EXPECT_EQ(sens.weakly_active, 1);
    EXPECT_EQ(sens.active_rows, 1);  // a weak row is held, as an active one
    const auto& d = sens.parameters[0];
    // Re-solved at p0 + h, p0 + 2h and p0 - h, p0 - 2h: slopes on each side
    // from the re-solves alone (at p0 itself the interior point converges
    // slowly, as at any degenerate optimum: we get x off by 4e-7).
    auto resolved = [&](double q_value) {
      BlockNlp other;
      int a = 0, b = 0, q = 0;
      build(other, q_value, a, b, q);
      return solve(other).x;
    };
    const auto u1 = resolved(p0 + h), u2 = resolved(p0 + 2 * h), l1 = resolved(p0 - h), l2 = resolved(p0 - 2 * h);
    const double up1 = (u2[x1] - u1[x1]) / h, up2 = (u2[x2] - u1[x2]) / h;
    const double down1 = (l1[x1] - l2[x1]) / h, down2 = (l1[x2] - l2[x2]) / h;
    EXPECT_NEAR(up1, -0.5, 1e-5);  // the active branch above
    EXPECT_NEAR(up2, 0.5, 1e-5);
    EXPECT_NEAR(down1, 1.0, 1e-5);  // the free optimum below
    EXPECT_NEAR(down2, 2.0, 1e-5);
    EXPECT_NEAR(d.dx[x1], up1, 1e-5);  // the active branch's step
    EXPECT_NEAR(d.dx[x2], up2, 1e-5);
    EXPECT_TRUE(std::isinf(d.valid_up));
    EXPECT_LT(d.valid_down, 1e-4);  // the multiplier is (about) zero: the range ends at once below
    EXPECT_EQ(d.limit_down, "sum (multiplier)");
  }
}

namespace {
// min (x1 - p)^2 + (x2 - 2p)^2 + (p - 1)^2  s.t.  x1 + x2 <= 1, p free.
class DistanceAndPull final : public NlpBlockT<DistanceAndPull> {
 public:
  int num_inputs() const override { return 3; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    out[0] = (in[0] - in[2]) * (in[0] - in[2]) + (in[1] - 2.0 * in[2]) * (in[1] - 2.0 * in[2]) +
             (in[2] - 1.0) * (in[2] - 1.0);
  }
};
}  // namespace

// The optimal value's curvature in closed form. Held at p (and x1), the
// constraint stays active, x2 = 1 - x1, and f*(p, x1) = (x1 - p)^2 +
// (1 - x1 - 2p)^2 + (p - 1)^2 has the Hessian [[12, 2], [2, 4]]; holding p
// alone (x1 re-optimized) f*(p) = (1 - 3p)^2 / 2 + (p - 1)^2, curvature 11 =
// 44 / 4 (the Schur complement); x1 alone 44 / 12. The free optimum is
// p = 5/11, where the constraint's multiplier 3p - 1 is 4/11.
TEST(ValueCurvature, HeldQuantitiesOfAQuadraticInClosedForm) {
  BlockNlp nlp;
  const int x1 = nlp.add_variable({"x1", -1e20, 1e20, 1, 0.3});
  const int x2 = nlp.add_variable({"x2", -1e20, 1e20, 2, 0.2});  // scaled, to check the units
  const int p = nlp.add_variable({"p", -1e20, 1e20, 1.5, 1});
  const int row = nlp.add_constraint({"sum", -1e20, 1, 1});
  nlp.add_block(std::make_shared<DistanceAndPull>(), {x1, x2, p}, {BlockNlp::kObjective});
  nlp.add_block(std::make_shared<Sum>(), {x1, x2}, {row});
  nlp.finalize();
  const Solved s = solve(nlp);
  EXPECT_NEAR(s.x[p], 5.0 / 11.0, 1e-8);
  const auto c = value_curvature(nlp, s.x, s.r, std::vector<int>{p, x1});
  ASSERT_EQ(c.free.size(), 2u);
  EXPECT_TRUE(c.free[0] && c.free[1]);
  EXPECT_NEAR(c.hessian[0][0], 12.0, 1e-7);
  EXPECT_NEAR(c.hessian[0][1], 2.0, 1e-7);
  EXPECT_NEAR(c.hessian[1][0], 2.0, 1e-7);
  EXPECT_NEAR(c.hessian[1][1], 4.0, 1e-7);
  EXPECT_NEAR(c.alone[0], 11.0, 1e-7);
  EXPECT_NEAR(c.alone[1], 44.0 / 12.0, 1e-7);
  // f* = (1 - 15/11)^2 / 2 + (6/11)^2 = 8/121 + 36/121.
  EXPECT_NEAR(c.objective, 44.0 / 121.0, 1e-7);  // an interior point: 3.6e-9 off
  EXPECT_LT(c.residual, 1e-12);
}
