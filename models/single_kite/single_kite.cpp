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
// Pumping operation (reeling): the tether length, reel speed and reel
// acceleration have bounds, the tether force and the airspeed optional
// limits (path constraints), and the guess orbit is `guess_windings` loops on
// a cone while the tether reels out by `guess_reel_stroke` and back in (the
// shape of AWEbox's ground-generation initial guess, with the reel-in).
//
// States x: q, dq, C_L, psi (and l, dl when reeling).
// Controls u: dC_L/dt, dpsi/dt (and ddl when reeling; f with fictitious_forces).
// Algebraic z: lambda (tension per unit length). Parameters theta: l (fixed only), d.

#include <algorithm>
#include <array>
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

// The guess orbit's shape (periodic_guess).
struct GuessOrbit {
  double tether_length, elevation, cone, speed, lift_coefficient;
  int windings;
  double reel_stroke, reel_out_fraction;

  explicit GuessOrbit(const Parameters& p)
      : tether_length(p.get_real("guess_tether_length")),
        elevation(p.get_real("guess_elevation")),
        cone(p.get_real("guess_cone")),
        speed(p.get_real("guess_speed")),
        lift_coefficient(p.get_real("guess_lift_coefficient")),
        windings(static_cast<int>(p.get_int("guess_windings"))),
        reel_stroke(p.get_real("guess_reel_stroke")),
        reel_out_fraction(p.get_real("guess_reel_out_fraction")) {}

  // The period: the windings flown at `speed` on the cone at the mean length.
  double period() const {
    return 2 * kPi * windings * (tether_length + 0.5 * reel_stroke) * std::sin(cone) / speed;
  }
  // The tether length over the period's fraction s in [0, 1) and its first
  // two time derivatives: reeled out by the stroke over the reel-out
  // fraction f, then in, each as half a cosine (speed zero at both turns).
  std::array<double, 3> length(double s) const {
    const double T = period(), f = reel_out_fraction, a = 0.5 * reel_stroke;
    if (s < f) {
      const double w = kPi / (f * T);
      const double c = w * s * T;
      return {tether_length + a * (1 - std::cos(c)), a * w * std::sin(c), a * w * w * std::cos(c)};
    }
    const double w = kPi / ((1 - f) * T);
    const double c = w * (s - f) * T;
    return {tether_length + a * (1 + std::cos(c)), -a * w * std::sin(c), -a * w * w * std::cos(c)};
  }
};

class SingleKite final : public KiteDynamicsT<SingleKite> {
 public:
  explicit SingleKite(const Parameters& p)
      : k_(p), wind_(p), guess_(p), reeling_(p.get_bool("reeling")), fictitious_(k_.fictitious_forces),
        tether_force_min_(p.get_real("tether_force_min")),
        tether_force_max_(p.get_real("tether_force_max")),
        airspeed_min_(p.get_real("airspeed_min")),
        airspeed_max_(p.get_real("airspeed_max")) {
    if (!reeling_ && guess_.reel_stroke != 0)
      throw InputError("guess_reel_stroke: reeling the guess needs `reeling: true`");
    if (tether_force_max_ > 0 && tether_force_min_ >= tether_force_max_)
      throw InputError("tether_force_min: must be below tether_force_max");
    if (airspeed_max_ > 0 && airspeed_min_ >= airspeed_max_)
      throw InputError("airspeed_min: must be below airspeed_max");
    if (p.get_real("reel_speed_min") >= p.get_real("reel_speed_max"))
      throw InputError("reel_speed_min: must be below reel_speed_max");
    if (p.get_real("tether_length_min") >= p.get_real("tether_length_max"))
      throw InputError("tether_length_min: must be below tether_length_max");
    // Nominal: the guess's tether at 30 deg elevation, crosswind at 40 m/s.
    const double l = guess_.tether_length, el = kPi / 6, v = 40;
    auto& L = layout_;
    L.states = {var("q.x", "m", l * std::cos(el), 100), var("q.y", "m", 0, 100), var("q.z", "m", l * std::sin(el), 100, p.get_real("min_height")),
                var("dq.x", "m/s", 0, 30), var("dq.y", "m/s", v, 30), var("dq.z", "m/s", 0, 30),
                var("CL", "1", 1.0, 1.0, 0.0, p.get_real("lift_coefficient_max")),
                var("psi", "rad", 0.0, 0.5236, -kPi / 6, kPi / 6)};
    L.states[6].nominal = std::min(1.0, L.states[6].upper);
    L.controls = {var("dCL", "1/s", 0, 5, -5, 5), var("dpsi", "rad/s", 0, 0.1, -0.1, 0.1)};
    L.algebraics = {var("lambda", "N/m", 50, 50, 0)};
    L.residuals = {"kinematics.x", "kinematics.y", "kinematics.z", "momentum.x", "momentum.y", "momentum.z",
                   "constraint", "controls.CL", "controls.psi"};
    if (reeling_) {
      const double amax = p.get_real("reel_acceleration_max");
      L.states.push_back(var("l", "m", l, l, p.get_real("tether_length_min"), p.get_real("tether_length_max")));
      L.states.push_back(var("dl", "m/s", 2, 5, p.get_real("reel_speed_min"), p.get_real("reel_speed_max")));
      L.states.back().nominal = std::clamp(2.0, L.states.back().lower, L.states.back().upper);
      L.controls.push_back(var("ddl", "m/s^2", 0, 1, -amax, amax));
      L.residuals.insert(L.residuals.end(), {"reeling.l", "reeling.dl"});
      L.tether_length_index = 8, L.reel_speed_index = 9;
    } else {
      L.parameters.push_back(var("l", "m", l, l, 10, 2000));
    }
    if (const double d = p.get_real("tether_diameter"); d > 0) L.parameters.push_back(var("d", "m", d, 0.01, d, d));
    else L.parameters.push_back(var("d", "m", 0.01, 0.01, 1e-4, 0.1));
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
    if (tether_force_min_ > 0) L.path_constraints.push_back("tether_force_min");
    if (tether_force_max_ > 0) L.path_constraints.push_back("tether_force_max");
    if (airspeed_min_ > 0) L.path_constraints.push_back("airspeed_min");
    if (airspeed_max_ > 0) L.path_constraints.push_back("airspeed_max");
    L.outputs = {"tether_force", "airspeed", "reel_out_power"};
    L.output_units = {"N", "m/s", "W"};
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
    s.real("tether_diameter", 0, "m", "A tether of this diameter (0: the diameter d is a design parameter).")
        .at_least(0)
        .at_most(0.1);
    s.real("lift_coefficient_max", 1.5, "1", "Upper bound of C_L (the polar's range of validity).").above(0);
    // Pumping operation: the limits of the reeling tether and of the flight.
    s.real("tether_length_min", 10, "m", "Shortest tether (reeling).").above(0);
    s.real("tether_length_max", 1e4, "m", "Longest tether (reeling).").above(0);
    s.real("reel_speed_min", -15, "m/s", "Fastest reel-in, as a negative reel-out speed (reeling).");
    s.real("reel_speed_max", 15, "m/s", "Fastest reel-out (reeling).");
    s.real("reel_acceleration_max", 5, "m/s^2", "Largest |reel acceleration| (reeling; the winch's limit).").above(0);
    s.real("tether_force_min", 0, "N", "Least tether force, a path constraint (0: none beyond a taut tether).")
        .at_least(0);
    s.real("tether_force_max", 0, "N", "Largest tether force, a path constraint (0: only the stress limit).")
        .at_least(0);
    s.real("airspeed_min", 0, "m/s", "Least airspeed, a path constraint (0: none).").at_least(0);
    s.real("airspeed_max", 0, "m/s", "Largest airspeed, a path constraint (0: none).").at_least(0);
    // The guess orbit of optimal control.
    s.real("guess_tether_length", 400, "m", "Guess orbit: tether length (at the start of reel-out).").above(0);
    s.real("guess_elevation", kPi / 6, "rad", "Guess orbit: elevation of the cone's axis.").above(0).below(kPi / 2);
    s.real("guess_cone", 15 * kPi / 180, "rad", "Guess orbit: half opening angle of the cone.").above(0).below(kPi / 4);
    s.real("guess_speed", 40, "m/s", "Guess orbit: speed along the windings.").above(0);
    s.real("guess_lift_coefficient", 0.8, "1", "Guess orbit: C_L.").above(0);
    s.integer("guess_windings", 1, "Guess orbit: loops per period.").at_least(1).at_most(20);
    s.real("guess_reel_stroke", 0, "m", "Guess orbit: tether reeled out over the reel-out phase and back in (reeling).")
        .at_least(0);
    s.real("guess_reel_out_fraction", 0.7, "1", "Guess orbit: share of the period spent reeling out.")
        .above(0)
        .below(1);
    return s;
  }

  const DaeLayout& layout() const override { return layout_; }

  // Guess orbit for optimal control: `guess_windings` circles at
  // `guess_speed` on a cone of half angle `guess_cone` about a tether
  // direction at `guess_elevation` (defaults: one circle at 40 m/s on a
  // 15 deg cone at 30 deg elevation, 400 m), at `guess_lift_coefficient`;
  // when reeling, with the tether reeled out by the stroke and back in
  // (GuessOrbit::length), the circles' radius following the length.
  double guess_loop_period() const override { return guess_.period(); }
  bool periodic_guess(double phase, std::span<double> x, std::span<double> u, std::span<double> z,
                      std::span<double> theta) const override {
    const auto& L = layout_;
    for (std::size_t k = 0; k < L.states.size(); ++k) x[k] = L.states[k].nominal;
    for (std::size_t k = 0; k < L.controls.size(); ++k) u[k] = 0;
    for (std::size_t k = 0; k < L.algebraics.size(); ++k) z[k] = L.algebraics[k].nominal;
    for (std::size_t k = 0; k < L.parameters.size(); ++k) theta[k] = L.parameters[k].nominal;
    const GuessOrbit& g = guess_;
    const double el = g.elevation, phi = 2 * kPi * g.windings * phase, b = g.cone;
    const auto [l, dl, ddl] = g.length(phase);
    const Vec3<double> ec{std::cos(el), 0, std::sin(el)}, e1{-std::sin(el), 0, std::cos(el)}, e2{0, 1, 0};
    const Vec3<double> dir = ec * std::cos(b) + (e1 * std::cos(phi) + e2 * std::sin(phi)) * std::sin(b);
    const Vec3<double> q = dir * l;
    // d/dt (l dir): the circle's speed across the tether (the guess speed at
    // the mean length, as the period counts it) and the reeling along it.
    Vec3<double> v = (e1 * -std::sin(phi) + e2 * std::cos(phi)) * (g.speed * (l / (g.tether_length + 0.5 * g.reel_stroke)));
    if (dl != 0) v += dir * dl;
    for (int c = 0; c < 3; ++c) x[c] = q[c], x[3 + c] = v[c];
    x[6] = std::min(g.lift_coefficient, L.states[6].upper);
    if (reeling_) x[8] = l, x[9] = dl, u[2] = ddl;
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
    const S force = a.z[0] * norm(s.q);
    h[0] = kPi * s.d * s.d * k_.stress_limit - 4.0 * force;
    int k = 1;
    if (tether_force_min_ > 0) h[k++] = force - tether_force_min_;
    if (tether_force_max_ > 0) h[k++] = tether_force_max_ - force;
    if (airspeed_min_ > 0 || airspeed_max_ > 0) {
      const S airspeed = norm(aero(a, s).apparent_wind);
      if (airspeed_min_ > 0) h[k++] = airspeed - airspeed_min_;
      if (airspeed_max_ > 0) h[k++] = airspeed_max_ - airspeed;
    }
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
  GuessOrbit guess_;
  bool reeling_, fictitious_;
  double tether_force_min_, tether_force_max_, airspeed_min_, airspeed_max_;  // 0: no such path constraint
  int settings_ = 0;  // the first of the settings in theta
  DaeLayout layout_;
};

}  // namespace kitewake::models

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<kitewake::models::SingleKite>("single_kite", "1.0.0",
                                              "One point-mass wing on one tether, fixed length or reeling");
}
