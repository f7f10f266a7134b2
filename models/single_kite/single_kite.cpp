// `single_kite`: one point-mass wing on one tether from the ground station at
// the origin, with the building blocks of `dual_kite` (paper B Sect. 2): the
// index-reduced Lagrangian form with Baumgarte stabilization, lift and drag
// with roll, tether drag lumped on the end nodes, tether inertia and weight.
// Fixed tether length (theta: l, d), or, with `reeling: true`, the tether
// length as a state driven by its acceleration (pumping airborne wind energy):
//   c = (|q|^2 - l^2) / 2,  c' = q.v - l l',  c'' = q.a + v.v - l'^2 - l l''.
// The tether's mass is taken at its current length; the momentum flux of
// reeled tether (AWEbox's small open-system correction) is neglected.
//
// States x: q, dq, C_L, psi (and l, dl when reeling).
// Controls u: dC_L/dt, dpsi/dt (and ddl when reeling; f with fictitious_forces).
// Algebraic z: lambda (tension per unit length). Parameters theta: l (fixed only), d.

#include <cmath>
#include <tuple>
#include <numbers>

#include "kite_physics/kite_parameters.hpp"
#include "kite_physics/tether_drag.hpp"
#include "kite_physics/wind_profile.hpp"
#include "kitewake/kernels/wing_aerodynamics.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/plugin/registration.hpp"

namespace kitewake::models {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

VariableInfo var(const char* name, const char* unit, double nominal, double scale, double lo = -kInf, double hi = kInf) {
  VariableInfo v;
  v.name = name, v.unit = unit, v.nominal = nominal, v.scale = scale, v.lower = lo, v.upper = hi;
  return v;
}
}  // namespace

class SingleKite final : public KiteDynamicsT<SingleKite> {
  static constexpr double kGuessLength = 400, kGuessCone = 15 * kPi / 180, kGuessSpeed = 40;

 public:
  explicit SingleKite(const Parameters& p)
      : k_(p), wind_(p), reeling_(p.get_bool("reeling")), fictitious_(k_.fictitious_forces) {
    // Nominal: 400 m of tether at 30 deg elevation, crosswind at 40 m/s.
    const double l = 400, el = kPi / 6, v = 40;
    auto& L = layout_;
    L.states = {var("q.x", "m", l * std::cos(el), 100), var("q.y", "m", 0, 100), var("q.z", "m", l * std::sin(el), 100, p.get_real("min_height")),
                var("dq.x", "m/s", 0, 30), var("dq.y", "m/s", v, 30), var("dq.z", "m/s", 0, 30),
                var("CL", "1", 1.0, 1.0, 0.0, 1.5), var("psi", "rad", 0.0, 0.5236, -kPi / 6, kPi / 6)};
    L.controls = {var("dCL", "1/s", 0, 5, -5, 5), var("dpsi", "rad/s", 0, 0.1, -0.1, 0.1)};
    L.algebraics = {var("lambda", "N/m", 50, 50, 0)};
    L.residuals = {"kinematics.x", "kinematics.y", "kinematics.z", "momentum.x", "momentum.y", "momentum.z",
                   "constraint", "controls.CL", "controls.psi"};
    if (reeling_) {
      L.states.push_back(var("l", "m", l, l, 10));
      L.states.push_back(var("dl", "m/s", 2, 5, -15, 15));
      L.controls.push_back(var("ddl", "m/s^2", 0, 1, -5, 5));
      L.residuals.insert(L.residuals.end(), {"reeling.l", "reeling.dl"});
    } else {
      L.parameters.push_back(var("l", "m", l, l, 10, 2000));
    }
    L.parameters.push_back(var("d", "m", 0.01, 0.01, 1e-4, 0.1));
    // Settings carried as parameters (VariableInfo::setting): held at their
    // value by the optimizer, which can differentiate its optimum by them.
    settings_ = static_cast<int>(L.parameters.size());
    for (const auto& [name, unit, value, scale] :
         {std::tuple{"wind_speed", "m/s", wind_.speed, 10.0}, std::tuple{"wing_mass", "kg", k_.wing.mass, 10.0},
          std::tuple{"tether_density", "kg/m^3", k_.tether_density, 1000.0}, std::tuple{"cd0", "1", k_.wing.cd0, 0.01}}) {
      L.parameters.push_back(var(name, unit, value, scale, value, value));
      L.parameters.back().setting = name;
    }
    if (fictitious_)
      for (const char* n : {"f.x", "f.y", "f.z"}) {
        L.controls.push_back(var(n, "N", 0, 1e4));
        L.controls.back().homotopy = true;
      }
    L.path_constraints = {"stress"};
    L.outputs = {"tether_force", "airspeed", "reel_out_power"};
    L.invariants = {"length_error"};
    L.wings = {WingInfo{"wing", k_.wing.span(), k_.wing.aspect_ratio, k_.wing.span_efficiency, 0, 6, 7, 1}};
    L.tether_force_output = 0;
  }

  static ParameterSpec parameters() {
    ParameterSpec s("One point-mass wing on one tether (fixed length or reeling).");
    KiteParameters::declare(s, {20, 10, 1.0, 0.01, 40, 970});
    WindProfile::declare(s, 10.0);
    s.boolean("reeling", false, "Tether length as a state with reel-out speed and acceleration.");
    s.real("min_height", 0.0, "m", "Lowest altitude of the wing: the lower bound of q.z in optimal control.").at_least(0);
    return s;
  }

  const DaeLayout& layout() const override { return layout_; }

  // Guess orbit for optimal control: a circle at 40 m/s on a 15 deg cone
  // about the nominal tether direction (30 deg elevation, 400 m), at C_L 0.8.
  double guess_loop_period() const override { return 2 * kPi * kGuessLength * std::sin(kGuessCone) / kGuessSpeed; }
  bool periodic_guess(double phase, std::span<double> x, std::span<double> u, std::span<double> z,
                      std::span<double> theta) const override {
    const auto& L = layout_;
    for (std::size_t k = 0; k < L.states.size(); ++k) x[k] = L.states[k].nominal;
    for (std::size_t k = 0; k < L.controls.size(); ++k) u[k] = 0;
    for (std::size_t k = 0; k < L.algebraics.size(); ++k) z[k] = L.algebraics[k].nominal;
    for (std::size_t k = 0; k < L.parameters.size(); ++k) theta[k] = L.parameters[k].nominal;
    const double el = kPi / 6, phi = 2 * kPi * phase, l = kGuessLength, b = kGuessCone;
    const Vec3<double> ec{std::cos(el), 0, std::sin(el)}, e1{-std::sin(el), 0, std::cos(el)}, e2{0, 1, 0};
    const Vec3<double> q = (ec * std::cos(b) + (e1 * std::cos(phi) + e2 * std::sin(phi)) * std::sin(b)) * l;
    const Vec3<double> v = (e1 * -std::sin(phi) + e2 * std::cos(phi)) * kGuessSpeed;
    for (int c = 0; c < 3; ++c) x[c] = q[c], x[3 + c] = v[c];
    x[6] = 0.8;
    return true;
  }

  void invariants(std::span<const double> x, std::span<const double> theta, std::span<double> out) const override {
    out[0] = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - (reeling_ ? x[8] : theta[0]);
  }

  template <class S>
  struct State {
    Vec3<S> q, v, a;
    S l, dl, ddl, d;
    S wind_speed, wing_mass, tether_density, cd0;  // the settings carried as parameters
  };
  template <class S>
  State<S> state(const DaeArguments<S>& a) const {
    State<S> s;
    s.q = {a.x[0], a.x[1], a.x[2]};
    s.v = {a.x[3], a.x[4], a.x[5]};
    s.a = {a.xdot[3], a.xdot[4], a.xdot[5]};
    if (reeling_) {
      s.l = a.x[8], s.dl = a.x[9], s.ddl = a.u[2], s.d = a.theta[0];
    } else {
      s.l = a.theta[0], s.dl = S(0.0), s.ddl = S(0.0), s.d = a.theta[1];
    }
    s.wind_speed = a.theta[settings_], s.wing_mass = a.theta[settings_ + 1], s.tether_density = a.theta[settings_ + 2];
    s.cd0 = a.theta[settings_ + 3];
    return s;
  }
  template <class S>
  WingAero<S> aero(const DaeArguments<S>& a, const State<S>& s) const {
    return wing_aerodynamics(k_.wing, k_.air_density, wind_.at(s.q, s.wind_speed), a.induced[0], s.v, s.q / norm(s.q),
                             a.x[6], a.x[7], s.cd0);
  }

  template <class S>
  void dae_residual(const DaeArguments<S>& a, std::span<S> r) const {
    const State<S> s = state(a);
    const S mt = s.tether_density * kPi / 4 * s.d * s.d * s.l;
    const Vec3<S> zero{};
    Vec3<S> f = aero(a, s).force + lumped_tether_drag(zero, zero, s.q, s.v, s.d, k_.tether_drag_coefficient, k_.air_density,
                                                      k_.tether_drag_elements, WindAtSpeed<S>{wind_, s.wind_speed})
                                       .upper;
    if (fictitious_) {
      const int k = reeling_ ? 3 : 2;
      f += Vec3<S>{a.u[k], a.u[k + 1], a.u[k + 2]};
    }
    const Vec3<S> ez{S(0.0), S(0.0), S(1.0)};
    const S lambda = a.z[0];
    for (int c = 0; c < 3; ++c) r[c] = a.xdot[c] - a.x[3 + c];
    const Vec3<S> m = s.a * (s.wing_mass + mt / 3.0) - f + ez * (k_.gravity * (s.wing_mass + 0.5 * mt)) + s.q * lambda;
    for (int c = 0; c < 3; ++c) r[3 + c] = m[c];
    const S c = 0.5 * (dot(s.q, s.q) - s.l * s.l);
    const S cdot = dot(s.q, s.v) - s.l * s.dl;
    const S cddot = dot(s.q, s.a) + dot(s.v, s.v) - s.dl * s.dl - s.l * s.ddl;
    r[6] = cddot + 2.0 * k_.baumgarte * cdot + k_.baumgarte * k_.baumgarte * c;
    r[7] = a.xdot[6] - a.u[0];
    r[8] = a.xdot[7] - a.u[1];
    if (reeling_) {
      r[9] = a.xdot[8] - a.x[9];
      r[10] = a.xdot[9] - a.u[2];
    }
  }
  template <class S>
  void dae_path_constraints(const DaeArguments<S>& a, std::span<S> h) const {
    const State<S> s = state(a);
    h[0] = kPi * s.d * s.d * k_.stress_limit - 4.0 * a.z[0] * norm(s.q);
  }
  template <class S>
  void dae_outputs(const DaeArguments<S>& a, std::span<S> o) const {
    const State<S> s = state(a);
    o[0] = a.z[0] * norm(s.q);
    o[1] = norm(aero(a, s).apparent_wind);
    o[2] = o[0] * s.dl;
  }
  template <class S>
  void dae_wing_states(const DaeArguments<S>& a, std::span<WingState<S>> w) const {
    const State<S> s = state(a);
    const auto ae = aero(a, s);
    w[0].position = s.q;
    w[0].velocity = s.v;
    w[0].apparent_wind = ae.apparent_wind;
    w[0].lift_direction = ae.lift_direction;
    w[0].wind = wind_.at(s.q, s.wind_speed);
    w[0].lift_coefficient = a.x[6];
  }

 private:
  KiteParameters k_;
  WindProfile wind_;
  bool reeling_, fictitious_;
  int settings_ = 0;  // the first of the settings in theta
  DaeLayout layout_;
};

}  // namespace kitewake::models

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<kitewake::models::SingleKite>("single_kite", "1.0.0",
                                              "One point-mass wing on one tether, fixed length or reeling");
}
