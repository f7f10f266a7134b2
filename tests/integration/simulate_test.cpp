// kitewake simulate against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "kitewake/commands/simulate.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/kernels/vortex_loop.hpp"

using namespace kitewake;
using V = Vec3<double>;
constexpr double pi = std::numbers::pi;

namespace {
std::string write(const std::string& name, const std::string& text) {
  std::ofstream(::testing::TempDir() + name) << text;
  return ::testing::TempDir() + name;
}
}  // namespace

TEST(Simulate, StillWingInducedVelocityAndLoadsMatchTheClosedForms) {
  // A wing held still in a uniform wind with free convection: its own wake
  // from T to the history is the rectangle |u| T .. |u| H behind it (the
  // near-wake cut leaves the front filament there), and the loads are lift and
  // drag (paper B Eq. 10-14) with u_a = u_inf + w.
  const double U = 12, S = 200, AR = 10, e = 0.8, cl = 0.9, T = 0.5, periods = 5, P = 4, rho = 1.225;
  write("still2.csv", "t,x1,y1,z1,CL1,psi1\n0,0,0,150,0.9,0\n1,0,0,150,0.9,0\n2,0,0,150,0.9,0\n3,0,0,150,0.9,0\n");
  const auto yaml = write("still2.yaml", fmt::format("wake: vortex_loop\nconvection: free\nsimulate:\n  trajectory: still2.csv\n"
                                                     "  period: {}\n  wind: [{}, 0, 0]\n  tether_anchor: [-300, 0, -300]\n"
                                                     "  wing_area: {}\n  aspect_ratio: {}\n  span_efficiency: {}\n  cd0: 0.01\n"
                                                     "  near_wake_cutoff: {}\n  periods: {}\n  samples: 4\n  tolerance: 1.0e-9\n",
                                                     P, U, S, AR, e, T, periods));
  const std::string out = ::testing::TempDir() + "still_out";
  run_simulate(load_scenario(yaml), out);
  const auto t = CsvTable::read(out + "/timeseries.csv",
                                {"t", "u_x_1", "u_y_1", "u_z_1", "pitot_u_x_1", "pitot_u_y_1", "pitot_u_z_1", "F_x_1",
                                 "F_y_1", "F_z_1", "airspeed_1"});
  const double b = std::sqrt(S * AR), H = periods * P;
  const double gamma = 2 * b / (pi * AR * e) * cl * U;
  const WakeElement<double> rect{{U * (T + H) / 2, 0, 150}, gamma, {0, 0, 1}, {1, 0, 0}, pi / 4 * b};
  const V w = kernels::rectangular_loop_velocity(V{0, 0, 150}, rect, U * (H - T));
  const V wp = kernels::rectangular_loop_velocity(V{-0.9 * b, 0, 150}, rect, U * (H - T));
  ASSERT_EQ(t.rows(), 4u);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    EXPECT_NEAR(t.number(r, "u_x_1"), w.x, 1e-7);
    EXPECT_NEAR(t.number(r, "u_z_1"), w.z, 1e-7);
    EXPECT_NEAR(t.number(r, "pitot_u_z_1"), wp.z, 1e-7);
    // Loads with u_a = (U + w_x, 0, w_z): lift normal to u_a in the x-z plane, drag along it.
    const V ua{U + w.x, w.y, w.z};
    const double q = 0.5 * rho * S * norm(ua), cd = 0.01 + cl * cl / (pi * AR * e);
    const V el = V{-ua.z, 0, ua.x} / norm(ua);
    const V F = el * (q * cl * norm(ua)) + ua * (q * cd);
    EXPECT_NEAR(t.number(r, "F_x_1"), F.x, 1e-6 * norm(F));
    EXPECT_NEAR(t.number(r, "F_z_1"), F.z, 1e-6 * norm(F));
    EXPECT_NEAR(t.number(r, "airspeed_1"), norm(ua), 1e-9);
  }
}
