#include "kitewake/commands/steady.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "kitewake/params/bound_spec.hpp"
#include "../scenario_components.hpp"

namespace kitewake {

namespace {

// Each setting of `steady:` declared once, with the field it fills.
struct SteadySettings {
  double aspect_ratio = 0, inverse_turning_ratio = 0, parasitic_drag = 0;
  std::vector<double> lift_coefficients, lift_coefficient_range, reference;
  std::string title;

  std::vector<double> lift_coefficient_list() const {
    if (!lift_coefficients.empty()) return lift_coefficients;
    const auto& r = lift_coefficient_range;
    std::vector<double> out;
    const int n = static_cast<int>(r[2]);
    for (int i = 0; i < n; ++i) out.push_back(r[0] + (r[1] - r[0]) * i / (n - 1));
    return out;
  }
};

const BoundSpec<SteadySettings>& binding() {
  static const BoundSpec<SteadySettings> b = [] {
    using S = SteadySettings;
    using Why = std::optional<std::string>;
    BoundSpec<S> b("Settings of `kitewake steady`: a wing on a steady circular orbit (paper T).");
    b.required_real("aspect_ratio", &S::aspect_ratio, "1", "Wing aspect ratio AR.", 20).above(0);
    b.required_real("inverse_turning_ratio", &S::inverse_turning_ratio, "1", "kappa_0 = (b/2) / R_0 (paper T Eq. 22).",
                    0.15)
        .above(0)
        .below(1);
    b.required_real("parasitic_drag", &S::parasitic_drag, "1", "C_D0: drag coefficient at zero lift (wing and tether).",
                    0.05)
        .above(0);
    b.real_vector("lift_coefficients", &S::lift_coefficients, "1",
                  "The C_L values to analyse (or use lift_coefficient_range).")
        .above(0);
    b.real_vector("lift_coefficient_range", &S::lift_coefficient_range, "1",
                  "[first, last, count]: count C_L values evenly spaced.");
    b.real_vector("reference", &S::reference, "1",
                  "Published reference points as a flat list [C_L1, G1, C_L2, G2, ...] (e.g. QBlade in paper T).");
    b.string("title", &S::title, "Plot title (default: the case's AR, kappa_0 and C_D0).");
    b.rule({"lift_coefficients", "lift_coefficient_range"}, [](const S& s) -> Why {
      if (s.lift_coefficients.empty() == s.lift_coefficient_range.empty())
        return "give exactly one of 'lift_coefficients' and 'lift_coefficient_range'";
      return std::nullopt;
    });
    b.rule({"lift_coefficient_range"}, [](const S& s) -> Why {
      const auto& r = s.lift_coefficient_range;
      if (r.empty() || (r.size() == 3 && r[0] > 0 && r[1] > r[0] && r[2] >= 2 && r[2] == std::floor(r[2])))
        return std::nullopt;
      return "expected [first > 0, last > first, count >= 2 (an integer)]";
    });
    b.rule({"reference"}, [](const S& s) -> Why {
      if (s.reference.size() % 2 != 0) return "expected pairs [C_L, G, ...]";
      return std::nullopt;
    });
    return b;
  }();
  return b;
}

// One of paper T's comparison models from its `wake:` text, through the
// registry like any other component.
std::shared_ptr<SteadyWakeModel> model(const Scenario& sc, const std::string& yaml) {
  ParameterSpec slot("steady model");
  slot.component("wake", ComponentKind::wake, "", "model");
  const Parameters p = load_yaml_text("wake: " + yaml, "(kitewake steady)", slot, *sc.registry);
  return sc.registry->create_as<SteadyWakeModel>(p.get_component("wake"), ComponentKind::wake, "steady wake");
}

}  // namespace

ParameterSpec steady_spec() { return binding().spec(); }

void steady_scenario_rules(ParameterSpec& scenario) {
  add_wake_rules(scenario, "steady", [](const Parameters& root) -> std::optional<WakeNeeds> {
    if (!root.get_component("steady").parameters || root.get_component("wake").type.empty()) return std::nullopt;
    return WakeNeeds{{WakeFace::steady}, "steady", false};
  });
}

namespace {
// The glide ratio of the straight wake (paper T: G0 || Gn), the models' lower bound.
double straight_glide_ratio(double cl, double cd0, double ar) { return 1.0 / (cd0 / cl + cl / (std::numbers::pi * ar)); }

SteadyOperatingPoint<double> operating_point(double cl, const SteadySettings& p) {
  SteadyOperatingPoint<double> o;
  o.lift_coefficient = cl;
  o.inverse_turning_ratio = p.inverse_turning_ratio;
  o.aspect_ratio = p.aspect_ratio;
  o.parasitic_drag = p.parasitic_drag;
  return o;
}

// steady.csv: one row per C_L from `row`, written (and handed to `table`)
// also when a C_L fails, with the rows computed before it.
std::vector<std::vector<double>> steady_table(const std::vector<double>& cls, const std::vector<std::string>& columns,
                                              const std::function<std::vector<double>(double)>& row,
                                              const std::filesystem::path& out, NumberTable* table) {
  std::vector<std::vector<double>> rows;
  try {
    for (double cl : cls) rows.push_back(row(cl));
  } catch (const RunError& e) {
    if (!rows.empty()) write_csv(out / "steady.csv", columns, rows);  // keep what was computed
    if (table) *table = {columns, rows};
    throw RunError(fmt::format("steady: C_L = {}: {}", cls[rows.size()], e.what()));
  }
  write_csv(out / "steady.csv", columns, rows);
  if (table) *table = {columns, rows};
  return rows;
}

// The scenario's own steady wake model over the C_L list.
void run_selected_model(const Scenario& sc, const SteadySettings& p, const std::filesystem::path& out, Stage stage,
                        NumberTable* table) {
  const auto wake = std::dynamic_pointer_cast<const SteadyWakeModel>(create_wake(sc, {WakeFace::steady}, "steady"));
  if (stage == Stage::check) return;
  const std::vector<double> cls = p.lift_coefficient_list();
  const double ar = p.aspect_ratio, cd0 = p.parasitic_drag;
  const std::vector<std::string> columns{"CL", "G_straight", "G", "lambda0", "a_z", "a_r"};
  const auto rows = steady_table(cls, columns, [&](double cl) -> std::vector<double> {
    const auto r = wake->steady_induction(operating_point(cl, p));
    return {cl, straight_glide_ratio(cl, cd0, ar), r.glide_ratio, r.torsional_parameter, r.axial_induction,
            r.radial_induction};
  }, out, table);
  const std::string type = sc.root.get_component("wake").type;
  PlotFigure fig;
  fig.title = p.title.empty() ? fmt::format("Glide ratio, {}, AR = {}, kappa_0 = {}, C_D0 = {}", type, ar,
                                            p.inverse_turning_ratio, cd0)
                              : p.title;
  fig.xlabel = "lift coefficient C_L";
  fig.ylabel = "glide ratio G";
  PlotSeries straight{"straight wake G0 || Gn", {}, {}, "dotted"}, model{type, {}, {}, "line"};
  for (const auto& r : rows) straight.x.push_back(r[0]), straight.y.push_back(r[1]), model.x.push_back(r[0]), model.y.push_back(r[2]);
  fig.series = {straight, model};
  if (!p.reference.empty()) {
    PlotSeries ref{"reference (published)", {}, {}, "markers"};
    std::vector<std::vector<double>> ref_rows;
    for (std::size_t j = 0; j + 1 < p.reference.size(); j += 2) {
      const double cl = p.reference[j];
      ref.x.push_back(cl), ref.y.push_back(p.reference[j + 1]);
      ref_rows.push_back({cl, p.reference[j + 1], straight_glide_ratio(cl, cd0, ar),
                          wake->steady_induction(operating_point(cl, p)).glide_ratio});
    }
    write_csv(out / "reference.csv", {"CL", "G_reference", "G_straight", "G"}, ref_rows);
    fig.series.push_back(ref);
  }
  write_plot_png(out / "glide_ratio.png", fig);
}

// Paper T's comparison (Fig. 15, B1-B7): the closures of its steady model
// and Gaunaa's far wake, each declared once with its column and its line in
// the plot. A fixed analysis that reproduces the paper's figures; the
// models are created through the registry like any component (a plugin
// build of them is the one that runs), and a scenario that names its own
// `wake:` runs that model instead (run_selected_model).
struct ComparedModel {
  const char* column;
  const char* label;
  const char* style;
  const char* config;  // the `wake:` the model is created from
};
constexpr ComparedModel kPaperTComparison[] = {
    {"G_explicit", "explicit closure (Eq. 49)", "dashed", "{type: trevisi_steady, closure: explicit}"},
    {"G_implicit", "implicit closure (Eq. 50-52)", "line", "{type: trevisi_steady, closure: implicit}"},
    {"G_implicit_exact", "implicit, exact sums (Eq. 36-37, A5-A6)", "line",
     "{type: trevisi_steady, closure: implicit, far_wake: exact}"},
    {"G_gaunaa", "Gaunaa et al. far wake (Eq. 53)", "dashed", "gaunaa"},
};
constexpr std::size_t kImplicit = 1;  // whose lambda0, a_z and a_r steady.csv carries

void run_paper_t_comparison(const Scenario& sc, const SteadySettings& p, const std::filesystem::path& out,
                            Stage stage, NumberTable* table) {
  std::vector<std::shared_ptr<SteadyWakeModel>> models;
  for (const auto& m : kPaperTComparison) models.push_back(model(sc, m.config));
  if (stage == Stage::check) return;
  const double ar = p.aspect_ratio, cd0 = p.parasitic_drag;
  std::vector<std::string> columns{"CL", "G_straight"};
  for (const auto& m : kPaperTComparison) columns.push_back(m.column);
  columns.insert(columns.end(), {"lambda0_implicit", "a_z", "a_r"});
  // C_L, the straight wake's G and each model's G.
  auto glide_ratios = [&](double cl) {
    std::vector<double> r{cl, straight_glide_ratio(cl, cd0, ar)};
    for (const auto& m : models) r.push_back(m->steady_induction(operating_point(cl, p)).glide_ratio);
    return r;
  };
  const auto rows = steady_table(p.lift_coefficient_list(), columns, [&](double cl) {
    std::vector<double> r = glide_ratios(cl);
    const auto i = models[kImplicit]->steady_induction(operating_point(cl, p));
    r.insert(r.end(), {i.torsional_parameter, i.axial_induction, i.radial_induction});
    return r;
  }, out, table);

  PlotFigure fig;
  fig.title = p.title.empty() ? fmt::format("Glide ratio, AR = {}, kappa_0 = {}, C_D0 = {}", ar,
                                            p.inverse_turning_ratio, cd0)
                              : p.title;
  fig.xlabel = "lift coefficient C_L";
  fig.ylabel = "glide ratio G";
  auto column = [&](std::size_t c) {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  };
  fig.series = {{"straight wake G0 || Gn", column(0), column(1), "dotted"}};
  for (std::size_t k = 0; k < std::size(kPaperTComparison); ++k)
    fig.series.push_back({kPaperTComparison[k].label, column(0), column(2 + k), kPaperTComparison[k].style});
  if (!p.reference.empty()) {
    PlotSeries r{"reference (published)", {}, {}, "markers"};
    std::vector<std::vector<double>> ref_rows;
    for (std::size_t j = 0; j + 1 < p.reference.size(); j += 2) {
      const double cl = p.reference[j], g = p.reference[j + 1];
      r.x.push_back(cl), r.y.push_back(g);
      std::vector<double> row = glide_ratios(cl);
      row.insert(row.begin() + 1, g);
      ref_rows.push_back(std::move(row));
    }
    std::vector<std::string> ref_columns{"CL", "G_reference", "G_straight"};
    for (const auto& m : kPaperTComparison) ref_columns.push_back(m.column);
    write_csv(out / "reference.csv", ref_columns, ref_rows);
    fig.series.push_back(r);
  }
  write_plot_png(out / "glide_ratio.png", fig);
}
}  // namespace

void run_steady(const Scenario& sc, const std::filesystem::path& out, Stage stage, NumberTable* table) {
  const auto& section = sc.root.get_component("steady");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'steady:' section");
  const SteadySettings p = binding().read(*section.parameters);  // its rules ran in the loader
  if (sc.has("wake")) return run_selected_model(sc, p, out, stage, table);
  run_paper_t_comparison(sc, p, out, stage, table);
}

}  // namespace kitewake
