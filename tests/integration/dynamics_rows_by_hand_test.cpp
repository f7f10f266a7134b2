// Every residual row of the kite models against paper B's equations written
// here a second time, at constructed states where no row vanishes: the
// kinematics, the momentum balance of each node (Eq. 7-9, the tether's
// inertia and weight from a per-segment kinetic energy m/6 (v_a^2 + v_a v_b +
// v_b^2)), the index-reduced tether constraints with their Baumgarte terms
// (Eq. 5), and the control rows; the wind sheared by a power law, so the wind
// at each wing's altitude reaches the aerodynamic force (Eq. 10-14, 29). The
// tether drag lumping is checked apart, in uniform flow against its closed
// form (the drag of a straight cylinder, half on each end).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dynamics_model.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/plugin/registry.hpp"

using namespace kitewake;
using V = Vec3<double>;

namespace {

constexpr double kPi = std::numbers::pi;

using Model = kitewake::testing::DynamicsModel;

// The physical constants both models are given (none left at its default).
// The four settings the models carry as parameters (wind speed, wing mass,
// tether density, C_D0) get other values in the YAML than in theta: the
// residual must use theta's, the optimizer's (a model that reverts to its
// member value anywhere fails).
struct Physics {
  double area = 22, ar = 9, e = 0.85, cd0 = 0.013, mass = 45, rho = 1.21, g = 9.8, rho_t = 960, kappa = 4;
  double u_ref = 11, z_ref = 90, alpha = 0.17;
  std::string yaml(const std::string& type, double tether_cd) const {
    return fmt::format(
        "{{type: {}, fictitious_forces: true, wing_area: {}, aspect_ratio: {}, span_efficiency: {}, cd0: {}, "
        "wing_mass: {}, air_density: {}, gravity: {}, tether_density: {}, baumgarte: {}, wind_profile: power, "
        "wind_speed: {}, wind_reference_height: {}, wind_exponent: {}, tether_drag_coefficient: {}}}",
        type, area, ar, e, 2 * cd0, 0.7 * mass, rho, g, 0.9 * rho_t, kappa, 0.6 * u_ref, z_ref, alpha, tether_cd);
  }
  V wind(const V& q) const { return {u_ref * std::pow(q.z / z_ref, alpha), 0, 0}; }
  // Lift and drag of a wing at q moving with v, its tether pulling towards
  // `anchor` (Eq. 10-14, 29): e_r = (q - anchor)/|.|, e_T = u_a x e_r / |.|,
  // e_L = e_T x u_a / |.|, F = 1/2 rho S |u_a|^2 (C_L (cos psi e_L - sin psi
  // e_T) + C_D u_a / |u_a|), C_D = C_D0 + C_L^2 / (pi AR e).
  V aero(const V& q, const V& v, const V& anchor, double cl, double psi) const {
    const V ua = wind(q) - v, er = (q - anchor) / norm(q - anchor);
    V et = cross(ua, er);
    et = et / norm(et);
    V el = cross(et, ua);
    el = el / norm(el);
    const double s = norm(ua), cd = cd0 + cl * cl / (kPi * ar * e);
    return (el * std::cos(psi) - et * std::sin(psi)) * (0.5 * rho * area * cl * s * s) + ua * (0.5 * rho * area * cd * s);
  }
};

// Index-reduced constraint c = (|r|^2 - l^2)/2 with Baumgarte terms:
// c'' + 2 kappa c' + kappa^2 c, c' = r.r', c'' = r.r'' + r'.r'.
double constraint_row(const V& r, const V& rd, const V& rdd, double l, double kappa) {
  const double c = 0.5 * (dot(r, r) - l * l), cd = dot(r, rd), cdd = dot(r, rdd) + dot(rd, rd);
  return cdd + 2 * kappa * cd + kappa * kappa * c;
}

void expect_rows(const std::vector<double>& model, const std::vector<double>& hand, const KiteDynamics& m) {
  ASSERT_EQ(model.size(), hand.size());
  for (std::size_t i = 0; i < hand.size(); ++i) {
    EXPECT_NEAR(model[i], hand[i], 1e-10 * (1 + std::abs(hand[i]))) << m.layout().residuals[i];
    EXPECT_GT(std::abs(hand[i]), 1e-3) << m.layout().residuals[i] << ": the state should make every row nonzero";
  }
}

}  // namespace

TEST(DynamicsRowsByHand, SingleKiteEveryRowUnderWindShear) {
  const Physics P;
  const Model M(P.yaml("single_kite", 0));
  // x: q, dq, C_L, psi; xdot: arbitrary (every row off zero); u: dC_L, dpsi, f.
  const V q{120, 30, 160}, v{3, -25, 8}, qd{2.5, -24, 9}, a{1.2, -0.4, 0.3};
  const double cl = 0.9, psi = 0.1, cld = 0.05, psid = -0.02, l = 205, d = 0.012, lambda = 37;
  const V f{100, -50, 20};
  const std::vector<double> x{q.x, q.y, q.z, v.x, v.y, v.z, cl, psi}, xd{qd.x, qd.y, qd.z, a.x, a.y, a.z, cld, psid};
  const std::vector<double> u{0.07, -0.03, f.x, f.y, f.z}, z{lambda};
  std::vector<double> theta{l, d, P.u_ref, P.mass, P.rho_t, P.cd0};
  ASSERT_EQ(theta.size(), M.m->layout().parameters.size());
  const auto r = M.residual(xd, x, u, z, theta);
  // One tether segment from the fixed ground (m_t/3 on the wing, half its weight).
  const double mt = P.rho_t * kPi / 4 * d * d * l;
  const V F = P.aero(q, v, V{}, cl, psi) + f;
  const V mom = a * (P.mass + mt / 3) - F + V{0, 0, P.g * (P.mass + mt / 2)} + q * lambda;
  const std::vector<double> hand{qd.x - v.x, qd.y - v.y, qd.z - v.z, mom.x, mom.y, mom.z,
                                 constraint_row(q, v, a, l, P.kappa), cld - u[0], psid - u[1]};
  expect_rows(r, hand, *M.m);
}

// The reeling tether of a pumping cycle: the length l is a state, so the
// constraint c = (|q|^2 - l^2)/2 has c' = q.v - l l' and c'' = q.a + v.v -
// l'^2 - l l'', the tether's mass is taken at the current length, and the
// winch power is F l'. The pumping limits are path constraints h >= 0: the
// stress, F - F_min, F_max - F, |u_a| - v_min, v_max - |u_a|.
TEST(DynamicsRowsByHand, SingleKiteReelingEveryRowOutputAndLimit) {
  const Physics P;
  const double fmin = 60, fmax = 2500, vmin = 12, vmax = 40, sigma = 1.9e9, d = 0.003;
  const Model M(P.yaml("single_kite", 0).substr(0, P.yaml("single_kite", 0).size() - 1) +
                fmt::format(", reeling: true, tether_diameter: {}, stress_limit: {}, tether_force_min: {}, "
                            "tether_force_max: {}, airspeed_min: {}, airspeed_max: {}}}",
                            d, sigma, fmin, fmax, vmin, vmax));
  // x: q, dq, C_L, psi, l, l'; u: dC_L, dpsi, l'', f.
  const V q{120, 30, 160}, v{3, -25, 8}, qd{2.5, -24, 9}, a{1.2, -0.4, 0.3};
  const double cl = 0.9, psi = 0.1, cld = 0.05, psid = -0.02, l = 205, dl = 4.5, ld = 4.2, dld = 0.8, ddl = 0.6;
  const double lambda = 9.5;
  const V f{100, -50, 20};
  const std::vector<double> x{q.x, q.y, q.z, v.x, v.y, v.z, cl, psi, l, dl};
  const std::vector<double> xd{qd.x, qd.y, qd.z, a.x, a.y, a.z, cld, psid, ld, dld};
  const std::vector<double> u{0.07, -0.03, ddl, f.x, f.y, f.z}, z{lambda};
  std::vector<double> theta{d, P.u_ref, P.mass, P.rho_t, P.cd0};
  ASSERT_EQ(theta.size(), M.m->layout().parameters.size());
  const auto r = M.residual(xd, x, u, z, theta);
  const double mt = P.rho_t * kPi / 4 * d * d * l;
  const V F = P.aero(q, v, V{}, cl, psi) + f;
  const V mom = a * (P.mass + mt / 3) - F + V{0, 0, P.g * (P.mass + mt / 2)} + q * lambda;
  const double c = 0.5 * (dot(q, q) - l * l), cdot = dot(q, v) - l * dl, cddot = dot(q, a) + dot(v, v) - dl * dl - l * ddl;
  const std::vector<double> hand{qd.x - v.x, qd.y - v.y, qd.z - v.z, mom.x, mom.y, mom.z,
                                 cddot + 2 * P.kappa * cdot + P.kappa * P.kappa * c, cld - u[0], psid - u[1],
                                 ld - dl, dld - ddl};
  expect_rows(r, hand, *M.m);

  const double force = lambda * norm(q), airspeed = norm(P.wind(q) - v);
  const auto o = M.outputs(xd, x, u, z, theta);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_NEAR(o[0], force, 1e-10 * force);
  EXPECT_NEAR(o[1], airspeed, 1e-10 * airspeed);
  EXPECT_NEAR(o[2], force * dl, 1e-10 * force * dl);
  const auto h = M.path_constraints(xd, x, u, z, theta);
  const std::vector<double> limits{kPi * d * d * sigma - 4 * force, force - fmin, fmax - force, airspeed - vmin,
                                   vmax - airspeed};
  ASSERT_EQ(h.size(), limits.size());
  for (std::size_t k = 0; k < limits.size(); ++k)
    EXPECT_NEAR(h[k], limits[k], 1e-10 * (1 + std::abs(limits[k]))) << M.m->layout().path_constraints[k];
  // The state sits inside every limit, so a sign error cannot pass by a zero.
  for (double v : limits) EXPECT_GT(v, 1.0);
}

TEST(DynamicsRowsByHand, DualKiteEveryRowUnderWindShear) {
  const Physics P;
  const Model M(P.yaml("dual_kite", 0));
  const V q0{300, 10, 420}, v0{1, 2, -0.5}, q0d{1.3, 1.8, -0.2}, a0{0.2, -0.1, 0.05};
  const V q[2] = {{330, 60, 470}, {325, -55, 460}}, v[2] = {{2, 40, 10}, {-1, -38, -12}};
  const V qd[2] = {{2.2, 39, 10.5}, {-0.6, -38.5, -11}}, acc[2] = {{3, -1, 2}, {-2, 1.5, -1}};
  const double cl[2] = {0.8, 0.7}, psi[2] = {0.05, -0.08}, cld[2] = {0.02, -0.03}, psid[2] = {0.01, 0.015};
  const double lt = 515, ls = 80, dt = 0.03, ds = 0.015, lam[3] = {900, 300, 280};
  const V f[2] = {{200, -100, 50}, {-150, 80, 60}};
  std::vector<double> x{q0.x, q0.y, q0.z, v0.x, v0.y, v0.z}, xd{q0d.x, q0d.y, q0d.z, a0.x, a0.y, a0.z};
  for (int i = 0; i < 2; ++i) {
    x.insert(x.end(), {q[i].x, q[i].y, q[i].z, v[i].x, v[i].y, v[i].z, cl[i], psi[i]});
    xd.insert(xd.end(), {qd[i].x, qd[i].y, qd[i].z, acc[i].x, acc[i].y, acc[i].z, cld[i], psid[i]});
  }
  const std::vector<double> u{0.04, -0.02, 0.03, 0.05, f[0].x, f[0].y, f[0].z, f[1].x, f[1].y, f[1].z};
  const std::vector<double> z{lam[0], lam[1], lam[2]}, theta{lt, ls, dt, ds, P.u_ref, P.mass, P.rho_t, P.cd0};
  ASSERT_EQ(theta.size(), M.m->layout().parameters.size());
  const auto r = M.residual(xd, x, u, z, theta);
  // Node 0 and the wings; per tether segment (a, b) of mass m: m/3 a_a + m/6 a_b
  // on a's inertia (and the same on b's), m g / 2 on each end.
  const double mu_t = P.rho_t * kPi / 4 * dt * dt, mu_s = P.rho_t * kPi / 4 * ds * ds;
  const double mt = mu_t * lt, ms = mu_s * ls;
  V in0 = a0 * (mt / 3) + V{0, 0, P.g * mt / 2}, in[2];
  for (int i = 0; i < 2; ++i) {
    in0 += a0 * (ms / 3) + acc[i] * (ms / 6) + V{0, 0, P.g * ms / 2};
    in[i] = acc[i] * (ms / 3) + a0 * (ms / 6) + V{0, 0, P.g * ms / 2} + acc[i] * P.mass + V{0, 0, P.g * P.mass};
  }
  // Constraint forces: lambda grad c, c0 = (|q0|^2 - l_t^2)/2, c_i = (|q_i - q0|^2 - l_s^2)/2.
  const V m0 = in0 + q0 * lam[0] - (q[0] - q0) * lam[1] - (q[1] - q0) * lam[2];
  std::vector<double> hand{q0d.x - v0.x, q0d.y - v0.y, q0d.z - v0.z};
  for (int i = 0; i < 2; ++i) hand.insert(hand.end(), {qd[i].x - v[i].x, qd[i].y - v[i].y, qd[i].z - v[i].z});
  hand.insert(hand.end(), {m0.x, m0.y, m0.z});
  for (int i = 0; i < 2; ++i) {
    const V mi = in[i] - P.aero(q[i], v[i], q0, cl[i], psi[i]) - f[i] + (q[i] - q0) * lam[1 + i];
    hand.insert(hand.end(), {mi.x, mi.y, mi.z});
  }
  hand.push_back(constraint_row(q0, v0, a0, lt, P.kappa));
  for (int i = 0; i < 2; ++i) hand.push_back(constraint_row(q[i] - q0, v[i] - v0, acc[i] - a0, ls, P.kappa));
  for (int i = 0; i < 2; ++i) hand.insert(hand.end(), {cld[i] - u[2 * i], psid[i] - u[2 * i + 1]});
  expect_rows(r, hand, *M.m);
}

// The tether drag (lumped on the end nodes, paper B Sect. 2.3) in uniform
// flow on a tether at rest: the closed form of a straight cylinder,
// 1/2 rho C_D d |L x u^| |u| u, half of it on the wing. It enters the
// momentum rows with a minus sign; the other rows do not see it.
TEST(DynamicsRowsByHand, SingleKiteTetherDragOnATetherAtRestIsHalfTheCylindersDrag) {
  Physics P;
  P.alpha = 0;  // uniform
  const double cdt = 1.1;
  const Model with(P.yaml("single_kite", cdt)), without(P.yaml("single_kite", 0));
  const V q{150, 40, 130}, u{P.u_ref, 0, 0};
  const double l = norm(q), d = 0.02;
  const std::vector<double> x{q.x, q.y, q.z, 0, 0, 0, 0.8, 0}, xd(8, 0.1), uu{0, 0, 0, 0, 0}, z{40};
  const std::vector<double> theta{l, d, P.u_ref, P.mass, P.rho_t, P.cd0};
  const auto rw = with.residual(xd, x, uu, z, theta), ro = without.residual(xd, x, uu, z, theta);
  const V drag = u * (0.5 * P.rho * cdt * d * norm(cross(q, u / norm(u))) * norm(u) * 0.5);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rw[3 + c] - ro[3 + c], -drag[c], 1e-7 * norm(drag)) << c;
  for (std::size_t k = 0; k < rw.size(); ++k)
    if (k < 3 || k > 5) {
      EXPECT_EQ(rw[k], ro[k]) << with.m->layout().residuals[k];
    }
  EXPECT_GT(norm(drag), 1.0);
}

// Paper B Eq. 36 on both sides of each bound, against the values by hand:
// the stress rows pi d^2 sigma - 4 lambda |segment| (the tension lambda
// |segment| over the area pi d^2 / 4 below sigma, multiplied out so the row
// is linear in lambda) and the anticollision row |q_2 - q_1|^2 - (f b)^2.
TEST(DynamicsRowsByHand, PathConstraintsOnBothSidesOfTheirBounds) {
  const Model M("{type: dual_kite, anticollision_factor: 2.5, stress_limit: 2e9}");
  const double sigma = 2e9, b = std::sqrt(200.0 * 10.0), dmin = 2.5 * b;  // the default wing: S 200 m^2, AR 10
  const double lt = 600, ls = 120, dt = 0.02, ds = 0.01;
  const V q0{300, 0, std::sqrt(lt * lt - 300.0 * 300.0)};
  auto h = [&](double separation, double lam_scale) {
    const double half = separation / 2, off = std::sqrt(ls * ls - half * half);
    const V q1 = q0 + V{0, half, off}, q2 = q0 + V{0, -half, off};
    std::vector<double> x{q0.x, q0.y, q0.z, 0, 0, 0};
    for (const V& q : {q1, q2}) x.insert(x.end(), {q.x, q.y, q.z, 0, 0, 0, 0.5, 0});
    const double lam0 = lam_scale * sigma * kPi * dt * dt / 4 / lt, lams = lam_scale * sigma * kPi * ds * ds / 4 / ls;
    return M.path_constraints(std::vector<double>(22, 0.0), x, std::vector<double>(10, 0.0), {lam0, lams, lams},
                              {lt, ls, dt, ds});
  };
  for (const double s : {0.6, 1.7})
    for (const double lam : {0.5, 1.25}) {
      const auto out = h(s * dmin, lam);
      // Tension lambda l over the area pi d^2 / 4 against sigma, times pi d^2.
      EXPECT_NEAR(out[0], kPi * dt * dt * sigma * (1 - lam), 1e-9 * kPi * dt * dt * sigma) << s << " " << lam;
      EXPECT_NEAR(out[1], kPi * ds * ds * sigma * (1 - lam), 1e-9 * kPi * ds * ds * sigma) << s << " " << lam;
      EXPECT_NEAR(out[2], kPi * ds * ds * sigma * (1 - lam), 1e-9 * kPi * ds * ds * sigma) << s << " " << lam;
      EXPECT_NEAR(out[3], (s * s - 1) * dmin * dmin, 1e-9 * dmin * dmin) << s << " " << lam;
    }
}
