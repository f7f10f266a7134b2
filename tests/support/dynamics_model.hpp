#pragma once
// A kite-dynamics plugin made from a YAML snippet through the real plugin
// registry, with its residual at plain vectors (for the dynamics tests).

#include <memory>
#include <string>
#include <vector>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake::testing {

struct DynamicsModel {
  PluginRegistry registry;
  std::shared_ptr<KiteDynamics> m;
  // `yaml`: the dynamics slot's value, e.g. "{type: single_kite, wind_speed: 12}".
  explicit DynamicsModel(const std::string& yaml) {
    registry.discover(plugin_search_path());
    ParameterSpec slot("test");
    slot.component("dynamics", ComponentKind::dynamics, "", "model");
    const Parameters p = load_yaml_text("dynamics: " + yaml, "test.yaml", slot, registry);
    m = registry.create_as<KiteDynamics>(p.get_component("dynamics"), ComponentKind::dynamics, "kite dynamics");
  }
  // theta as given, then the parameters it leaves out (the settings the
  // model carries as parameters, VariableInfo::setting) at their values.
  std::vector<double> with_settings(std::vector<double> theta) const {
    const auto& P = m->layout().parameters;
    for (std::size_t k = theta.size(); k < P.size(); ++k) theta.push_back(P[k].nominal);
    return theta;
  }
  // F(xdot, x, u, z, theta, w = 0).
  std::vector<double> residual(const std::vector<double>& xdot, const std::vector<double>& x,
                               const std::vector<double>& u, const std::vector<double>& z,
                               const std::vector<double>& theta_given) const {
    std::vector<double> r(m->layout().residuals.size());
    evaluate(xdot, x, u, z, theta_given, [&](const DaeArguments<double>& a) { m->residual(a, r); });
    return r;
  }
  // h(x, u, z, theta) of Eq. 36, w = 0.
  std::vector<double> path_constraints(const std::vector<double>& xdot, const std::vector<double>& x,
                                       const std::vector<double>& u, const std::vector<double>& z,
                                       const std::vector<double>& theta_given) const {
    std::vector<double> h(m->layout().path_constraints.size());
    evaluate(xdot, x, u, z, theta_given, [&](const DaeArguments<double>& a) { m->path_constraints(a, h); });
    return h;
  }
  // The model's outputs (tether force, airspeed, ...), w = 0.
  std::vector<double> outputs(const std::vector<double>& xdot, const std::vector<double>& x,
                              const std::vector<double>& u, const std::vector<double>& z,
                              const std::vector<double>& theta_given) const {
    std::vector<double> o(m->layout().outputs.size());
    evaluate(xdot, x, u, z, theta_given, [&](const DaeArguments<double>& a) { m->outputs(a, o); });
    return o;
  }

 private:
  template <class F>
  void evaluate(const std::vector<double>& xdot, const std::vector<double>& x, const std::vector<double>& u,
                const std::vector<double>& z, const std::vector<double>& theta_given, F&& f) const {
    const std::vector<Vec3<double>> w(m->layout().wings.size());
    const std::vector<double> theta = with_settings(theta_given);
    DaeArguments<double> a;
    a.xdot = xdot, a.x = x, a.u = u, a.z = z, a.theta = theta, a.induced = w;
    f(a);
  }
};

}  // namespace kitewake::testing
