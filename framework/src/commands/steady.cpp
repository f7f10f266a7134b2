#include "kitewake/commands/steady.hpp"

#include <fmt/format.h>

#include <cmath>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"

namespace kitewake {

ParameterSpec steady_spec() {
  ParameterSpec s("Settings of `kitewake steady`: a wing on a steady circular orbit (paper T).");
  s.required_real("aspect_ratio", "1", "Wing aspect ratio AR.", 20).above(0);
  s.required_real("inverse_turning_ratio", "1", "kappa_0 = (b/2) / R_0 (paper T Eq. 22).", 0.15).above(0).below(1);
  s.required_real("parasitic_drag", "1", "C_D0: drag coefficient at zero lift (wing and tether).", 0.05).above(0);
  s.real_vector("lift_coefficients", {}, "1", "The C_L values to analyse (or use lift_coefficient_range).").above(0);
  s.real_vector("lift_coefficient_range", {}, "1", "[first, last, count]: count C_L values evenly spaced.");
  s.real_vector("reference", {}, "1",
                "Published reference points as a flat list [C_L1, G1, C_L2, G2, ...] (e.g. QBlade in paper T).");
  s.string("title", "", "Plot title (default: the case's AR, kappa_0 and C_D0).");
  return s;
}

namespace {

std::vector<double> lift_coefficients(const Scenario& sc, const Parameters& p) {
  const auto& list = p.get_real_vector("lift_coefficients");
  const auto& range = p.get_real_vector("lift_coefficient_range");
  if (list.empty() == range.empty())
    throw InputError(sc.file.string() + ": steady: give exactly one of 'lift_coefficients' and 'lift_coefficient_range'");
  if (!list.empty()) return list;
  if (range.size() != 3 || !(range[0] > 0) || !(range[1] > range[0]) || range[2] < 2 || range[2] != std::floor(range[2]))
    throw InputError(p.location("lift_coefficient_range").to_string() +
                     ": steady.lift_coefficient_range: expected [first > 0, last > first, count >= 2 (an integer)]");
  std::vector<double> out;
  const int n = static_cast<int>(range[2]);
  for (int i = 0; i < n; ++i) out.push_back(range[0] + (range[1] - range[0]) * i / (n - 1));
  return out;
}

// A steady wake model from a YAML fragment, through the registry like any
// other component (so the command uses the plugins users select).
std::shared_ptr<SteadyWakeModel> model(const Scenario& sc, const std::string& yaml) {
  ParameterSpec slot("steady model");
  slot.component("wake", ComponentKind::wake, "", "model");
  const Parameters p = load_yaml_text("wake: " + yaml, "(kitewake steady)", slot, *sc.registry);
  return sc.registry->create_as<SteadyWakeModel>(p.get_component("wake"), ComponentKind::wake, "steady wake");
}

}  // namespace

void run_steady(const Scenario& sc, const std::filesystem::path& out, Stage stage) {
  const auto& section = sc.root.get_component("steady");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'steady:' section");
  const Parameters& p = *section.parameters;
  const std::vector<double> cls = lift_coefficients(sc, p);
  const auto& ref = p.get_real_vector("reference");
  if (ref.size() % 2 != 0)
    throw InputError(p.location("reference").to_string() + ": steady.reference: expected pairs [C_L, G, ...]");

  const auto explicit_m = model(sc, "{type: trevisi_steady, closure: explicit}");
  const auto implicit_m = model(sc, "{type: trevisi_steady, closure: implicit}");
  const auto exact_m = model(sc, "{type: trevisi_steady, closure: implicit, far_wake: exact}");
  const auto gaunaa_m = model(sc, "gaunaa");
  if (stage == Stage::check) return;

  const double ar = p.get_real("aspect_ratio"), k0 = p.get_real("inverse_turning_ratio"), cd0 = p.get_real("parasitic_drag");
  auto op = [&](double cl) {
    SteadyOperatingPoint<double> o;
    o.lift_coefficient = cl;
    o.inverse_turning_ratio = k0;
    o.aspect_ratio = ar;
    o.parasitic_drag = cd0;
    return o;
  };
  auto straight = [&](double cl) { return 1.0 / (cd0 / cl + cl / (std::numbers::pi * ar)); };

  const std::vector<std::string> columns{"CL", "G_straight", "G_explicit", "G_implicit", "G_implicit_exact",
                                         "G_gaunaa", "lambda0_implicit", "a_z", "a_r"};
  std::vector<std::vector<double>> rows;
  try {
    for (double cl : cls) {
      const auto e = explicit_m->steady_induction(op(cl));
      const auto i = implicit_m->steady_induction(op(cl));
      const auto x = exact_m->steady_induction(op(cl));
      const auto g = gaunaa_m->steady_induction(op(cl));
      rows.push_back({cl, straight(cl), e.glide_ratio, i.glide_ratio, x.glide_ratio, g.glide_ratio,
                      i.torsional_parameter, i.axial_induction, i.radial_induction});
    }
  } catch (const RunError& e) {
    if (!rows.empty()) write_csv(out / "steady.csv", columns, rows);  // keep what was computed
    throw RunError(fmt::format("steady: C_L = {}: {}", cls[rows.size()], e.what()));
  }
  write_csv(out / "steady.csv", columns, rows);

  PlotFigure fig;
  fig.title = p.get_string("title").empty()
                  ? fmt::format("Glide ratio, AR = {}, kappa_0 = {}, C_D0 = {}", ar, k0, cd0)
                  : p.get_string("title");
  fig.xlabel = "lift coefficient C_L";
  fig.ylabel = "glide ratio G";
  auto column = [&](std::size_t c) {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  };
  fig.series = {{"straight wake G0 || Gn", column(0), column(1), "dotted"},
                {"explicit closure (Eq. 49)", column(0), column(2), "dashed"},
                {"implicit closure (Eq. 50-52)", column(0), column(3), "line"},
                {"implicit, exact sums (Eq. 36-37, A5-A6)", column(0), column(4), "line"},
                {"Gaunaa et al. far wake (Eq. 53)", column(0), column(5), "dashed"}};
  if (!ref.empty()) {
    PlotSeries r{"reference (published)", {}, {}, "markers"};
    std::vector<std::vector<double>> ref_rows;
    for (std::size_t j = 0; j + 1 < ref.size(); j += 2) {
      r.x.push_back(ref[j]);
      r.y.push_back(ref[j + 1]);
      const double cl = ref[j];
      ref_rows.push_back({cl, ref[j + 1], straight(cl), explicit_m->steady_induction(op(cl)).glide_ratio,
                          implicit_m->steady_induction(op(cl)).glide_ratio, exact_m->steady_induction(op(cl)).glide_ratio,
                          gaunaa_m->steady_induction(op(cl)).glide_ratio});
    }
    write_csv(out / "reference.csv", {"CL", "G_reference", "G_straight", "G_explicit", "G_implicit", "G_implicit_exact", "G_gaunaa"},
              ref_rows);
    fig.series.push_back(r);
  }
  write_plot_png(out / "glide_ratio.png", fig);
}

}  // namespace kitewake
