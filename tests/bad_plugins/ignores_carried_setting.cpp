// A dynamics plugin that declares its wind speed as a setting carried as a
// parameter (VariableInfo::setting) but keeps using its member value: every
// value and derivative agrees (both derivatives by the carried value are
// zero), so only the kit's "carried settings change the residual" check can
// fail it. Otherwise a point mass on a rigid tether (paper B Eq. 7).
#include <numbers>

#include "kitewake/plugin/registration.hpp"

namespace {

using namespace kitewake;

class IgnoresCarriedSetting final : public KiteDynamicsT<IgnoresCarriedSetting> {
 public:
  explicit IgnoresCarriedSetting(const Parameters& p) : wind_(p.get_real("wind_speed")) {
    auto var = [](std::string n, std::string u, double nominal, double scale) {
      VariableInfo v;
      v.name = std::move(n), v.unit = std::move(u), v.nominal = nominal, v.scale = scale;
      return v;
    };
    layout_.states = {var("q.x", "m", 86.6, 100), var("q.y", "m", 0, 100), var("q.z", "m", 50, 100),
                      var("v.x", "m/s", 0, 20), var("v.y", "m/s", 20, 20), var("v.z", "m/s", 0, 20)};
    layout_.controls = {var("CL", "1", 1.0, 1.0)};
    layout_.algebraics = {var("lambda", "N/m", 25, 30)};
    layout_.parameters = {var("l", "m", 100, 100), var("wind_speed", "m/s", wind_, 10)};
    layout_.parameters[1].lower = layout_.parameters[1].upper = wind_;
    layout_.parameters[1].setting = "wind_speed";
    layout_.residuals = {"dq.x", "dq.y", "dq.z", "momentum.x", "momentum.y", "momentum.z", "constraint"};
    layout_.outputs = {"tether_force"};
    layout_.wings = {WingInfo{"wing", 10, 10, 1.0}};
  }
  static ParameterSpec parameters() {
    ParameterSpec s("Test-only: carries its wind speed as a parameter but ignores it.");
    s.real("wind_speed", 10, "m/s", "Uniform wind along +x.").at_least(0);
    return s;
  }
  const DaeLayout& layout() const override { return layout_; }

  template <class S>
  void dae_residual(const DaeArguments<S>& a, std::span<S> r) const {
    const Vec3<S> q{a.x[0], a.x[1], a.x[2]}, v{a.x[3], a.x[4], a.x[5]}, acc{a.xdot[3], a.xdot[4], a.xdot[5]};
    const Vec3<S> ua = Vec3<S>{S(wind_), S(0.0), S(0.0)} + a.induced[0] - v;  // the bug: wind_, not a.theta[1]
    const Vec3<S> f = ua * (0.6 * norm(ua) * a.u[0]) - Vec3<S>{S(0.0), S(0.0), S(98.1)} - q * a.z[0];
    for (int i = 0; i < 3; ++i) r[i] = a.xdot[i] - v[i];
    for (int i = 0; i < 3; ++i) r[3 + i] = 10.0 * acc[i] - f[i];
    r[6] = dot(q, acc) + dot(v, v) + 20.0 * dot(q, v) + 50.0 * (dot(q, q) - a.theta[0] * a.theta[0]);
  }
  template <class S>
  void dae_path_constraints(const DaeArguments<S>&, std::span<S>) const {}
  template <class S>
  void dae_outputs(const DaeArguments<S>& a, std::span<S> o) const {
    o[0] = a.z[0] * a.theta[0];
  }
  template <class S>
  void dae_wing_states(const DaeArguments<S>& a, std::span<WingState<S>> w) const {
    const Vec3<S> q{a.x[0], a.x[1], a.x[2]}, v{a.x[3], a.x[4], a.x[5]};
    w[0].position = q, w[0].velocity = v;
    w[0].wind = Vec3<S>{S(wind_), S(0.0), S(0.0)};
    w[0].apparent_wind = w[0].wind - v;
    w[0].lift_direction = Vec3<S>{S(0.0), S(0.0), S(1.0)};
    w[0].lift_coefficient = a.u[0];
  }

 private:
  double wind_;
  DaeLayout layout_;
};

}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<IgnoresCarriedSetting>("ignores_carried_setting", "0.0.1",
                                       "Test-only: a carried wind speed the residual never reads");
}
