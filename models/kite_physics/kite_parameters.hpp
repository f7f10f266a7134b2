#pragma once
// The physical parameters the kite models share (wing, air, tether,
// stabilization), declared once with their units, ranges and docs; each
// model passes its own defaults (paper B's dual kite, a small single kite).

#include <numbers>

#include "kitewake/kernels/wing_aerodynamics.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::models {

using kernels::WingAero;
using kernels::WingProperties;
using kernels::wing_aerodynamics;  // shared with the framework's prescribed-orbit simulation

struct KiteParameterDefaults {
  double wing_area, aspect_ratio, span_efficiency, cd0, wing_mass, tether_density;
};

struct KiteParameters {
  WingProperties wing;
  double air_density, gravity, tether_density, tether_drag_coefficient, baumgarte, stress_limit;
  int tether_drag_elements;
  bool fictitious_forces;

  explicit KiteParameters(const Parameters& p)
      : air_density(p.get_real("air_density")),
        gravity(p.get_real("gravity")),
        tether_density(p.get_real("tether_density")),
        tether_drag_coefficient(p.get_real("tether_drag_coefficient")),
        baumgarte(p.get_real("baumgarte")),
        stress_limit(p.get_real("stress_limit")),
        tether_drag_elements(static_cast<int>(p.get_int("tether_drag_elements"))),
        fictitious_forces(p.get_bool("fictitious_forces")) {
    wing.area = p.get_real("wing_area");
    wing.aspect_ratio = p.get_real("aspect_ratio");
    wing.span_efficiency = p.get_real("span_efficiency");
    wing.cd0 = p.get_real("cd0");
    wing.mass = p.get_real("wing_mass");
  }

  static void declare(ParameterSpec& s, const KiteParameterDefaults& d) {
    s.real("wing_area", d.wing_area, "m^2", "Wing area S.").above(0);
    s.real("aspect_ratio", d.aspect_ratio, "1", "Wing aspect ratio AR.").above(0);
    s.real("span_efficiency", d.span_efficiency, "1",
           "Span efficiency e: C_D = C_D0 + C_L^2/(pi AR e) (paper B Eq. 29).")
        .above(0)
        .at_most(1);
    s.real("cd0", d.cd0, "1", "Parasitic drag coefficient C_D0 of the wing.").at_least(0);
    s.real("wing_mass", d.wing_mass, "kg", "Wing mass m_w.").above(0);
    s.real("air_density", 1.225, "kg/m^3", "Air density rho.").above(0);
    s.real("gravity", 9.81, "m/s^2", "Gravitational acceleration g.").at_least(0);
    s.real("tether_density", d.tether_density, "kg/m^3", "Tether material density rho_t.").at_least(0);
    s.real("tether_drag_coefficient", 1.2, "1", "Drag coefficient of the tether cross-section.").at_least(0);
    s.integer("tether_drag_elements", 5, "Drag elements per tether for the lumping onto its end nodes.").at_least(1);
    s.real("baumgarte", 10, "1/s", "Baumgarte constant kappa of c'' + 2 kappa c' + kappa^2 c = 0.").above(0);
    s.real("stress_limit", 3.6e9 / 1.5, "Pa", "Allowed tether stress sigma_max / safety factor (Eq. 36).").above(0);
    s.boolean("fictitious_forces", false, "Add a force control f on each wing (for homotopy from an initial guess).");
  }
};

}  // namespace kitewake::models
