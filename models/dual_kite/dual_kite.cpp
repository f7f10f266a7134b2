#include "dual_kite.hpp"

#include <cmath>
#include <tuple>
#include <numbers>

#include "kite_physics/tether_drag.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/plugin/registration.hpp"

namespace kitewake::models {

namespace {
constexpr double kPi = std::numbers::pi;

VariableInfo var(std::string name, std::string unit, double nominal, double scale,
                 double lo = -std::numeric_limits<double>::infinity(),
                 double hi = std::numeric_limits<double>::infinity()) {
  VariableInfo v;
  v.name = std::move(name);
  v.unit = std::move(unit);
  v.nominal = nominal;
  v.scale = scale;
  v.lower = lo;
  v.upper = hi;
  return v;
}
// "a.b" (std::string's operator+ chains trip a false -Wrestrict in g++ 12).
std::string dotted(const std::string& a, const std::string& b) {
  std::string s = a;
  s.append(".").append(b);
  return s;
}
// "q1", "CL2", ...: the base name and a one-digit index.
std::string numbered(const char* base, int i) {
  std::string s(base);
  s.push_back(static_cast<char>('0' + i));
  return s;
}
}  // namespace

ParameterSpec DualKite::parameters() {
  ParameterSpec s("Point-mass dual-kite system (paper B Sect. 2); defaults are paper B's case "
                  "(Table 1, AWEbox 'mawero').");
  KiteParameters::declare(s, {200, 10, 1.0 / (0.0425 * kPi * 10), 0.008, 4000, 1464.23});
  WindProfile::declare(s, 11.979113452507281);
  s.real("anticollision_factor", 2.2, "1", "Minimum distance between the wings in spans (Eq. 36).").at_least(0);
  return s;
}

// Paper B's (AWEbox's) circular initial guess: node 0 at l_t = 600 m along
// 30 deg elevation, the wings on a 25 deg cone of l_s = 120 m above it, at
// 30 m/s groundspeed, in opposition, clockwise about x.
namespace {
struct CircleGuess {
  double lt = 600, ls = 120, cone = 25 * kPi / 180, el = 30 * kPi / 180, vg = 30;
  Vec3<double> axis() const { return {std::cos(el), 0, std::sin(el)}; }
  double radius() const { return ls * std::sin(cone); }
  double period() const { return 2 * kPi * radius() / vg; }
  // Wing i (0, 1) at loop phase in [0, 1): position and velocity.
  void wing(int i, double phase, Vec3<double>& q, Vec3<double>& v) const {
    const Vec3<double> zr{0, -1, 0}, yr{-std::sin(el), 0, std::cos(el)};
    const double phi = 2 * kPi * phase + i * kPi;
    const Vec3<double> er = zr * std::cos(phi) - yr * std::sin(phi);
    const Vec3<double> et = zr * -std::sin(phi) - yr * std::cos(phi);
    q = axis() * (lt + ls * std::cos(cone)) + er * radius();
    v = et * vg;
  }
};
}  // namespace

DualKite::DualKite(const Parameters& p)
    : k_(p),
      wind_(p),
      anticollision_(p.get_real("anticollision_factor")),
      fictitious_(k_.fictitious_forces) {
  const CircleGuess g;
  const double lt = g.lt, ls = g.ls;
  const Vec3<double> q0 = g.axis() * lt;
  auto& L = layout_;
  const char* xyz[3] = {"x", "y", "z"};
  auto push3 = [&](std::vector<VariableInfo>& v, const std::string& n, const std::string& unit, const Vec3<double>& nom,
                   double scale, double zmin = -std::numeric_limits<double>::infinity()) {
    for (int c = 0; c < 3; ++c)
      v.push_back(var(dotted(n, xyz[c]), unit, nom[c], scale, c == 2 ? zmin : -std::numeric_limits<double>::infinity()));
  };
  push3(L.states, "q0", "m", q0, 100, 200);
  push3(L.states, "dq0", "m/s", {0, 0, 0}, 30);
  for (int i = 0; i < 2; ++i) {
    Vec3<double> qi, vi;
    g.wing(i, 0.0, qi, vi);
    push3(L.states, numbered("q", i + 1), "m", qi, 100, 200);
    push3(L.states, numbered("dq", i + 1), "m/s", vi, 30);
    L.states.push_back(var(numbered("CL", i + 1), "1", 1.0, 1.0, 0.0, 1.0));
    L.states.push_back(var(numbered("psi", i + 1), "rad", 0.0, 0.5236, -kPi / 6, kPi / 6));
  }
  for (int i = 0; i < 2; ++i) {
    L.controls.push_back(var(numbered("dCL", i + 1), "1/s", 0, 5, -5, 5));
    L.controls.push_back(var(numbered("dpsi", i + 1), "rad/s", 0, 0.1, -0.1, 0.1));
  }
  if (fictitious_) {
    for (int i = 0; i < 2; ++i) push3(L.controls, numbered("f", i + 1), "N", {0, 0, 0}, 4.7885e5);
    for (std::size_t k = 4; k < L.controls.size(); ++k) L.controls[k].homotopy = true;
  }
  L.algebraics = {var("lambda0", "N/m", 2.6432e5, 2.6432e5, 0), var("lambda1", "N/m", 6.6081e5, 6.6081e5, 0),
                  var("lambda2", "N/m", 6.6081e5, 6.6081e5, 0)};
  L.parameters = {var("l_t", "m", lt, lt, 10, 700), var("l_s", "m", ls, ls, 0.01, 1000),
                  var("d_t", "m", 0.02, 0.02, 1e-4, 0.1), var("d_s", "m", 0.01, 0.01, 1e-4, 0.1)};
  // Settings carried as parameters (VariableInfo::setting, theta[kSettings..]):
  // held at their value by the optimizer, which can differentiate by them.
  for (const auto& [name, unit, value, scale] :
       {std::tuple{"wind_speed", "m/s", wind_.speed, 10.0}, std::tuple{"wing_mass", "kg", k_.wing.mass, 1000.0},
        std::tuple{"tether_density", "kg/m^3", k_.tether_density, 1000.0}, std::tuple{"cd0", "1", k_.wing.cd0, 0.01}}) {
    L.parameters.push_back(var(name, unit, value, scale, value, value));
    L.parameters.back().setting = name;
  }
  for (const char* group : {"kinematics", "momentum"})
    for (const char* n : {"q0", "q1", "q2"})
      for (int c = 0; c < 3; ++c) L.residuals.push_back(dotted(dotted(group, n), xyz[c]));
  L.residuals.insert(L.residuals.end(), {"constraint.main", "constraint.secondary1", "constraint.secondary2",
                                         "controls.CL1", "controls.psi1", "controls.CL2", "controls.psi2"});
  L.path_constraints = {"stress.main", "stress.secondary1", "stress.secondary2", "anticollision"};
  L.outputs = {"tether_force", "tension_secondary1", "tension_secondary2", "airspeed1", "airspeed2"};
  L.output_units = {"N", "N", "N", "m/s", "m/s"};
  L.invariants = {"length_error.main", "length_error.secondary1", "length_error.secondary2"};
  const double b = k_.wing.span();
  // Each wing's states: q, dq, CL, psi from wing_offset(i); outputs 3 + i its airspeed.
  L.wings = {WingInfo{"wing1", b, k_.wing.aspect_ratio, k_.wing.span_efficiency, wing_offset(0),
                      wing_offset(0) + 6, wing_offset(0) + 7, 3},
             WingInfo{"wing2", b, k_.wing.aspect_ratio, k_.wing.span_efficiency, wing_offset(1),
                      wing_offset(1) + 6, wing_offset(1) + 7, 4}};
  L.anchor_position_index = 0;  // q0, the junction node
  L.tether_force_output = 0;
  // Role reversal (paper B Eq. 60): wing 1's states with wing 2's.
  L.symmetry.resize(L.states.size());
  for (int k = 0; k < 6; ++k) L.symmetry[k] = k;
  for (int k = 0; k < 8; ++k) {
    L.symmetry[wing_offset(0) + k] = wing_offset(1) + k;
    L.symmetry[wing_offset(1) + k] = wing_offset(0) + k;
  }
  // ... and wing 1's controls with wing 2's (dCL, dpsi, then f when present).
  L.control_symmetry = {2, 3, 0, 1};
  if (fictitious_) L.control_symmetry.insert(L.control_symmetry.end(), {7, 8, 9, 4, 5, 6});
}

double DualKite::guess_loop_period() const { return CircleGuess{}.period(); }

bool DualKite::periodic_guess(double phase, std::span<double> x, std::span<double> u, std::span<double> z,
                              std::span<double> theta) const {
  const CircleGuess g;
  const auto& L = layout_;
  for (std::size_t k = 0; k < L.states.size(); ++k) x[k] = L.states[k].nominal;
  for (std::size_t k = 0; k < L.controls.size(); ++k) u[k] = 0;
  for (std::size_t k = 0; k < L.algebraics.size(); ++k) z[k] = L.algebraics[k].nominal;
  for (std::size_t k = 0; k < L.parameters.size(); ++k) theta[k] = L.parameters[k].nominal;
  for (int i = 0; i < 2; ++i) {
    Vec3<double> q, v;
    g.wing(i, phase, q, v);
    const int o = wing_offset(i);
    for (int c = 0; c < 3; ++c) x[o + c] = q[c], x[o + 3 + c] = v[c];
  }
  return true;
}

void DualKite::invariants(std::span<const double> x, std::span<const double> theta, std::span<double> out) const {
  const Vec3<double> q0{x[0], x[1], x[2]};
  out[0] = norm(q0) - theta[0];
  for (int i = 0; i < 2; ++i) {
    const int o = wing_offset(i);
    out[1 + i] = norm(Vec3<double>{x[o], x[o + 1], x[o + 2]} - q0) - theta[1];
  }
}

template <class S>
struct DualKite::Forces {
  Vec3<S> node0, wing[2];  // external forces: aerodynamics, tether drag, fictitious
  WingAero<S> aero[2];
};

template <class S>
DualKite::Forces<S> DualKite::forces(const DaeArguments<S>& a) const {
  auto vec = [&](std::span<const S> v, int k) { return Vec3<S>{v[k], v[k + 1], v[k + 2]}; };
  Forces<S> f;
  const Vec3<S> q0 = vec(a.x, kQ0), v0 = vec(a.x, kDq0), zero{};
  const S dt = a.theta[2], ds = a.theta[3];
  const WindAtSpeed<S> wind{wind_, a.theta[kSettings]};
  // Main tether: ground (fixed) to node 0; its lower share goes to the ground.
  f.node0 += lumped_tether_drag(zero, zero, q0, v0, dt, k_.tether_drag_coefficient, k_.air_density, k_.tether_drag_elements, wind).upper;
  for (int i = 0; i < 2; ++i) {
    const int o = wing_offset(i);
    const Vec3<S> qi = vec(a.x, o), vi = vec(a.x, o + 3);
    const auto td = lumped_tether_drag(q0, v0, qi, vi, ds, k_.tether_drag_coefficient, k_.air_density, k_.tether_drag_elements, wind);
    f.node0 += td.lower;
    const Vec3<S> er = (qi - q0) / norm(qi - q0);  // Eq. 13
    f.aero[i] = wing_aerodynamics(k_.wing, k_.air_density, wind.at(qi), a.induced[i], vi, er, a.x[o + 6], a.x[o + 7],
                                  a.theta[kSettings + 3]);
    f.wing[i] = f.aero[i].force + td.upper;
    if (fictitious_) f.wing[i] += vec(a.u, 4 + 3 * i);
  }
  return f;
}

template <class S>
void DualKite::dae_residual(const DaeArguments<S>& a, std::span<S> r) const {
  auto vec = [&](std::span<const S> v, int k) { return Vec3<S>{v[k], v[k + 1], v[k + 2]}; };
  const S lt = a.theta[0], ls = a.theta[1], dt = a.theta[2], ds = a.theta[3];
  const Vec3<S> q0 = vec(a.x, kQ0), v0 = vec(a.x, kDq0), a0 = vec(a.xdot, kDq0);
  const Vec3<S> ez{S(0.0), S(0.0), S(1.0)};
  // Tether inertia (Eq. 8): M_t = mu_t l_t / 3, M_s = mu_s l_s / 3, mu = rho_t pi d^2 / 4.
  const S wing_mass = a.theta[kSettings + 1], density = a.theta[kSettings + 2];
  const S Mt = density * kPi / 4 * dt * dt * lt / 3.0;
  const S Ms = density * kPi / 4 * ds * ds * ls / 3.0;
  const auto f = forces(a);
  Vec3<S> q[2], v[2], acc[2];
  for (int i = 0; i < 2; ++i) {
    const int o = wing_offset(i);
    q[i] = vec(a.x, o), v[i] = vec(a.x, o + 3), acc[i] = vec(a.xdot, o + 3);
  }
  // Kinematics: dq/dt = v.
  for (int c = 0; c < 3; ++c) r[c] = a.xdot[kQ0 + c] - a.x[kDq0 + c];
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) r[3 + 3 * i + c] = a.xdot[wing_offset(i) + c] - a.x[wing_offset(i) + 3 + c];
  // Momentum (Eq. 7-9): M ddq - F_ext + grad(c)^T lambda = 0.
  const S l0 = a.z[0];
  const Vec3<S> r1 = q[0] - q0, r2 = q[1] - q0;
  const Vec3<S> m0 = a0 * (Mt + 2.0 * Ms) + (acc[0] + acc[1]) * (0.5 * Ms) - f.node0 + ez * (1.5 * k_.gravity * (Mt + 2.0 * Ms)) +
                     q0 * l0 - r1 * a.z[1] - r2 * a.z[2];
  for (int c = 0; c < 3; ++c) r[9 + c] = m0[c];
  for (int i = 0; i < 2; ++i) {
    const Vec3<S> ri = i == 0 ? r1 : r2;
    const Vec3<S> mi = a0 * (0.5 * Ms) + acc[i] * (Ms + wing_mass) - f.wing[i] + ez * (k_.gravity * (wing_mass + 1.5 * Ms)) +
                       ri * a.z[1 + i];
    for (int c = 0; c < 3; ++c) r[12 + 3 * i + c] = mi[c];
  }
  // Holonomic constraints (Eq. 5), index-reduced with Baumgarte stabilization.
  const double k = k_.baumgarte, k2 = k_.baumgarte * k_.baumgarte;
  r[18] = dot(q0, a0) + dot(v0, v0) + 2.0 * k * dot(q0, v0) + k2 * 0.5 * (dot(q0, q0) - lt * lt);
  for (int i = 0; i < 2; ++i) {
    const Vec3<S> ri = i == 0 ? r1 : r2, vi = v[i] - v0, ai = acc[i] - a0;
    r[19 + i] = dot(ri, ai) + dot(vi, vi) + 2.0 * k * dot(ri, vi) + k2 * 0.5 * (dot(ri, ri) - ls * ls);
  }
  // Lift coefficient and roll driven by their rates.
  for (int i = 0; i < 2; ++i) {
    const int o = wing_offset(i);
    r[21 + 2 * i] = a.xdot[o + 6] - a.u[2 * i];
    r[22 + 2 * i] = a.xdot[o + 7] - a.u[2 * i + 1];
  }
}

template <class S>
void DualKite::dae_path_constraints(const DaeArguments<S>& a, std::span<S> h) const {
  auto vec = [&](std::span<const S> v, int k) { return Vec3<S>{v[k], v[k + 1], v[k + 2]}; };
  const Vec3<S> q0 = vec(a.x, kQ0), q1 = vec(a.x, wing_offset(0)), q2 = vec(a.x, wing_offset(1));
  const S dt = a.theta[2], ds = a.theta[3];
  // Tether stress (Eq. 36), tension = lambda times the segment length.
  h[0] = kPi * dt * dt * k_.stress_limit - 4.0 * a.z[0] * norm(q0);
  h[1] = kPi * ds * ds * k_.stress_limit - 4.0 * a.z[1] * norm(q1 - q0);
  h[2] = kPi * ds * ds * k_.stress_limit - 4.0 * a.z[2] * norm(q2 - q0);
  // Anticollision: the wings at least anticollision_factor spans apart (Eq. 36
  // prints the difference the other way round).
  const double dmin = anticollision_ * k_.wing.span();
  h[3] = dot(q2 - q1, q2 - q1) - dmin * dmin;
}

template <class S>
void DualKite::dae_outputs(const DaeArguments<S>& a, std::span<S> o) const {
  auto vec = [&](std::span<const S> v, int k) { return Vec3<S>{v[k], v[k + 1], v[k + 2]}; };
  const Vec3<S> q0 = vec(a.x, kQ0);
  o[0] = a.z[0] * a.theta[0];  // F_t = lambda_0 l_t (Eq. 35)
  const auto f = forces(a);
  for (int i = 0; i < 2; ++i) {
    o[1 + i] = a.z[1 + i] * norm(vec(a.x, wing_offset(i)) - q0);
    o[3 + i] = norm(f.aero[i].apparent_wind);
  }
}

template <class S>
void DualKite::dae_wing_states(const DaeArguments<S>& a, std::span<WingState<S>> w) const {
  auto vec = [&](std::span<const S> v, int k) { return Vec3<S>{v[k], v[k + 1], v[k + 2]}; };
  const auto f = forces(a);
  for (int i = 0; i < 2; ++i) {
    const int o = wing_offset(i);
    w[i].position = vec(a.x, o);
    w[i].velocity = vec(a.x, o + 3);
    w[i].apparent_wind = f.aero[i].apparent_wind;
    w[i].lift_direction = f.aero[i].lift_direction;
    w[i].wind = wind_.at(w[i].position, a.theta[kSettings]);
    w[i].lift_coefficient = a.x[o + 6];
  }
}

}  // namespace kitewake::models

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<kitewake::models::DualKite>("dual_kite", "1.0.0",
                                            "Point-mass dual-kite system, index-reduced Lagrangian DAE (paper B Sect. 2)");
}
