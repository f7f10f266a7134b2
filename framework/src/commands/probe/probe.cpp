#include "kitewake/commands/probe.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "kitewake/params/bound_spec.hpp"
#include "../scenario_components.hpp"
#include "kitewake/sim/periodic_wake.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

// Each setting of `probe:` declared once, with the field it fills.
struct ProbeSettings {
  std::string elements, trajectory;  // mode (a) or mode (b)
  double span = 0;
  double separation_factor = std::numbers::pi / 4;
  double aspect_ratio = 10, span_efficiency = 1, period = 0;
  std::vector<double> wind{0, 0, 0}, tether_anchor{0, 0, 0};
  double time = 0, near_wake_cutoff = 0, history = 0, tolerance = 1e-6;
  std::string observer = "other", apparent_wind = "kinematic";
  int convection_samples = 64;
};

// The keys of mode (b), meaningless with explicit elements.
const std::vector<std::string> kTrajectoryKeys{"aspect_ratio",     "span_efficiency", "period",    "wind",
                                                "tether_anchor",    "time",            "near_wake_cutoff",
                                                "history",          "tolerance",       "observer",
                                                "apparent_wind",    "convection_samples"};

const BoundSpec<ProbeSettings>& binding() {
  static const BoundSpec<ProbeSettings> b = [] {
    using S = ProbeSettings;
    BoundSpec<S> b("Settings of `kitewake probe`: the wake to probe, from explicit elements or from a "
                   "prescribed periodic trajectory.");
    b.string("elements", &S::elements,
             "Mode (a): CSV of wake elements, header kind,x,y,z,gamma,nx,ny,nz,cx,cy,cz,ds (relative to "
             "this file).")
        .relative_to_file();
    b.string("trajectory", &S::trajectory,
             "Mode (b): CSV of one period of the wing's trajectory, header t,x,y,z,CL,psi (psi in rad; "
             "relative to this file).")
        .relative_to_file();
    b.required_real("span", &S::span, "m", "Wing span b.", 44.72).above(0);
    b.real("separation_factor", &S::separation_factor, "1",
           "Mode (a): trailing-filament separation over span (mode (b) takes it from the wake plugin).")
        .above(0)
        .at_most(1);
    b.real("aspect_ratio", &S::aspect_ratio, "1", "Mode (b): wing aspect ratio AR.").above(0);
    b.real("span_efficiency", &S::span_efficiency, "1", "Mode (b): span efficiency e of Eq. 29-30.").above(0).at_most(1);
    b.real("period", &S::period, "s", "Mode (b): the trajectory's period (required).").at_least(0);
    b.real_vector("wind", &S::wind, "m/s", "Mode (b): uniform free-stream wind u_inf (required).").of_size(3);
    b.real_vector("tether_anchor", &S::tether_anchor, "m", "Mode (b): the point e_r points away from (Eq. 13).")
        .of_size(3);
    b.real("time", &S::time, "s", "Mode (b): the evaluation instant t.");
    b.real("near_wake_cutoff", &S::near_wake_cutoff, "s", "Mode (b): lower end of the wake-age range of Eq. 19.")
        .at_least(0);
    b.real("history", &S::history, "s", "Mode (b): upper end of the wake-age range (required), e.g. 6.5 periods.")
        .at_least(0);
    b.real("tolerance", &S::tolerance, "m/s", "Mode (b): absolute tolerance of the adaptive quadrature per integral.")
        .above(0);
    b.enumeration("observer", &S::observer, {"other", "own"},
                  "Mode (b): whose wake the field points see it as: `other` (no near-wake rule) or the "
                  "shedding wing's `own` (the model's near-wake and own-wake rules, e.g. T and T_A).");
    b.enumeration("apparent_wind", &S::apparent_wind, {"kinematic", "with_induction"},
                  "Mode (b): apparent wind for shedding: u_inf - dq/dt, or with the induced velocity at the "
                  "wing added by fixed-point iteration.");
    b.integer("convection_samples", &S::convection_samples,
              "Mode (b): samples per period of the wing's induced velocity, for the far-wake convection "
              "law and the induced apparent wind.")
        .at_least(8);
    // The mode is chosen by which file is given; each mode's keys apply to it alone.
    b.rule({"elements", "trajectory"}, [](const S& s) -> std::optional<std::string> {
      if (s.elements.empty() == s.trajectory.empty())
        return "give exactly one of 'elements' (explicit elements) and 'trajectory' (a prescribed periodic trajectory)";
      return std::nullopt;
    });
    for (const char* key : {"period", "wind", "history"})
      b.rule({key}, [key = std::string(key)](const S& s, const Parameters& p) -> std::optional<std::string> {
        if (s.trajectory.empty()) return std::nullopt;
        if (!p.given(key)) return "required with a trajectory";
        if (key == "period" && !(s.period > 0)) return "must be positive";
        return std::nullopt;
      });
    for (const auto& key : kTrajectoryKeys)
      b.rule({key}, [key](const S& s, const Parameters& p) -> std::optional<std::string> {
        if (!s.elements.empty() && p.given(key)) return "applies only with a trajectory (mode (b)), not with elements";
        return std::nullopt;
      });
    b.rule({"separation_factor"}, [](const S& s, const Parameters& p) -> std::optional<std::string> {
      if (!s.trajectory.empty() && p.given("separation_factor"))
        return "applies only with elements (mode (a)); with a trajectory the wake plugin sets it";
      return std::nullopt;
    });
    return b;
  }();
  return b;
}

}  // namespace

ParameterSpec probe_spec() { return binding().spec(); }

void probe_scenario_rules(ParameterSpec& scenario) {
  add_wake_rules(scenario, "probe", [](const Parameters& root) -> std::optional<WakeNeeds> {
    const auto& section = root.get_component("probe");
    if (!section.parameters || binding().read(*section.parameters).trajectory.empty()) return std::nullopt;
    return WakeNeeds{{WakeFace::element}, "probe with a trajectory", false};  // convection: the rule below
  });
  for (const char* slot : {"wake", "convection"})
    scenario.rule({"probe"}, [slot = std::string(slot)](const Parameters& root) -> std::optional<std::string> {
      const auto& section = root.get_component("probe");
      if (!section.parameters || binding().read(*section.parameters).trajectory.empty()) return std::nullopt;
      if (!root.get_component(slot).type.empty()) return std::nullopt;
      return slot + ": required with a trajectory" +
             (slot == "wake" ? " (e.g. {type: vortex_loop})" : " (free, far or near)");
    });
}

namespace {

Vec3<double> vec(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

std::vector<Vec3<double>> from_elements(const ProbeSettings& p, const std::vector<Vec3<double>>& pts) {
  const fs::path file = p.elements;
  const CsvTable t = CsvTable::read(file, {"kind", "x", "y", "z", "gamma", "nx", "ny", "nz", "cx", "cy", "cz", "ds"},
                                    {"kind"});
  const double width = p.separation_factor * p.span;
  struct Item {
    bool loop;
    WakeElement<double> e;
    double ds;
  };
  std::vector<Item> items;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const std::string& kind = t.text(i, "kind");
    if (kind != "loop" && kind != "dipole")
      throw InputError(fmt::format("{}: kind '{}' is neither loop nor dipole", t.where(i), kind));
    WakeElement<double> e;
    e.position = {t.number(i, "x"), t.number(i, "y"), t.number(i, "z")};
    e.circulation = t.number(i, "gamma");
    e.normal = {t.number(i, "nx"), t.number(i, "ny"), t.number(i, "nz")};
    e.chord = {t.number(i, "cx"), t.number(i, "cy"), t.number(i, "cz")};
    e.width = width;
    // Unit, orthogonal frames are required (not silently normalized): a
    // frame off by more than 1e-6 is a data error worth knowing about.
    if (std::abs(norm(e.normal) - 1) > 1e-6 || std::abs(norm(e.chord) - 1) > 1e-6)
      throw InputError(fmt::format("{}: (nx,ny,nz) and (cx,cy,cz) must be unit vectors (norms {:.9g}, {:.9g})",
                                   t.where(i), norm(e.normal), norm(e.chord)));
    if (std::abs(dot(e.normal, e.chord)) > 1e-6)
      throw InputError(fmt::format("{}: e_n and e_c must be orthogonal (e_n . e_c = {:.3g})", t.where(i),
                                   dot(e.normal, e.chord)));
    if (!(t.number(i, "ds") >= 0)) throw InputError(fmt::format("{}: ds must not be negative", t.where(i)));
    items.push_back({kind == "loop", e, t.number(i, "ds")});
  }
  std::vector<Vec3<double>> out;
  for (const auto& q : pts) {
    Vec3<double> u{};
    for (const auto& it : items)
      u += (it.loop ? kernels::loop_element_velocity(q, it.e) : kernels::dipole_element_velocity(q, it.e)) * it.ds;
    out.push_back(u);
  }
  return out;
}

std::vector<Vec3<double>> from_trajectory(const Scenario& sc, const ProbeSettings& p, const std::vector<Vec3<double>>& pts,
                                          Stage stage) {
  // Its keys and components are required by the spec (probe_spec's rules, probe_scenario_rules).

  auto wake = create_element_wake(sc, "probe");
  auto conv = sc.registry->create_as<ConvectionLaw>(sc.root.get_component("convection"), ComponentKind::convection,
                                                    "convection law");
  PeriodicWakeSettings s;
  s.wind = vec(p.wind);
  s.near_wake_cutoff = p.near_wake_cutoff;
  s.other_wake_start = s.near_wake_cutoff;  // the probe's tau range applies to the whole wake
  s.history = p.history;
  s.induction_in_apparent_wind = p.apparent_wind == "with_induction";
  s.quadrature.abs_tol = p.tolerance;
  s.quadrature.rel_tol = 1e-10;
  s.convection_samples = p.convection_samples;
  s.fixed_point_tolerance = 10 * p.tolerance;
  PeriodicWing wing{PrescribedTrajectory::from_csv(p.trajectory, p.period),
                    WingInfo{"wing", p.span, p.aspect_ratio, p.span_efficiency}};
  wing.trajectory.set_anchor(vec(p.tether_anchor));
  if (stage == Stage::check) return {};
  const PeriodicWake w({wing}, wake, conv, s);
  const int observer = p.observer == "own" ? 0 : -1;
  std::vector<Vec3<double>> out;
  for (const auto& q : pts) out.push_back(w.induced_velocity(q, p.time, observer));
  return out;
}

}  // namespace

std::vector<Vec3<double>> probe_velocities(const Scenario& sc, const std::vector<Vec3<double>>& points, Stage stage) {
  const auto& section = sc.root.get_component("probe");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'probe:' section");
  const ProbeSettings p = binding().read(*section.parameters);
  const bool elements = !p.elements.empty();  // exactly one mode: probe_spec's rule
  auto out = elements ? from_elements(p, stage == Stage::check ? std::vector<Vec3<double>>{} : points)
                      : from_trajectory(sc, p, points, stage);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
      throw RunError(fmt::format("the induced velocity at point {} ({}, {}, {}) is not finite", i + 1,
                                 points[i].x, points[i].y, points[i].z));
  return out;
}

void run_probe(const Scenario& sc, const fs::path& points_file, const fs::path& out) {
  const CsvTable t = CsvTable::read(points_file, {"x", "y", "z"});
  std::vector<Vec3<double>> pts;
  for (std::size_t i = 0; i < t.rows(); ++i) pts.push_back({t.number(i, "x"), t.number(i, "y"), t.number(i, "z")});
  const auto u = probe_velocities(sc, pts);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < pts.size(); ++i) rows.push_back({pts[i].x, pts[i].y, pts[i].z, u[i].x, u[i].y, u[i].z});
  write_csv(out, {"x", "y", "z", "ux", "uy", "uz"}, rows);
}

}  // namespace kitewake
