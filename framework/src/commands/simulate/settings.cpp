#include "settings.hpp"

#include "kitewake/commands/simulate.hpp"
#include "../scenario_components.hpp"

namespace kitewake {

const BoundSpec<SimulateSettings>& simulate_binding() {
  static const BoundSpec<SimulateSettings> b = [] {
    using S = SimulateSettings;
    BoundSpec<S> b("Settings of `kitewake simulate`: wings on a prescribed periodic orbit and their wake.");
    const std::vector<std::string> orbit{"periodic_orbit", "field_map", "wake_buildup"}, marching{"time_marching"};
    b.enumeration("mode", &S::mode, {"periodic_orbit", "field_map", "wake_buildup", "time_marching"},
                  "periodic_orbit: induced velocities and loads over one period of the periodic wake; field_map: "
                  "induction factors on a plane at one instant; wake_buildup: the wake marched from a vortex-free "
                  "start over `periods` periods, beside the periodic wake (paper B Fig. 6); time_marching: the "
                  "scenario's dynamics integrated in time (Radau IIA) with controls from a time series, coupled with "
                  "the wake it sheds when wake and convection are given.");
    b.real("duration", &S::duration, "s", "Simulated time.").at_least(0).required_when("mode", marching).only_when("mode", marching);
    b.real("output_interval", &S::output_interval, "s", "Interval of the rows of timeseries.csv.").above(0).only_when("mode", marching);
    b.string("controls", &S::controls, "CSV with t and the model's control names (default: all zero).")
        .relative_to_file()
        .only_when("mode", marching);
    b.enumeration("controls_interpolation", &S::controls_interpolation, {"linear", "hold"},
                  "Between the samples of `controls`, linear, or hold (each sample's value until the next, as the "
                  "optimizer's piecewise-constant controls in controls.csv).")
        .only_when("mode", marching);
    b.real("controls_period", &S::controls_period, "s",
           "Repeat the controls table with this period (0: hold its last row after its end).")
        .at_least(0)
        .only_when("mode", marching);
    b.options("initial_state", &S::initial_state,
              "Initial values of states and parameters by name (others: the model's nominal values), e.g. "
              "{q.x: 300, l: 400}.")
        .only_when("mode", marching);
    b.real("rtol", &S::rtol, "1", "Relative tolerance of the integrator.").above(0).only_when("mode", marching);
    b.real("atol", &S::atol, "1", "Absolute tolerance of the integrator.").above(0).only_when("mode", marching);
    b.real("max_step", &S::max_step, "s", "Largest integrator step.").above(0).only_when("mode", marching);
    b.real("wake_step", &S::wake_step, "s",
           "With a wake: each wing sheds one element per wake step (from its state at the step's midpoint); the "
           "induced velocity at the wings is updated every half step.")
        .above(0)
        .only_when("mode", marching);
    b.boolean("induction_in_shedding", &S::induction_in_shedding,
              "Shed with the apparent wind including the induced velocity (default: the kinematic one, as the "
              "periodic wake and the optimizer).")
        .only_when("mode", marching);
    b.integer("steps_per_period", &S::steps_per_period, "Time steps per period (one element shed per wing and step).")
        .at_least(8)
        .only_when("mode", {"wake_buildup"});
    b.integer("vtk_snapshots", &S::vtk_snapshots,
              "Snapshots of the marched wake, evenly spread over the run, written as a VTK series "
              "(wake_series/wake_NNNN.vtk and wake.pvd, which ParaView plays); 0: none.")
        .at_least(0)
        .only_when("mode", {"wake_buildup", "time_marching"});
    b.string("trajectory", &S::trajectory,
             "CSV of one period of the orbit (header: see `kitewake simulate --help`), relative to this file.")
        .relative_to_file()
        .required_when("mode", orbit)
        .only_when("mode", orbit);
    b.integer("wings", &S::wings, "Number of wings in the trajectory file (1 or 2).").at_least(1).at_most(2).only_when("mode", orbit);
    b.enumeration("anchor", &S::anchor, {"fixed", "moving"},
                  "The point e_r points away from (Eq. 13): `tether_anchor` (fixed) or the columns xa,ya,za (moving).")
        .only_when("mode", orbit);
    b.real_vector("tether_anchor", &S::tether_anchor, "m", "Fixed tether anchor (anchor: fixed).").of_size(3).only_when("mode", orbit);
    b.real("period", &S::period, "s", "The orbit's period.").at_least(0).required_when("mode", orbit).only_when("mode", orbit);
    b.real_vector("wind", &S::wind, "m/s", "Uniform free-stream wind u_inf.")
        .of_size(3)
        .required_when("mode", orbit)
        .only_when("mode", orbit);
    b.real("wing_area", &S::wing_area, "m^2", "Wing area S (loads).").above(0).only_when("mode", orbit);
    b.real("aspect_ratio", &S::aspect_ratio, "1", "Wing aspect ratio AR; the span is sqrt(S AR).").above(0).only_when("mode", orbit);
    b.real("span_efficiency", &S::span_efficiency, "1", "Span efficiency e (Eq. 29-30).").above(0).at_most(1).only_when("mode", orbit);
    b.real("cd0", &S::cd0, "1", "Parasitic drag coefficient C_D0 (loads).").at_least(0).only_when("mode", {"periodic_orbit"});
    b.real("air_density", &S::air_density, "kg/m^3", "Air density rho.").above(0).only_when("mode", {"periodic_orbit"});
    b.real("near_wake_cutoff", &S::near_wake_cutoff, "s",
           "T of Eq. 19: each wing ignores its own wake younger than this (> 0; with time_marching, when the wake is "
           "coupled).")
        .at_least(0)
        .required_when("mode", orbit);
    b.real("periods", &S::periods, "1", "Wake history in periods (paper B Sect. 4.2 uses 6.5).").above(0).only_when("mode", orbit);
    b.real("pitot_length", &S::pitot_length, "1",
           "Pitot probe length l_p in spans, ahead of the wing along the chord (Eq. 34).")
        .at_least(0)
        .only_when("mode", {"periodic_orbit"});
    b.integer("samples", &S::samples, "Output instants per period (periodic_orbit, wake_buildup).")
        .at_least(4)
        .only_when("mode", {"periodic_orbit", "wake_buildup"});
    b.real("time", &S::time, "s", "Instant of the wake geometry (wake.vtk) and of the field map.")
        .only_when("mode", {"periodic_orbit", "field_map"});
    b.real("tolerance", &S::tolerance, "m/s", "Absolute tolerance of the wake quadrature.").above(0).only_when("mode", orbit);
    b.real_vector("plane_origin", &S::plane_origin, "m", "A corner of the plane.").of_size(3).only_when("mode", {"field_map"});
    b.real_vector("plane_u", &S::plane_u, "m", "The plane's first edge (direction and length).").of_size(3).only_when("mode", {"field_map"});
    b.real_vector("plane_v", &S::plane_v, "m", "The plane's second edge.").of_size(3).only_when("mode", {"field_map"});
    b.integer("resolution_u", &S::resolution_u, "Grid points along plane_u.").at_least(2).only_when("mode", {"field_map"});
    b.integer("resolution_v", &S::resolution_v, "Grid points along plane_v.").at_least(2).only_when("mode", {"field_map"});
    // The orbit's modes need a positive period and cut-off (the own wake at
    // the wing is singular at tau = 0); a missing one is reported by
    // required_when alone.
    b.rule({"period"}, [](const S& s, const Parameters& p) -> std::optional<std::string> {
      if (s.orbit_mode() && p.given("period") && !(s.period > 0)) return "must be positive";
      return std::nullopt;
    });
    b.rule({"near_wake_cutoff"}, [](const S& s, const Parameters& p) -> std::optional<std::string> {
      if (s.orbit_mode() && p.given("near_wake_cutoff") && !(s.near_wake_cutoff > 0))
        return "must be positive (the own wake at the wing is singular at tau = 0)";
      return std::nullopt;
    });
    return b;
  }();
  return b;
}

ParameterSpec simulate_spec() { return simulate_binding().spec(); }

// The components a mode needs: the orbit's modes a wake;
// time_marching the dynamics, and a wake with its convection law or neither
// (then with a near-wake cut-off, as the orbit's modes).
void simulate_scenario_rules(ParameterSpec& scenario) {
  using Why = std::optional<std::string>;
  auto settings = [](const Parameters& root) -> std::optional<SimulateSettings> {
    const auto& section = root.get_component("simulate");
    if (!section.parameters) return std::nullopt;
    return simulate_binding().read(*section.parameters);
  };
  auto has = [](const Parameters& root, const char* slot) { return !root.get_component(slot).type.empty(); };
  // (An element wake's convection law: scenario_components.cpp, once the
  // wake's face is known.)
  scenario.rule({"simulate"}, [=](const Parameters& root) -> Why {
    const auto s = settings(root);
    if (!s || !s->orbit_mode() || has(root, "wake")) return std::nullopt;
    return "wake: required in mode " + s->mode + " (e.g. {type: hybrid})";
  });
  // The wake's face: periodic_orbit takes either, the other modes elements.
  add_wake_rules(scenario, "simulate", [=](const Parameters& root) -> std::optional<WakeNeeds> {
    const auto s = settings(root);
    if (!s) return std::nullopt;
    if (s->mode == "periodic_orbit") return WakeNeeds{{WakeFace::element, WakeFace::steady}, "simulate mode periodic_orbit"};
    if (s->orbit_mode()) return WakeNeeds{{WakeFace::element}, "simulate mode " + s->mode};
    return WakeNeeds{{WakeFace::element}, "simulate mode time_marching (it sheds the wake element by element)", false};
  });
  scenario.rule({"simulate"}, [=](const Parameters& root) -> Why {
    const auto s = settings(root);
    if (!s || s->orbit_mode()) return std::nullopt;
    if (!has(root, "dynamics")) return "dynamics: required in mode time_marching (e.g. {type: single_kite})";
    if (root.get_component("wake").interface_name == to_string(WakeFace::steady)) return std::nullopt;  // above
    if (has(root, "wake") != has(root, "convection"))
      return "time_marching with a wake needs both `wake:` and `convection:` (or neither, for the DAE alone)";
    if (has(root, "wake") && !(s->near_wake_cutoff > 0))
      return "near_wake_cutoff: must be positive when the wake is coupled (the own wake at the wing is singular at "
             "tau = 0)";
    return std::nullopt;
  });
}

}  // namespace kitewake
