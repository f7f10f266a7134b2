#include "replay.hpp"

#include <fmt/format.h>

#include <cmath>

#include "kitewake/config/scenario_schema.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/plugin/registry.hpp"
#include "../../config/scenario_yaml.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {
constexpr int kReplayLoops = 5;
constexpr int kWakeStepsPerLoop = 200;

// `key: scalar` becomes `key: {type: scalar}` so parameters can be added.
YAML::Node component_map(YAML::Node n) {
  if (n.IsMap()) return n;
  YAML::Node m(YAML::NodeType::Map);
  m["type"] = n.Scalar();
  return m;
}
}  // namespace

bool write_replay(const fs::path& out, const Scenario& sc, const PeriodicOcp& ocp, const OcpTrajectory& t,
                  bool with_wake) {
  const DaeLayout& L = ocp.model().layout();
  const bool rr = ocp.settings().role_reversal;
  if (rr && L.control_symmetry.size() != L.controls.size()) return false;
  const int N = ocp.settings().intervals, halves = rr ? 2 : 1;
  const double T = t.period, loop = halves * T;

  std::vector<std::string> cols{"t"};
  for (const auto& c : L.controls) cols.push_back(c.name);
  std::vector<std::vector<double>> rows;
  for (int h = 0; h < halves; ++h)
    for (int k = 0; k < N; ++k) {
      std::vector<double> r{h * T + k * T / N};
      const auto& u = t.interval_controls[static_cast<std::size_t>(k)];
      for (std::size_t c = 0; c < u.size(); ++c) r.push_back(h == 1 ? u[L.control_symmetry[c]] : u[c]);
      rows.push_back(std::move(r));
    }
  write_csv(out / "controls.csv", cols, rows);

  const YAML::Node src = scenario_node(sc, scenario_spec());
  YAML::Node root(YAML::NodeType::Map);
  if (src["plugin_path"]) root["plugin_path"] = src["plugin_path"];
  root["dynamics"] = src["dynamics"];
  YAML::Node sim(YAML::NodeType::Map);
  sim["mode"] = "time_marching";
  sim["duration"] = kReplayLoops * loop;
  sim["output_interval"] = loop / 100;
  sim["controls"] = "controls.csv";
  sim["controls_interpolation"] = "hold";
  sim["controls_period"] = loop;
  sim["rtol"] = 1e-8;
  sim["atol"] = 1e-8;
  YAML::Node init(YAML::NodeType::Map);
  for (std::size_t k = 0; k < L.states.size(); ++k) init[L.states[k].name] = t.x0[k];
  for (std::size_t k = 0; k < L.parameters.size(); ++k)  // a setting comes from the dynamics' own key
    if (L.parameters[k].setting.empty()) init[L.parameters[k].name] = t.theta[k];
  sim["initial_state"] = init;
  if (with_wake && sc.has("wake") && sc.has("convection")) {
    // The OCP reads element ages in periods (AgeUnit::periods), simulate in
    // seconds: every age parameter of the wake (ParameterSpec::age) is
    // converted.
    const ComponentConfig& wc = sc.root.get_component("wake");
    YAML::Node wake = component_map(src["wake"]);
    double near_wake = 0;
    if (const PluginRecord* rec = sc.registry->find(wc.type))
      for (const auto& d : rec->descriptor.spec.entries()) {
        if (!d.element_age || !wc.parameters || !wc.parameters->contains(d.name)) continue;
        const double v = wc.parameters->get_real(d.name);
        if (!std::isfinite(v)) continue;
        wake[d.name] = v * T;
        if (d.name == "near_wake_time") near_wake = v * T;
      }
    root["wake"] = wake;
    root["convection"] = src["convection"];
    sim["wake_step"] = loop / kWakeStepsPerLoop;
    sim["near_wake_cutoff"] = near_wake > 0 ? near_wake : loop / kWakeStepsPerLoop;
  }
  root["simulate"] = sim;
  YAML::Emitter e;
  e.SetDoublePrecision(16);
  e << root;
  write_file_atomically(out / "replay.yaml",
                        fmt::format("# Open-loop replay of this optimum over {} loops of {:.6g} s: the dynamics "
                                    "integrated in time\n# with the optimal controls (controls.csv, held per "
                                    "interval) from the optimal state at t = 0{}.\n# Written by kitewake optimize; "
                                    "run: kitewake simulate replay.yaml --out replay\n{}\n",
                                    kReplayLoops, loop,
                                    root["wake"] ? ", with the wake it sheds from a vortex-free start"
                                    : with_wake && sc.root.get_component("wake").interface_name == to_string(WakeFace::steady)
                                        ? ", without the steady wake\n# of the optimization (time marching needs an "
                                          "element wake: it sheds one)"
                                        : "",
                                    e.c_str()));
  return true;
}

}  // namespace kitewake
