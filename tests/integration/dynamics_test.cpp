// Kite dynamics against states solved by hand: every residual row vanishes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dynamics_model.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/plugin/registry.hpp"

using namespace kitewake;
using V = Vec3<double>;

namespace {
using Model = kitewake::testing::DynamicsModel;

// x for the dual kite: q0, dq0, (q_i, dq_i, CL_i, psi_i) for i = 1, 2.
std::vector<double> dual_state(const V& q0, const V& v0, const V q[2], const V v[2], double cl) {
  std::vector<double> x{q0.x, q0.y, q0.z, v0.x, v0.y, v0.z};
  for (int i = 0; i < 2; ++i) x.insert(x.end(), {q[i].x, q[i].y, q[i].z, v[i].x, v[i].y, v[i].z, cl, 0.0});
  return x;
}
std::vector<double> dual_rates(const V& a0, const V v0, const V a[2], const V v[2]) {
  std::vector<double> xd{v0.x, v0.y, v0.z, a0.x, a0.y, a0.z};
  for (int i = 0; i < 2; ++i) xd.insert(xd.end(), {v[i].x, v[i].y, v[i].z, a[i].x, a[i].y, a[i].z, 0.0, 0.0});
  return xd;
}
void expect_zero(const std::vector<double>& r, const KiteDynamics& m, double tol) {
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(r[i], 0.0, tol) << m.layout().residuals[i];
}
}  // namespace

TEST(DualKite, SteadyCircularOrbitSolvedByHand) {
  // Massless, drag-free tethers, no gravity, no aerodynamic force (C_L = C_D0
  // = 0): the wings circle node 0 in opposition at radius l_s with rate omega.
  // Force balance: lambda_i l_s = m_w omega^2 l_s, so lambda_i = m_w omega^2;
  // node 0 feels nothing, lambda_0 = 0.
  Model M("{type: dual_kite, gravity: 0, cd0: 0, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 0}");
  const double lt = 600, ls = 120, w = 0.4, mw = 4000;
  const V q0{0, 0, lt}, e1{1, 0, 0}, e2{0, 1, 0};
  const V q[2] = {q0 + e1 * ls, q0 - e1 * ls}, v[2] = {e2 * (w * ls), e2 * (-w * ls)};
  const V a[2] = {e1 * (-w * w * ls), e1 * (w * w * ls)};
  const auto r = M.residual(dual_rates({}, {}, a, v), dual_state(q0, {}, q, v, 0.0), {0, 0, 0, 0},
                            {0.0, mw * w * w, mw * w * w}, {lt, ls, 0.02, 0.01});
  expect_zero(r, *M.m, 1e-9);
}

TEST(DualKite, HangingStaticWeightsFollowPaperBEq9) {
  // Everything vertical and at rest, no wind: the secondary tethers carry
  // m_w + m_s/2 each, the main tether (at node 0) the wings, both secondary
  // tethers and the upper half of itself: lambda < 0 (compression) here since
  // nothing lifts; the balance is what Eq. 9 must give.
  Model M("{type: dual_kite, wind_speed: 0, cd0: 0, tether_drag_coefficient: 0}");
  const double lt = 600, ls = 120, dt = 0.02, ds = 0.01, g = 9.81, mw = 4000, rho_t = 1464.23;
  const double mt = rho_t * std::numbers::pi / 4 * dt * dt * lt, ms = rho_t * std::numbers::pi / 4 * ds * ds * ls;
  const V ez{0, 0, 1}, q0 = ez * lt;
  const V q[2] = {q0 + ez * ls, q0 + ez * ls}, v[2] = {};
  const V a[2] = {};
  const double li = -g * (mw + ms / 2) / ls;
  const double l0 = -(g * (mt / 2 + ms) + 2 * g * (mw + ms / 2)) / lt;
  // With no wind and no motion the lift frame is undefined (u_a = 0): a
  // negligible induced velocity defines it; C_L = C_D0 = 0 makes it forceless.
  std::vector<double> x = dual_state(q0, {}, q, v, 0.0);
  DaeArguments<double> args;
  const std::vector<double> xd = dual_rates({}, {}, a, v), u{0, 0, 0, 0}, z{l0, li, li}, th{lt, ls, dt, ds};
  const std::vector<V> w{{1e-9, 0, 0}, {1e-9, 0, 0}};
  const auto thf = M.with_settings(th);
  args.xdot = xd, args.x = x, args.u = u, args.z = z, args.theta = thf, args.induced = w;
  std::vector<double> r(M.m->layout().residuals.size());
  M.m->residual(args, r);
  expect_zero(r, *M.m, 1e-6);
}

TEST(DualKite, WingsHeldStillInTheWindBalanceLiftDragWeightAndTension) {
  // Uniform wind U along x, wings at rest on tethers in the x-z plane at
  // elevation beta: lift is +z, drag +x (paper B Eq. 10-14), so
  // tan(beta) = (L - m g) / D and lambda l_s = |(D, 0, L - m g)|, with
  // L = 1/2 rho S C_L U^2, D = 1/2 rho S (C_D0 + C_L^2/(pi AR e)) U^2.
  // (At 25 m/s the lift exceeds the weight, so the tethers point upwards and
  // the lift, the part of e_r normal to u_a, is +z.)
  Model M("{type: dual_kite, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 25}");
  const double U = 25, rho = 1.225, S = 200, AR = 10, e = 1.0 / (0.0425 * std::numbers::pi * 10), cl = 0.8, mw = 4000;
  const double L = 0.5 * rho * S * cl * U * U, D = 0.5 * rho * S * (0.008 + cl * cl / (std::numbers::pi * AR * e)) * U * U;
  const double beta = std::atan2(L - mw * 9.81, D), lt = 600, ls = 120;
  const V dir{std::cos(beta), 0, std::sin(beta)};
  const double li = std::hypot(D, L - mw * 9.81) / ls, l0 = 2 * li * ls / lt;
  const V q0 = dir * lt, q[2] = {q0 + dir * ls, q0 + dir * ls}, v[2] = {}, a[2] = {};
  const auto r = M.residual(dual_rates({}, {}, a, v), dual_state(q0, {}, q, v, cl), {0, 0, 0, 0}, {l0, li, li},
                            {lt, ls, 0.02, 0.01});
  expect_zero(r, *M.m, 1e-6);
}

TEST(DualKite, RoleReversalMapSwapsTheWings) {
  Model M("dual_kite");
  const auto& l = M.m->layout();
  ASSERT_EQ(l.states.size(), 22u);
  EXPECT_EQ(l.states[l.symmetry[6]].name, "q2.x");
  EXPECT_EQ(l.states[l.symmetry[14]].name, "q1.x");
  EXPECT_EQ(l.states[l.symmetry[20]].name, "CL1");
  EXPECT_EQ(l.symmetry[0], 0);
  EXPECT_EQ(l.residuals.size(), 25u);
}

TEST(SingleKite, ConicalPendulumSolvedByHand) {
  // No aerodynamic force, massless tether, the wing swinging on a horizontal
  // circle below the anchor: omega^2 = g / h and lambda = m g / h (tension
  // m g L / h along a tether of length L).
  Model M("{type: single_kite, cd0: 0, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 0}");
  const double m = 40, g = 9.81, R = 30, h = 40, L = 50, w = std::sqrt(g / h);
  const std::vector<double> x{R, 0, -h, 0, w * R, 0, 0.0, 0.0};
  const std::vector<double> xd{0, w * R, 0, -w * w * R, 0, 0, 0, 0};
  expect_zero(M.residual(xd, x, {0, 0}, {m * g / h}, {L, 0.01}), *M.m, 1e-10);
}

TEST(SingleKite, HeldStillInTheWind) {
  const double U = 15, rho = 1.225, S = 20, AR = 10, cl = 1.0, m = 40;
  const double Lf = 0.5 * rho * S * cl * U * U, D = 0.5 * rho * S * (0.01 + cl * cl / (std::numbers::pi * AR)) * U * U;
  const double beta = std::atan2(Lf - m * 9.81, D), l = 300;
  Model M("{type: single_kite, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 15}");
  const std::vector<double> x{l * std::cos(beta), 0, l * std::sin(beta), 0, 0, 0, cl, 0};
  const std::vector<double> xd(8, 0.0);
  expect_zero(M.residual(xd, x, {0, 0}, {std::hypot(D, Lf - m * 9.81) / l}, {l, 0.01}), *M.m, 1e-8);
}

TEST(SingleKite, ReelingOutAtConstantSpeedKeepsTheConstraintRowsZero) {
  // Radial reel-out at constant speed with no forces: c = c' = c'' = 0 holds
  // only with the reeling terms -l' l' - l l'' of c''.
  Model M("{type: single_kite, reeling: true, cd0: 0, gravity: 0, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 0}");
  const double l = 250, dl = 4;
  const std::vector<double> er{0.6, 0.0, 0.8};
  // u_a would be radial, along e_r, leaving the lift frame undefined: a
  // negligible tangential induced velocity defines it (C_L = 0: no force).
  std::vector<double> x{l * er[0], 0, l * er[2], dl * er[0], 0, dl * er[2], 0.0, 0.0, l, dl};
  std::vector<double> xd{dl * er[0], 0, dl * er[2], 0, 0, 0, 0, 0, dl, 0};
  const std::vector<V> w{{0, 1e-6, 0}};
  DaeArguments<double> a;
  const std::vector<double> u{0, 0, 0}, z{0}, th = M.with_settings({0.01});
  a.xdot = xd, a.x = x, a.u = u, a.z = z, a.theta = th, a.induced = w;
  std::vector<double> r(M.m->layout().residuals.size());
  M.m->residual(a, r);
  expect_zero(r, *M.m, 1e-9);
  EXPECT_EQ(M.m->layout().states.size(), 10u);
  EXPECT_EQ(r.size(), 11u);
}

namespace {
V momentum_row(const std::vector<double>& r, int first) { return {r[first], r[first + 1], r[first + 2]}; }
}  // namespace

TEST(TetherDrag, StraightTethersInUniformFlowAndALinearlyMovingOneMatchTheClosedForms) {
  // Paper B Eq. 15-16 as AWEbox lumps it: the tether in n elements, element k
  // with drag C_d 1/2 rho d |L_k x u_a^| |u_a| u_a at its midpoint, a share
  // s_k = (k + 1/2)/n of it on the upper node. Closed forms:
  // * a tether at rest, normal to a uniform wind U: total 1/2 rho C_d d l U^2
  //   along the wind, half on each end (for every n);
  // * its upper end moving downwind at v (u_a = U - v s along the wind): the
  //   midpoint rule with h = 1/n is exact up to its h^2 term for these
  //   polynomials, total 1/2 rho C_d d l [U^2 - U v + v^2/3 - v^2 h^2/12],
  //   upper share 1/2 rho C_d d l [U^2/2 - 2 U v/3 + v^2/4 - (3 v^2 - 4 U v) h^2/24].
  // The dual kite's momentum rows with the drag on, minus the same state with
  // C_d = 0, are minus these end forces.
  const double U = 12, v = 7, rho = 1.225, cd = 1.2, lt = 600, ls = 120, dt = 0.02, ds = 0.01;
  for (int n : {1, 5, 20}) {
    const std::string base = "{type: dual_kite, wind_speed: 12, tether_drag_elements: " + std::to_string(n);
    const Model on(base + "}"), off(base + ", tether_drag_coefficient: 0}");
    // Everything vertical above the ground station: tethers normal to the wind.
    const V q0{0, 0, lt}, q[2] = {q0 + V{0, 0, ls}, q0 + V{0, 0, ls}};
    const V vel[2] = {V{v, 0, 0}, V{}}, acc[2] = {};
    const auto x = dual_state(q0, {}, q, vel, 0.5), xd = dual_rates({}, {}, acc, vel);
    const std::vector<double> u{0, 0, 0, 0}, z{1e4, 1e4, 1e4}, th{lt, ls, dt, ds};
    const auto r_on = on.residual(xd, x, u, z, th), r_off = off.residual(xd, x, u, z, th);
    const double h = 1.0 / n, k = 0.5 * rho * cd;
    const double main = k * dt * lt * U * U, still = k * ds * ls * U * U;
    const double moving = k * ds * ls * (U * U - U * v + v * v / 3 - v * v * h * h / 12);
    const double moving_upper = k * ds * ls * (U * U / 2 - 2 * U * v / 3 + v * v / 4 - (3 * v * v - 4 * U * v) * h * h / 24);
    const V node0 = momentum_row(r_off, 9) - momentum_row(r_on, 9);
    const V wing1 = momentum_row(r_off, 12) - momentum_row(r_on, 12);
    const V wing2 = momentum_row(r_off, 15) - momentum_row(r_on, 15);
    EXPECT_NEAR(node0.x, main / 2 + (moving - moving_upper) + still / 2, 1e-9 * main) << "n = " << n;
    EXPECT_NEAR(wing1.x, moving_upper, 1e-9 * main) << "n = " << n;
    EXPECT_NEAR(wing2.x, still / 2, 1e-9 * main) << "n = " << n;
    for (const V& f : {node0, wing1, wing2}) EXPECT_NEAR(std::hypot(f.y, f.z), 0.0, 1e-9 * main);
    // For the record: the lumped drag against the distributed one.
    const double exact = k * ds * ls * (U * U - U * v + v * v / 3);
    std::printf("n = %d: moving tether's drag %.6f N against %.6f N distributed (%.2e)\n", n, moving, exact,
                moving / exact - 1);
  }
}

TEST(WindProfile, LogAndPowerLawValuesAtTheWing) {
  // Paper B Sect. 2.2: u(z) = u_ref ln(z/z0) / ln(z_ref/z0) and
  // u_ref (z/z_ref)^alpha along +x, read back as the wind the model reports at
  // its wing; the log law is held at zero below the roughness length.
  const Model logm("{type: single_kite, wind_profile: log, wind_speed: 10, wind_reference_height: 100, "
                   "wind_roughness: 0.05}");
  const Model powm("{type: single_kite, wind_profile: power, wind_speed: 10, wind_reference_height: 100, "
                   "wind_exponent: 0.2}");
  auto wind_at = [](const Model& M, double z) {
    const std::vector<double> x{30, 0, z, 0, 5, 0, 1.0, 0.0}, xd(8, 0.0), u{0, 0}, zz{100.0},
        th = M.with_settings({std::hypot(30.0, z), 0.01});
    const std::vector<V> w(1);
    DaeArguments<double> a;
    a.xdot = xd, a.x = x, a.u = u, a.z = zz, a.theta = th, a.induced = w;
    std::vector<WingState<double>> ws(1);
    M.m->wing_states(a, ws);
    return ws[0].wind;
  };
  for (double z : {10.0, 100.0, 250.0}) {
    const V wl = wind_at(logm, z), wp = wind_at(powm, z);
    EXPECT_NEAR(wl.x, 10 * std::log(z / 0.05) / std::log(100 / 0.05), 1e-12) << "z = " << z;
    EXPECT_NEAR(wp.x, 10 * std::pow(z / 100, 0.2), 1e-12) << "z = " << z;
    EXPECT_EQ(wl.y, 0);
    EXPECT_EQ(wp.z, 0);
  }
  EXPECT_NEAR(wind_at(logm, 250).x, 11.2055, 1e-4);  // 10 ln(5000) / ln(2000)
  EXPECT_NEAR(wind_at(powm, 250).x, 12.0112, 1e-4);  // 10 2.5^0.2
  EXPECT_EQ(wind_at(logm, 0.01).x, 0.0);
}

TEST(PathConstraints, EachIsActiveAtAStateBuiltOnItsBound) {
  // Paper B Eq. 36: the tether stress T / (pi d^2 / 4) at sigma_max, with the
  // tension T = lambda |segment| (Eq. 35), and the wings anticollision_factor
  // spans apart: each constraint h >= 0 is zero there, and negative past it.
  const Model M("dual_kite");
  const double sigma = 2.4e9, lt = 600, ls = 120, dt = 0.02, ds = 0.01, b = std::sqrt(200.0 * 10.0), dmin = 2.2 * b;
  const V q0{300, 0, std::sqrt(lt * lt - 300.0 * 300.0)};
  // Wings dmin apart, each ls from node 0.
  const double half = dmin / 2, off = std::sqrt(ls * ls - half * half);
  const V q[2] = {q0 + V{0, half, off}, q0 + V{0, -half, off}}, vel[2] = {V{0, 0, 0}, V{0, 0, 0}};
  const auto x = dual_state(q0, {}, q, vel, 0.5);
  const std::vector<double> xd(22, 0.0), u{0, 0, 0, 0}, th = M.with_settings({lt, ls, dt, ds});
  auto h = [&](const std::vector<double>& z) { return M.path_constraints(xd, x, u, z, th); };
  const double lam0 = sigma * std::numbers::pi * dt * dt / 4 / lt, lams = sigma * std::numbers::pi * ds * ds / 4 / ls;
  const auto on = h({lam0, lams, lams});
  const double scale = std::numbers::pi * dt * dt * sigma;
  EXPECT_NEAR(on[0], 0.0, 1e-9 * scale) << "stress.main";
  EXPECT_NEAR(on[1], 0.0, 1e-9 * scale) << "stress.secondary1";
  EXPECT_NEAR(on[2], 0.0, 1e-9 * scale) << "stress.secondary2";
  EXPECT_NEAR(on[3], 0.0, 1e-9 * dmin * dmin) << "anticollision";
  const auto past = h({1.01 * lam0, 1.01 * lams, 1.01 * lams});
  for (int k = 0; k < 3; ++k) EXPECT_LT(past[k], -1e-3 * scale) << k;
  // Single kite: the same stress row, and min_height as the lower bound of q.z.
  const Model S("{type: single_kite, min_height: 50}");
  const double l = 200, d = 0.01;
  const std::vector<double> xs{120, 0, 160, 0, 0, 0, 1.0, 0.0}, xds(8, 0.0), us{0, 0},
      zs{sigma * std::numbers::pi * d * d / 4 / l}, ths = S.with_settings({l, d});
  const std::vector<V> w(1);
  DaeArguments<double> a;
  a.xdot = xds, a.x = xs, a.u = us, a.z = zs, a.theta = ths, a.induced = w;
  std::vector<double> hs(1);
  S.m->path_constraints(a, hs);
  EXPECT_NEAR(hs[0], 0.0, 1e-9 * std::numbers::pi * d * d * sigma) << "stress";
  EXPECT_EQ(S.m->layout().states[2].name, "q.z");
  EXPECT_EQ(S.m->layout().states[2].lower, 50.0);
}

#include "kitewake/sim/dae_integrator.hpp"

namespace {
DaeIntegrator integrator(const Model& M, std::vector<double> theta, DaeIntegratorOptions opt = {}) {
  DaeInputs in;
  const std::size_t nu = M.m->layout().controls.size(), nw = M.m->layout().wings.size();
  in.controls = [nu](double, std::span<double> u) { std::fill(u.begin(), u.end(), 0.0); (void)nu; };
  in.induced = [nw](double) { return std::vector<V>(nw); };
  in.theta = M.with_settings(std::move(theta));
  return DaeIntegrator(*M.m, in, opt);
}
}  // namespace

TEST(DaeIntegrator, ConicalPendulumStaysOnItsCircleUnderErrorControl) {
  // The hand-solved conical pendulum, integrated for two revolutions with
  // step-size control: the wing must come back to the closed-form position,
  // and the tether length must hold (Baumgarte-stabilized constraint, paper B
  // Eq. 7). Bounds: about 3x what we measured.
  Model M("{type: single_kite, cd0: 0, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 0}");
  const double g = 9.81, R = 30, h = 40, L = 50, w = std::sqrt(g / h), T = 2 * 2 * std::numbers::pi / w;
  auto run = [&](double rtol) {
    DaeIntegratorOptions opt;
    opt.rtol = opt.atol = rtol;
    const DaeIntegrator I = integrator(M, {L, 0.01}, opt);
    std::vector<double> x{R, 0, -h, 0, w * R, 0, 0.0, 0.0}, z{40 * g / h};
    double t = 0, step = 0.01, drift = 0;
    while (t < T - 1e-12) {
      double hh = std::min(step, T - t);
      I.advance(t, x, z, hh);
      step = hh;
      drift = std::max(drift, std::abs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - L));
    }
    const double err = std::hypot(x[0] - R * std::cos(w * t), x[1] - R * std::sin(w * t), x[2] + h);
    return std::pair{err, drift};
  };
  const auto [e1, d1] = run(1e-6);
  const auto [e2, d2] = run(1e-9);
  std::printf("pendulum after two revolutions: error %.2e / %.2e m, drift %.2e / %.2e m (rtol 1e-6 / 1e-9)\n", e1, e2, d1, d2);
  EXPECT_LT(e1, 3e-9);
  EXPECT_LT(e2, 4e-10);
  EXPECT_LT(d1, 7e-10);  // constraint drift over two revolutions, m
  EXPECT_LT(d2, 1e-10);
}

TEST(DaeIntegrator, FixedStepsConvergeWithOrderFive) {
  // One revolution of the conical pendulum in N equal Radau IIA steps: the
  // error against the closed-form circle falls as h^5 (order 2s - 1 = 5 of
  // the 3-stage method for the differential and, stiffly accurate, the
  // algebraic variables of an index-1 DAE; Hairer & Wanner II, Sect. VI.1).
  // A tableau of lower order gives a smaller ratio.
  Model M("{type: single_kite, cd0: 0, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 0}");
  const double g = 9.81, R = 30, h = 40, L = 50, m = 40, w = std::sqrt(g / h), rev = 2 * std::numbers::pi / w;
  DaeIntegratorOptions opt;
  opt.rtol = opt.atol = 1e-9;  // Newton far below the method's error (it stops at 1e-3 of this)
  opt.max_newton = 40;          // simplified Newton from the step's start: slow on long steps
  const DaeIntegrator I = integrator(M, {L, 0.01}, opt);
  auto errors = [&](int steps) {
    std::vector<double> x{R, 0, -h, 0, w * R, 0, 0.0, 0.0}, z{m * g / h}, xn, zn;
    for (int k = 0; k < steps; ++k) {
      EXPECT_TRUE(I.fixed_step(k * rev / steps, rev / steps, x, z, xn, zn)) << "step " << k;
      x = xn, z = zn;
    }
    return std::pair{std::hypot(x[0] - R, x[1], x[2] + h), std::abs(z[0] - m * g / h)};
  };
  std::vector<double> ep, zp;
  for (int steps : {32, 64, 128, 256}) {
    const auto [e, z] = errors(steps);
    if (!ep.empty())
      std::printf("fixed steps, one revolution, %d against %d steps: position error %.3e m, order %.2f; lambda "
                  "error %.3e N/m, order %.2f\n", steps, steps / 2, e, std::log2(ep.back() / e), z,
                  std::log2(zp.back() / z));
    ep.push_back(e), zp.push_back(z);
  }
  // We measured orders 5.10, 5.06, 5.02 (position) and 4.34, 4.71, 4.87
  // (lambda, pre-asymptotic on the coarse steps).
  EXPECT_NEAR(std::log2(ep[2] / ep[3]), 5.0, 0.15);
  EXPECT_NEAR(std::log2(zp[2] / zp[3]), 5.0, 0.3);
}

TEST(DaeIntegrator, TightTolerancesConvergeOnAFastCrosswindKite) {
  // A kite at 113 m/s on a 180 m tether (lift about 2.5e5 N, as the single
  // kite's optimal loop): self-convergence in the tolerance. At rtol 1e-8 the
  // Newton update cannot fall to 1e-10 of the state (round-off), which once
  // made the step collapse; the solutions must converge as rtol falls.
  Model M("{type: single_kite}");
  auto run = [&](double rtol) {
    DaeIntegratorOptions opt;
    opt.rtol = opt.atol = rtol;
    const DaeIntegrator I = integrator(M, {180.06, 0.0125}, opt);
    std::vector<double> x{155.27, 8.69, 83.19, -6.31, 112.87, 0.0, 1.5, -0.0189}, xd(8, 0.0), z{1400.0};
    // Project the velocity onto the tether's tangent plane (c' = 0).
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double qv = (x[0] * x[3] + x[1] * x[4] + x[2] * x[5]) / r2;
    for (int c = 0; c < 3; ++c) x[3 + c] -= qv * x[c];
    I.initialize(0, x, xd, z);
    double t = 0, step = 0.01;
    while (t < 1.0 - 1e-12) {
      double hh = std::min(step, 1.0 - t);
      I.advance(t, x, z, hh);
      step = hh;
    }
    return x;
  };
  const auto a = run(1e-6), b = run(1e-8), c = run(1e-9);
  double e6 = 0, e8 = 0;
  for (int k = 0; k < 3; ++k) e6 = std::max(e6, std::abs(a[k] - c[k])), e8 = std::max(e8, std::abs(b[k] - c[k]));
  std::printf("position after 1 s against rtol 1e-9: %.2e m (rtol 1e-6), %.2e m (rtol 1e-8)\n", e6, e8);
  EXPECT_LT(e6, 2.5e-6);  // we measured 7.5e-7 m and 2.0e-8 m
  EXPECT_LT(e8, 6e-8);
  EXPECT_LT(e8, 0.1 * e6);
}

TEST(DaeIntegrator, InconsistentStateIsAClearError) {
  // A wing at the ground station (zero tether length): F = 0 cannot be solved.
  Model M("{type: single_kite}");
  const DaeIntegrator I = integrator(M, {100, 0.01});
  std::vector<double> x{0, 0, 0, 0, 0, 0, 1.0, 0.0}, xd(8, 0.0), z{1.0};
  EXPECT_THROW(I.initialize(0, x, xd, z), RunError);
}

TEST(DaeIntegrator, BaumgarteKeepsTheConstraintDriftBoundedOverManyRevolutions) {
  // 50 revolutions of the conical pendulum at rtol 1e-6: the tether-length
  // error (paper B Eq. 5) stays small (we measured 2.2e-10 m over the first
  // 10 revolutions, 3.5e-11 m over the last 40) and does not grow.
  Model M("{type: single_kite, cd0: 0, tether_density: 0, tether_drag_coefficient: 0, wind_speed: 0}");
  const double g = 9.81, R = 30, h = 40, L = 50, w = std::sqrt(g / h), rev = 2 * std::numbers::pi / w;
  const DaeIntegrator I = integrator(M, {L, 0.01});
  std::vector<double> x{R, 0, -h, 0, w * R, 0, 0.0, 0.0}, z{40 * g / h};
  double t = 0, step = 0.01, early = 0, late = 0;
  while (t < 50 * rev) {
    double hh = step;
    I.advance(t, x, z, hh);
    step = hh;
    const double drift = std::abs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - L);
    (t < 10 * rev ? early : late) = std::max(t < 10 * rev ? early : late, drift);
  }
  std::printf("constraint drift: first 10 revolutions %.2e m, last 40 %.2e m\n", early, late);
  EXPECT_LT(early, 7e-10);
  EXPECT_LT(late, 1e-10);
  EXPECT_LT(late, 2 * early + 1e-12);
}
