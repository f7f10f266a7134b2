#include "replay.hpp"

#include "momentum_balance.hpp"

#include <fmt/format.h>

#include <cmath>

#include "kitewake/config/scenario_schema.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/plugin/registry.hpp"
#include "../../config/scenario_yaml.hpp"
#include "outputs.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {
constexpr int kReplayLoops = 5;
constexpr int kWakeStepsPerLoop = 200;
constexpr double kBuildupLoops = 3;

// `key: scalar` becomes `key: {type: scalar}` so parameters can be added.
YAML::Node component_map(YAML::Node n) {
  if (n.IsMap()) return n;
  YAML::Node m(YAML::NodeType::Map);
  m["type"] = n.Scalar();
  return m;
}
}  // namespace

// wake_replay.yaml: `simulate wake_buildup` along orbit.csv with the wake
// and convection of replay.yaml (`root`). Its wind is uniform (the
// prescribed-orbit modes have no profile): the model's wind at the wing,
// averaged over the loop's nodes.
void write_wake_replay(const fs::path& out, const YAML::Node& root, const PeriodicOcp& ocp, const OcpTrajectory& t,
                       double near_wake) {
  const DaeLayout& L = ocp.model().layout();
  const int nw = static_cast<int>(L.wings.size());
  const double loop = (ocp.settings().role_reversal ? 2 : 1) * t.period;
  const Vec3<double> wind = loop_wind_at_wing(ocp, t);
  const WingInfo& wing = L.wings[0];
  YAML::Node r(YAML::NodeType::Map);
  if (root["plugin_path"]) r["plugin_path"] = root["plugin_path"];
  r["wake"] = root["wake"];
  r["convection"] = root["convection"];
  YAML::Node sim(YAML::NodeType::Map);
  sim["mode"] = "wake_buildup";
  sim["trajectory"] = "orbit.csv";
  sim["wings"] = nw;
  sim["anchor"] = L.anchor_position_index >= 0 ? "moving" : "fixed";
  sim["period"] = loop;
  YAML::Node wv(YAML::NodeType::Sequence);
  for (double c : {wind.x, wind.y, wind.z}) wv.push_back(c);
  sim["wind"] = wv;
  sim["wing_area"] = wing.span * wing.span / wing.aspect_ratio;
  sim["aspect_ratio"] = wing.aspect_ratio;
  sim["span_efficiency"] = wing.span_efficiency;
  sim["near_wake_cutoff"] = near_wake > 0 ? near_wake : loop / kWakeStepsPerLoop;
  sim["periods"] = kBuildupLoops;
  sim["steps_per_period"] = kWakeStepsPerLoop;
  sim["samples"] = 100;
  sim["vtk_snapshots"] = 60;
  r["simulate"] = sim;
  YAML::Emitter e;
  e.SetDoublePrecision(16);
  e << r;
  write_file_atomically(out / "wake_replay.yaml",
                        fmt::format("# The wake of this optimum marched from a vortex-free start along its loop "
                                    "(orbit.csv, prescribed)\n# over {:g} loops of {:.6g} s, beside the periodic "
                                    "wake; the wind uniform at the loop's average at the wing.\n# Written by "
                                    "kitewake optimize; run: kitewake simulate wake_replay.yaml --out wake_replay\n{}\n",
                                    kBuildupLoops, loop, e.c_str()));
}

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
  double near_wake = 0;
  if (with_wake && sc.has("wake") && sc.has("convection")) {
    // The OCP reads element ages in periods (AgeUnit::periods), simulate in
    // seconds: every age parameter of the wake (ParameterSpec::age) is
    // converted.
    const ComponentConfig& wc = sc.root.get_component("wake");
    YAML::Node wake = component_map(src["wake"]);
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
  if (root["wake"] && writes_orbit_csv(L)) write_wake_replay(out, root, ocp, t, near_wake);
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
