// The periodic OCP transcription: Radau IIA tables against their published
// values, and the NLP's exact sparse Jacobian and Lagrangian Hessian against
// central finite differences at random points, with and without the wake.
#include <algorithm>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "components.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/ocp/radau.hpp"
#include "kitewake/plugin/registry.hpp"

using namespace kitewake;

// Published: the degree-4 Radau IIA points and weights AWEbox uses
// (awebox_mawero_facts.md Sect. 0) and the order-5 Butcher tableau (Hairer & Wanner).
TEST(Radau, Degree4PointsAndWeightsMatchPublishedValues) {
  const auto c = radau_collocation(4);
  const double tau[4] = {0.088588, 0.409467, 0.787659, 1.0};
  const double b[4] = {0.220462, 0.388193, 0.328844, 0.0625};
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(c.points[j], tau[j], 1e-6);
    EXPECT_NEAR(c.weights[j], b[j], 1e-6);
  }
  // Degree 3 closed form: (4 - sqrt 6)/10, (4 + sqrt 6)/10, 1.
  const auto c3 = radau_collocation(3);
  EXPECT_NEAR(c3.points[0], (4 - std::sqrt(6.0)) / 10, 1e-14);
  EXPECT_NEAR(c3.points[1], (4 + std::sqrt(6.0)) / 10, 1e-14);
  EXPECT_NEAR(c3.weights[0], (16 - std::sqrt(6.0)) / 36, 1e-14);
}

// Identity: the collocation derivative is exact for polynomials of degree d.
TEST(Radau, DerivativeMatrixIsExactForDegreeDPolynomials) {
  for (int d = 1; d <= 6; ++d) {
    const auto c = radau_collocation(d);
    std::vector<double> nodes{0.0};
    nodes.insert(nodes.end(), c.points.begin(), c.points.end());
    for (int j = 0; j < d; ++j) {
      double s = 0;
      for (int r = 0; r <= d; ++r) s += c.derivative[j][r] * std::pow(nodes[r], d);
      EXPECT_NEAR(s, d * std::pow(c.points[j], d - 1), 1e-10) << "d = " << d;
    }
  }
  EXPECT_THROW(radau_collocation(0), InputError);
}

namespace {
struct Components : kitewake::testing::YamlComponents {
  Components()
      : YamlComponents("wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2}\n"
                       "convection: far\ndynamics: {type: dual_kite, fictitious_forces: true}\n") {}
};

// Max relative error of the exact Jacobian and Hessian against central
// differences of the constraints and of the Lagrangian gradient (in the
// solver's scaled variables) at a random point near the guess.
void check_derivatives(PeriodicOcp& ocp, double& jac_err, double& hes_err) {
  BlockNlp& nlp = ocp.nlp();
  ocp.weights() = OcpWeights{1, 0.5, 0.5, 1e-3, 1};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto x = ocp.initial();
  ocp.lift_wake(x);
  nlp.autoscale_rows(x);  // rows O(1), so differences are not lost to cancellation
  std::vector<double> y = nlp.to_scaled(x);
  // By hand: KITEWAKE_FD_SPREAD (relative distance from the guess, default
  // 0.01), KITEWAKE_FD_ALL_COLUMNS (every column instead of about 150) and
  // KITEWAKE_FD_STEP (the difference step) for a wider check.
  const double spread = std::getenv("KITEWAKE_FD_SPREAD") ? std::atof(std::getenv("KITEWAKE_FD_SPREAD")) : 0.01;
  // (Parameter variables stay at their values and draw no number, so the
  // point is the same with or without them.)
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!nlp.variables()[i].parameter) y[i] *= 1 + spread * u(rng);
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> lambda(m);
  for (auto& l : lambda) l = u(rng);
  const double sigma = 0.7;
  std::vector<double> jv(nlp.jacobian_pattern().nnz()), hv(nlp.hessian_pattern().nnz());
  ASSERT_TRUE(nlp.jacobian(y, jv));
  ASSERT_TRUE(nlp.hessian(y, sigma, lambda, hv));
  // Dense copies, columns sampled (every variable for small problems).
  const auto& J = nlp.jacobian_pattern();
  const auto& H = nlp.hessian_pattern();
  auto lagrangian_gradient = [&](const std::vector<double>& yy) {
    std::vector<double> g(n), vals(J.nnz());
    EXPECT_TRUE(nlp.gradient(yy, g));
    EXPECT_TRUE(nlp.jacobian(yy, vals));
    for (auto& v : g) v *= sigma;
    for (std::size_t k = 0; k < J.nnz(); ++k) g[J.cols[k]] += lambda[J.rows[k]] * vals[k];
    return g;
  };
  jac_err = hes_err = 0;
  const double h = std::getenv("KITEWAKE_FD_STEP") ? std::atof(std::getenv("KITEWAKE_FD_STEP")) : 1e-4;
  // The columns: every k-th of the solver's variables (k from their count, so
  // the sample is the same with or without parameter variables), then every
  // parameter variable (a setting the model carries: parameter_columns).
  std::vector<int> columns, variables;
  for (int i = 0; i < n; ++i)
    if (!nlp.variables()[i].parameter) variables.push_back(i);
  const int stride = std::getenv("KITEWAKE_FD_ALL_COLUMNS") ? 1 : std::max(1, static_cast<int>(variables.size()) / 150);
  for (std::size_t k = 0; k < variables.size(); k += stride) columns.push_back(variables[k]);
  // ... and T's always: the wake rows depend on it (the displacement per
  // period; the cores' age in seconds).
  if (std::find(columns.begin(), columns.end(), ocp.period_index()) == columns.end())
    columns.push_back(ocp.period_index());
  for (int i = 0; i < n; ++i)
    if (nlp.variables()[i].parameter) columns.push_back(i);
  for (int col : columns) {
    std::vector<double> yp = y, ym = y, gp(m), gm(m);
    yp[col] += h, ym[col] -= h;
    ASSERT_TRUE(nlp.constraints(yp, gp));
    ASSERT_TRUE(nlp.constraints(ym, gm));
    // A parameter variable (a setting the model carries) has no column in
    // the patterns: its columns come from parameter_columns, checked here too.
    const bool parameter = nlp.variables()[col].parameter;
    const auto pc = parameter ? nlp.parameter_columns(nlp.to_si(y), col, sigma, lambda) : BlockNlp::ParameterColumns{};
    std::vector<double> exact(m, 0.0);
    if (parameter) exact = pc.jacobian;
    for (std::size_t k = 0; k < J.nnz(); ++k)
      if (J.cols[k] == col) exact[J.rows[k]] += jv[k];
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      const double e = std::abs(fd - exact[r]) / std::max(1.0, std::abs(exact[r]));
      if (e > 1e-7 && std::getenv("KITEWAKE_DEBUG_JACOBIAN"))
        std::printf("J[%s, %s]: exact %g fd %g\n", nlp.constraints_info()[r].name.c_str(),
                    nlp.variables()[col].name.c_str(), exact[r], fd);
      jac_err = std::max(jac_err, e);
    }
    const auto lp = lagrangian_gradient(yp), lm = lagrangian_gradient(ym);
    std::vector<double> hcol = parameter ? pc.hessian : std::vector<double>(n, 0.0);
    for (std::size_t k = 0; k < H.nnz(); ++k) {
      if (H.cols[k] == col) hcol[H.rows[k]] += hv[k];
      else if (H.rows[k] == col) hcol[H.cols[k]] += hv[k];
    }
    for (int r = 0; r < n; ++r) {
      if (nlp.variables()[r].parameter) continue;  // no gradient component in the solver's problem
      const double fd = (lp[r] - lm[r]) / (2 * h);
      const double err = std::abs(fd - hcol[r]) / std::max(1.0, std::abs(hcol[r]));
      if (err > 1e-4 && std::getenv("KITEWAKE_DEBUG_HESSIAN"))
        std::printf("H[%s, %s]: exact %g fd %g\n", nlp.variables()[r].name.c_str(), nlp.variables()[col].name.c_str(), hcol[r], fd);
      hes_err = std::max(hes_err, err);
    }
  }
}
}  // namespace

TEST(PeriodicOcp, NoInductionJacobianAndHessianMatchFiniteDifferences) {
  Components c;
  OcpSettings s;
  s.intervals = 3, s.degree = 3, s.phase_fix = "dq0.y";
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics), nullptr, nullptr, s);
  double je = 0, he = 0;
  check_derivatives(ocp, je, he);
  std::printf("no induction: Jacobian %.2e, Hessian %.2e against central differences\n", je, he);
  EXPECT_LT(je, 3e-9);  // we measured 1.0e-9 and 1.7e-4
  EXPECT_LT(he, 4e-4);  // the differences' own noise: it falls with the step from 1e-7 to 1e-4
}

namespace {
// An OCP with an element wake: its Jacobian and Hessian against central
// differences, within the bounds of the hybrid-wake test (2e-7 and 2.5e-4).
void expect_wake_derivatives(PeriodicOcp& ocp, const std::string& what) {
  EXPECT_GT(ocp.wake_blocks(), 0u) << what;
  double je = 0, he = 0;
  check_derivatives(ocp, je, he);
  std::printf("%s: Jacobian %.2e, Hessian %.2e against central differences\n", what.c_str(), je, he);
  EXPECT_LT(je, 2e-7) << what;
  EXPECT_LT(he, 2.5e-4) << what;
}
}  // namespace

TEST(PeriodicOcp, HybridWakeJacobianAndHessianMatchFiniteDifferences) {
  Components c;
  OcpSettings s;
  s.intervals = 2, s.degree = 2, s.phase_fix = "dq0.y", s.induction = true;
  s.wake_elements = 4, s.duplicates = 2, s.window_intervals = 2, s.window_neighbours = 1;
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                  c.make<ElementWakeModel>("wake", ComponentKind::wake),
                  c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
  expect_wake_derivatives(ocp, "hybrid wake");  // we measured 7.7e-8 and 9.2e-5
}

// The continuous window (optimize.window: continuous): weights between 0 and
// 1 on the blocks of the elements at its edge, on an OCP whose window has
// an edge (a loop of 4 window intervals, 2 N_f + 1 = 3 of them, e one
// element spacing, a third of a window interval) and
// the dual kite's role reversal.
TEST(PeriodicOcp, ContinuousWindowHybridWakeJacobianAndHessianMatchFiniteDifferences) {
  Components c;
  OcpSettings s;
  s.intervals = 2, s.degree = 2, s.phase_fix = "dq0.y", s.induction = true;
  s.wake_elements = 6, s.duplicates = 2, s.window_intervals = 2, s.window_neighbours = 1;
  s.continuous_window = true, s.window_edge = 1.0;
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                  c.make<ElementWakeModel>("wake", ComponentKind::wake),
                  c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
  expect_wake_derivatives(ocp, "continuous window, hybrid wake");  // the discrete window's bounds
}

// Several loops per period (optimize.loops_per_period): the window round a
// loop of the K, ages across the loops. Two loops with plain periodicity, and
// three with role reversal (T is a loop and a half).
TEST(PeriodicOcp, SeveralLoopsHybridWakeJacobianAndHessianMatchFiniteDifferences) {
  for (const int K : {2, 3}) {
    kitewake::testing::YamlComponents c(fmt::format(
        "wake: {{type: hybrid, near_wake_time: {0}, own_loop_time: {0}, other_loop_time: {1}}}\n"
        "convection: far\ndynamics: {{type: dual_kite, fictitious_forces: true}}\n",
        1.0 / (K == 2 ? 4 : 3), 2.0 / (K == 2 ? 4 : 3)));
    OcpSettings s;
    s.loops_per_period = K, s.role_reversal = K == 3;
    s.intervals = K == 2 ? 4 : 3, s.degree = 2, s.phase_fix = "dq0.y", s.induction = true;
    s.period_min = 1, s.period_max = 40;
    s.wake_elements = 2 * s.intervals, s.duplicates = 1, s.window_intervals = s.intervals, s.window_neighbours = 0;
    PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                    c.make<ElementWakeModel>("wake", ComponentKind::wake),
                    c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
    expect_wake_derivatives(ocp, fmt::format("K = {} loops, hybrid wake", K));  // the one-loop test's bounds
  }
}

// The wake's core radius carried as a parameter (optimize.sensitivities:
// [wake.core_radius]): its Jacobian and Hessian columns through the OCP
// against central differences, beside the other columns.
TEST(PeriodicOcp, WakeCoreRadiusAsAParameterMatchesFiniteDifferences) {
  kitewake::testing::YamlComponents c(
      "wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2, core_radius: 2}\n"
      "convection: far\ndynamics: {type: dual_kite, fictitious_forces: true}\n");
  OcpSettings s;
  s.intervals = 2, s.degree = 2, s.phase_fix = "dq0.y", s.induction = true;
  s.wake_elements = 4, s.duplicates = 2, s.window_intervals = 2, s.window_neighbours = 1;
  s.carry_wake_settings = true;
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                  c.make<ElementWakeModel>("wake", ComponentKind::wake),
                  c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
  ASSERT_EQ(ocp.wake_setting_indices().size(), 1u);
  EXPECT_EQ(ocp.nlp().variables()[ocp.wake_setting_indices()[0]].name, "wake.core_radius");
  EXPECT_TRUE(ocp.nlp().variables()[ocp.wake_setting_indices()[0]].parameter);
  double je = 0, he = 0;
  check_derivatives(ocp, je, he);
  std::printf("hybrid wake, core radius carried: Jacobian %.2e, Hessian %.2e against central differences\n", je, he);
  EXPECT_LT(je, 2e-7);
  EXPECT_LT(he, 2.5e-4);
}

// Cores that grow with age (wake.core_growth_viscosity): an element's age in
// seconds is its age in periods times T, so every induced-velocity row
// depends on T through the core radius; its Jacobian and Hessian columns
// (T's among them, which a row without T as input would get wrong) against
// central differences, with the core radius carried as a parameter too.
TEST(PeriodicOcp, WakeCoresGrowingWithAgeMatchFiniteDifferences) {
  for (const bool carried : {false, true}) {
    kitewake::testing::YamlComponents c(
        "wake: {type: hybrid, near_wake_time: 0.25, own_loop_time: 0.25, other_loop_time: 0.5, core_radius: 2, "
        "core_growth_viscosity: 4}\n"
        "convection: far\ndynamics: {type: dual_kite, fictitious_forces: true}\n");
    OcpSettings s;
    s.loops_per_period = 2, s.role_reversal = false;
    s.intervals = 4, s.degree = 2, s.phase_fix = "dq0.y", s.induction = true;
    s.period_min = 1, s.period_max = 40;
    s.wake_elements = 8, s.duplicates = 1, s.window_intervals = 4, s.window_neighbours = 0;
    s.carry_wake_settings = carried;
    PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                    c.make<ElementWakeModel>("wake", ComponentKind::wake),
                    c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
    double je = 0, he = 0;
    check_derivatives(ocp, je, he);
    std::printf("hybrid wake, cores growing with age%s, K = 2: Jacobian %.2e, Hessian %.2e against central "
                "differences\n", carried ? ", core radius carried" : "", je, he);
    EXPECT_LT(je, 2e-7);
    EXPECT_LT(he, 2.5e-4);
  }
}

// Paper B's code (reference facts Sect. 5, 7) as transcription options:
// bounds of x and z at the interval ends only, and N_d + 1 copies of every
// element in the window (one loop and three dipoles per ring there).
TEST(PeriodicOcp, PaperCodeBoundsAndCopies) {
  Components c;
  OcpSettings s;
  s.intervals = 2, s.degree = 3, s.phase_fix = "dq0.y", s.induction = true;
  s.wake_elements = 4, s.duplicates = 2, s.window_intervals = 2, s.window_neighbours = 1;
  auto build = [&](bool bounds_at_ends, bool after_near_wake) {
    OcpSettings t = s;
    t.bounds_at_interval_ends = bounds_at_ends, t.duplicates_after_near_wake = after_near_wake;
    return std::make_unique<PeriodicOcp>(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                                         c.make<ElementWakeModel>("wake", ComponentKind::wake),
                                         c.make<ConvectionLaw>("convection", ComponentKind::convection), t);
  };
  const auto ours = build(false, false), paper = build(true, true);
  // Copies: the own near wake (age < T) takes one of our N_d + 1; the
  // paper's code keeps N_d + 1 past it.
  EXPECT_EQ(paper->wake_blocks(), ours->wake_blocks());
  EXPECT_EQ(paper->wake_copies(), 3 * paper->wake_blocks());
  EXPECT_LT(ours->wake_copies(), paper->wake_copies());
  EXPECT_GE(ours->wake_copies(), 2 * ours->wake_blocks());
  // Bounds: a bounded state keeps them at j = d of every interval only.
  const auto& L = ours->model().layout();
  int bounded = 0;
  for (const auto& st : L.states) {
    if (!std::isfinite(st.lower) || st.name == "dq0.y") continue;
    for (const auto& v : paper->nlp().variables()) {
      const auto space = v.name.find(' ');
      if (space == std::string::npos || v.name.substr(space + 1) != st.name || v.name[0] != '[') continue;
      const bool at_end = v.name.rfind(",3] ", space) != std::string::npos;
      EXPECT_EQ(v.lower > -1e19, at_end) << v.name;
      ++bounded;
    }
    for (const auto& v : ours->nlp().variables())
      if (v.name.rfind("[", 0) == 0 && v.name.substr(v.name.find(' ') + 1) == st.name) {
        EXPECT_GT(v.lower, -1e19) << v.name;
      }
  }
  EXPECT_GT(bounded, 0);
}

// A steady wake (paper T's model at the loop's operating point, lifted loop
// averages): the single kite with each of the three steady models; the
// Gaunaa model is algebraic, trevisi_steady's closure a Newton iteration in
// dual numbers (its derivatives exact through the fixed point).
TEST(PeriodicOcp, SteadyWakeJacobianAndHessianMatchFiniteDifferences) {
  for (const char* wake : {"gaunaa", "{type: trevisi_steady, closure: implicit}", "momentum"}) {
    kitewake::testing::YamlComponents c(std::string("wake: ") + wake +
                                        "\ndynamics: {type: single_kite, fictitious_forces: true}\n");
    OcpSettings s;
    s.intervals = 2, s.degree = 2, s.phase_fix = "dq.z", s.induction = true, s.role_reversal = false;
    s.window_intervals = 2, s.window_neighbours = 0;
    PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                    c.make<WakeModel>("wake", ComponentKind::wake), nullptr, s);
    EXPECT_EQ(ocp.wake_blocks(), 4u);  // one induced-velocity block per node
    double je = 0, he = 0;
    check_derivatives(ocp, je, he);
    std::printf("steady wake %s: Jacobian %.2e, Hessian %.2e against central differences\n", wake, je, he);
    EXPECT_LT(je, 1e-7) << wake;  // we measured 0.9-2.6e-8
    EXPECT_LT(he, 1e-7) << wake;  // we measured 0.2-1.7e-8
  }
}

// A steady wake describes one wing: the dual kite is refused, not approximated.
TEST(PeriodicOcp, SteadyWakeOnTwoWingsIsAnInputError) {
  kitewake::testing::YamlComponents c("wake: gaunaa\ndynamics: {type: dual_kite, fictitious_forces: true}\n");
  OcpSettings s;
  s.induction = true;
  EXPECT_THROW(PeriodicOcp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                           c.make<WakeModel>("wake", ComponentKind::wake), nullptr, s),
               InputError);
}

TEST(PeriodicOcp, InvalidWakeDiscretizationIsAnInputError) {
  Components c;
  auto model = c.make<KiteDynamics>("dynamics", ComponentKind::dynamics);
  auto wake = c.make<ElementWakeModel>("wake", ComponentKind::wake);
  auto conv = c.make<ConvectionLaw>("convection", ComponentKind::convection);
  OcpSettings s;
  s.induction = true, s.wake_elements = 0;
  EXPECT_THROW(PeriodicOcp(model, wake, conv, s), InputError);
  s.wake_elements = 24, s.continuous_window = true, s.window_neighbours = 7;  // 15 + e = 1/3 fits the 16 of a loop
  EXPECT_NO_THROW(PeriodicOcp(model, wake, conv, s));
  s.window_edge = 4;  // 15 + 4 element spacings (4/3 window intervals) does not
  EXPECT_THROW(PeriodicOcp(model, wake, conv, s), InputError);
  s.continuous_window = false, s.window_edge = 1.0;
  s.window_neighbours = 8;  // 17 > 16 loop intervals
  EXPECT_THROW(PeriodicOcp(model, wake, conv, s), InputError);
  s.window_neighbours = 4, s.window_intervals = 3;  // does not divide N
  EXPECT_THROW(PeriodicOcp(model, wake, conv, s), InputError);
}
