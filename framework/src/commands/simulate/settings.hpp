#pragma once
// The settings of `kitewake simulate`, each declared once with the field it
// fills (params/bound_spec.hpp). `mode` selects the keys that apply: a key of
// another mode is an error (ParamDecl::only_when), as a key of another plugin.

#include <string>
#include <vector>

#include "kitewake/params/bound_spec.hpp"

namespace kitewake {

struct SimulateSettings {
  std::string mode = "periodic_orbit";
  // The prescribed orbit (periodic_orbit, field_map, wake_buildup).
  std::string trajectory;
  int wings = 1;
  std::string anchor = "fixed";
  std::vector<double> tether_anchor{0, 0, 0};
  double period = 0;
  std::vector<double> wind{0, 0, 0};
  double wing_area = 200, aspect_ratio = 10, span_efficiency = 0.749;
  double cd0 = 0.008, air_density = 1.225, pitot_length = 0.9;
  double near_wake_cutoff = 0, periods = 6.5, time = 0, tolerance = 1e-5;
  int samples = 64;
  int steps_per_period = 200;
  std::vector<double> plane_origin{0, 0, 0}, plane_u{0, 1, 0}, plane_v{0, 0, 1};
  int resolution_u = 41, resolution_v = 41;
  int vtk_snapshots = 40;  // wake_buildup, time_marching with a wake
  // The DAE in time (time_marching).
  double duration = 0, output_interval = 0.05;
  std::string controls, controls_interpolation = "linear";
  double controls_period = 0;
  OptionMap initial_state;
  double rtol = 1e-6, atol = 1e-6, max_step = 0.05, wake_step = 0.02;
  bool induction_in_shedding = false;

  bool orbit_mode() const { return mode != "time_marching"; }
};

const BoundSpec<SimulateSettings>& simulate_binding();

}  // namespace kitewake
