// Test-only dynamics plugin `test_tethered_mass`: one wing as a point mass on
// a rigid tether from the origin, in the index-reduced Lagrangian form of
// paper B Eq. 7 with Baumgarte stabilization, lift and drag as in Eq. 11-14.
// Small enough to read in one go; it exercises the dynamics conformance suite
// until the real `dual_kite` and `single_kite` plugins exist.

#include <numbers>

#include "kitewake/plugin/registration.hpp"

namespace {

using namespace kitewake;

class TetheredMass final : public KiteDynamicsT<TetheredMass> {
 public:
  explicit TetheredMass(const Parameters& p)
      : mass_(p.get_real("mass")), area_(p.get_real("area")), aspect_ratio_(p.get_real("aspect_ratio")),
        cd0_(p.get_real("cd0")), wind_(p.get_real("wind")), kappa_(p.get_real("baumgarte")) {
    const double l = p.get_real("tether_length");
    const double s30 = 0.5, c30 = std::sqrt(3.0) / 2;
    auto var = [](std::string n, std::string u, double nominal, double scale) {
      VariableInfo v;
      v.name = std::move(n), v.unit = std::move(u), v.nominal = nominal, v.scale = scale;
      return v;
    };
    layout_.states = {var("q.x", "m", l * c30, l), var("q.y", "m", 0, l), var("q.z", "m", l * s30, l),
                      var("v.x", "m/s", 0, 20), var("v.y", "m/s", 20, 20), var("v.z", "m/s", 0, 20)};
    layout_.controls = {var("CL", "1", 1.0, 1.0)};
    layout_.controls[0].lower = 0, layout_.controls[0].upper = 1.5;
    layout_.algebraics = {var("lambda", "N/m", 25, 30)};
    layout_.parameters = {var("l", "m", l, l)};
    layout_.parameters[0].lower = 1;
    layout_.residuals = {"dq.x", "dq.y", "dq.z", "momentum.x", "momentum.y", "momentum.z", "constraint"};
    layout_.path_constraints = {"tether_tension"};
    layout_.outputs = {"tether_force"};
    const double span = std::sqrt(aspect_ratio_ * area_);
    layout_.wings = {WingInfo{"wing", span, aspect_ratio_, 1.0}};
  }

  static ParameterSpec parameters() {
    ParameterSpec s("A point-mass wing on a rigid tether (test-only).");
    s.real("mass", 10, "kg", "Wing mass.").above(0);
    s.real("area", 10, "m^2", "Wing area S.").above(0);
    s.real("aspect_ratio", 10, "1", "Aspect ratio AR.").above(0);
    s.real("cd0", 0.01, "1", "Parasitic drag coefficient.").at_least(0);
    s.real("wind", 10, "m/s", "Uniform wind along +x.");
    s.real("baumgarte", 10, "1/s", "Baumgarte constant kappa.").above(0);
    s.real("tether_length", 100, "m", "Nominal tether length.").above(0);
    return s;
  }

  const DaeLayout& layout() const override { return layout_; }

  template <class S>
  Vec3<S> force(const DaeArguments<S>& a, Vec3<S>* ua_out = nullptr, Vec3<S>* el_out = nullptr) const {
    const Vec3<S> q{a.x[0], a.x[1], a.x[2]}, v{a.x[3], a.x[4], a.x[5]};
    const Vec3<S> ua = Vec3<S>{S(wind_), S(0.0), S(0.0)} + a.induced[0] - v;  // Eq. 11
    const Vec3<S> et = cross(ua, q);
    const Vec3<S> el_raw = cross(et, ua);
    const Vec3<S> el = el_raw / norm(el_raw);  // Eq. 12
    const S cl = a.u[0];
    const S cd = cd0_ + cl * cl / (std::numbers::pi * aspect_ratio_);  // Eq. 14
    const S speed = norm(ua);
    const S qbar = 0.5 * 1.225 * area_ * speed;
    if (ua_out) *ua_out = ua;
    if (el_out) *el_out = el;
    return el * (qbar * cl * speed) + ua * (qbar * cd);
  }

  template <class S>
  void dae_residual(const DaeArguments<S>& a, std::span<S> r) const {
    const Vec3<S> q{a.x[0], a.x[1], a.x[2]}, v{a.x[3], a.x[4], a.x[5]};
    const Vec3<S> acc{a.xdot[3], a.xdot[4], a.xdot[5]};
    const S lambda = a.z[0], l = a.theta[0];
    const Vec3<S> f = force(a) - Vec3<S>{S(0.0), S(0.0), S(mass_ * 9.81)} - q * lambda;
    for (int i = 0; i < 3; ++i) r[i] = a.xdot[i] - v[i];
    for (int i = 0; i < 3; ++i) r[3 + i] = mass_ * acc[i] - f[i];
    const S c = 0.5 * (dot(q, q) - l * l);
    r[6] = dot(q, acc) + dot(v, v) + 2 * kappa_ * dot(q, v) + kappa_ * kappa_ * c;
  }

  template <class S>
  void dae_path_constraints(const DaeArguments<S>& a, std::span<S> h) const {
    h[0] = a.z[0];
  }

  template <class S>
  void dae_outputs(const DaeArguments<S>& a, std::span<S> o) const {
    const Vec3<S> q{a.x[0], a.x[1], a.x[2]};
    o[0] = a.z[0] * norm(q);
  }

  template <class S>
  void dae_wing_states(const DaeArguments<S>& a, std::span<WingState<S>> w) const {
    Vec3<S> ua, el;
    force(a, &ua, &el);
    w[0].position = {a.x[0], a.x[1], a.x[2]};
    w[0].velocity = {a.x[3], a.x[4], a.x[5]};
    w[0].apparent_wind = ua;
    w[0].lift_direction = el;
    w[0].wind = {S(wind_), S(0.0), S(0.0)};
    w[0].lift_coefficient = a.u[0];
  }

 private:
  double mass_, area_, aspect_ratio_, cd0_, wind_, kappa_;
  DaeLayout layout_;
};

}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<TetheredMass>("test_tethered_mass", "0.1.0",
                              "Test-only: a point-mass wing on a rigid tether (index-reduced DAE)");
}
