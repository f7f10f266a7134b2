// kitewake probe: both modes against closed forms of straight wakes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "test_files.hpp"

using namespace kitewake;
using ::testing::HasSubstr;
using V = Vec3<double>;
constexpr double pi = std::numbers::pi;

namespace {
using test_files::dir;
using test_files::write;
double rel(const V& a, const V& b) { return norm(a - b) / norm(b); }
std::string error_of(const std::string& yaml_file) {
  try {
    probe_velocities(load_scenario(yaml_file), {V{0, 0, 0}});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Probe, ExplicitLoopElementsSumToTheFiniteRectangularLoop) {
  // A straight trail of loop elements of constant circulation, each of length
  // ds, is one rectangular loop of the trail's length (Eq. A1-A10), to the
  // midpoint rule's O(ds^2): the identity behind the discrete sum of Eq. 51.
  const double gamma = 20, span = 40, L = 400;
  const std::vector<V> pts{{0, 0, 100}, {50, 5, 110}, {-30, 20, 80}};
  const WakeElement<double> rect{{10 + L / 2, 0, 100}, gamma, {0, 0, 1}, {1, 0, 0}, pi / 4 * span};
  auto worst_error = [&](double ds) {
    std::string csv = "kind,x,y,z,gamma,nx,ny,nz,cx,cy,cz,ds\n";
    for (int j = 0; j < static_cast<int>(L / ds); ++j)
      csv += fmt::format("loop,{},0,100,{},0,0,1,1,0,0,{}\n", 10 + (j + 0.5) * ds, gamma, ds);
    write("trail.csv", csv);
    const auto u = probe_velocities(load_scenario(write("trail.yaml", "probe: {elements: trail.csv, span: 40}\n")), pts);
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
      worst = std::max(worst, rel(u[i], kernels::rectangular_loop_velocity(pts[i], rect, L)));
    return worst;
  };
  const double e1 = worst_error(1.0), e2 = worst_error(0.5);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);
  EXPECT_LT(e2, 5e-4);
}

namespace {
// A wing held still in a uniform wind is a periodic trajectory of any period.
// Its wake is straight along the wind: elements shed at q, carried with u_conv.
constexpr double kWind = 12, kSpan = 40, kAR = 10, kE = 0.8, kCL = 0.9, kT = 0.5, kHistory = 60;
const V kWing{0, 0, 150};

std::string still_wing(const std::string& convection, const std::string& extra = "") {
  write("still.csv", "t,x,y,z,CL,psi\n0,0,0,150,0.9,0\n1,0,0,150,0.9,0\n2,0,0,150,0.9,0\n3,0,0,150,0.9,0\n");
  return write("still_" + convection + ".yaml",
               fmt::format("wake: {{type: vortex_loop}}\nconvection: {}\nprobe:\n  trajectory: still.csv\n  period: 4\n"
                           "  span: {}\n  aspect_ratio: {}\n  span_efficiency: {}\n  wind: [{}, 0, 0]\n"
                           "  tether_anchor: [-300, 0, 0]\n  near_wake_cutoff: {}\n  history: {}\n"
                           "  tolerance: 1.0e-9\n{}",
                           convection, kSpan, kAR, kE, kWind, kT, kHistory, extra));
}

// The rectangle such a wake is: from |u_conv| T to |u_conv| history behind
// the wing, circulation Gamma |u_a| / |u_conv| (elements of length |u_a| dtau
// spaced |u_conv| dtau apart), normal along the lift (+z: the tether pulls
// from upwind-below... here e_r is +x, so the lift is the part of e_r normal
// to u_a: zero; the anchor below makes it +z).
WakeElement<double> rectangle(double conv_speed, double& length) {
  const double gamma = 2 * kSpan / (pi * kAR * kE) * kCL * kWind * kWind / conv_speed;
  length = conv_speed * (kHistory - kT);
  return {{kWing.x + conv_speed * (kT + kHistory) / 2, 0, kWing.z}, gamma, {0, 0, 1}, {1, 0, 0}, pi / 4 * kSpan};
}
}  // namespace

TEST(Probe, TrajectoryModeStillWingFreeConvectionIsTheRectangleBehindIt) {
  write("still_pts.csv", "x,y,z\n0,0,150\n");
  std::string yaml = still_wing("free");
  // The anchor below and upwind: e_r has a +z part, so the lift is +z.
  std::ifstream in(yaml);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("[-300, 0, 0]"), 12, "[-300, 0, -300]");
  std::ofstream(yaml) << text;
  const auto sc = load_scenario(yaml);
  const std::vector<V> pts{kWing, kWing + V{100, 3, 5}, kWing + V{-50, 30, -10}};
  const auto u = probe_velocities(sc, pts);
  double L;
  const auto rect = rectangle(kWind, L);
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_LT(rel(u[i], kernels::rectangular_loop_velocity(pts[i], rect, L)), 1e-7) << "point " << i;
}

TEST(Probe, TrajectoryModeNearConvectionSlowsTheWakeByTheNearWakeDeficit) {
  std::string yaml = still_wing("near");
  std::ifstream in(yaml);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("[-300, 0, 0]"), 12, "[-300, 0, -300]");
  std::ofstream(yaml) << text;
  const auto sc = load_scenario(yaml);
  // Eq. 33: u_conv = u_inf - C_L |u_a| / (pi AR e) e_x.
  const double conv = kWind - kCL * kWind / (pi * kAR * kE);
  const V p = kWing + V{80, -4, 6};
  double L;
  const auto rect = rectangle(conv, L);
  EXPECT_LT(rel(probe_velocities(sc, {p})[0], kernels::rectangular_loop_velocity(p, rect, L)), 1e-7);
}

TEST(Probe, BadInputIsReportedWithFileAndKey) {
  write("tr.csv", "t,x,y,z,CL,psi\n0,0,0,150,1,0\n1,0,0,150,1,0\n2,0,0,150,1,0\n3,0,0,150,1,0\n");
  EXPECT_THAT(error_of(write("both.yaml", "probe: {elements: a.csv, trajectory: tr.csv, span: 1}\n")),
              HasSubstr("give exactly one of 'elements'"));
  const std::string e = error_of(write("missing.yaml", "probe: {trajectory: tr.csv, span: 1}\n"));
  EXPECT_THAT(e, HasSubstr("probe.period: required with a trajectory"));
  EXPECT_THAT(e, HasSubstr("probe.wind: required with a trajectory"));
  EXPECT_THAT(e, HasSubstr("wake: required with a trajectory"));
  // Each mode's keys apply to it alone: a trajectory's key beside elements, and
  // the elements' separation beside a trajectory, are errors, not ignored.
  EXPECT_THAT(error_of(write("mixed.yaml", "probe: {elements: a.csv, span: 1, history: 40}\n")),
              HasSubstr("probe.history: applies only with a trajectory"));
  EXPECT_THAT(error_of(write("mixed_b.yaml",
                             "probe: {trajectory: tr.csv, span: 1, period: 4, wind: [10, 0, 0], history: 40, "
                             "separation_factor: 0.8}\n")),
              HasSubstr("probe.separation_factor: applies only with elements"));
  write("el.csv", "kind,x,y,z,gamma,nx,ny,nz,cx,cy,cz,ds\nloop,0,0,0,1,0,0,2,1,0,0,1\n");
  EXPECT_THAT(error_of(write("el.yaml", "probe: {elements: el.csv, span: 1}\n")),
              HasSubstr("el.csv:2: (nx,ny,nz) and (cx,cy,cz) must be unit vectors"));
  write("el2.csv", "kind,x,y,z,gamma,nx,ny,nz,cx,cy,cz,ds\nring,0,0,0,1,0,0,1,1,0,0,1\n");
  EXPECT_THAT(error_of(write("el2.yaml", "probe: {elements: el2.csv, span: 1}\n")),
              HasSubstr("el2.csv:2: kind 'ring' is neither loop nor dipole"));
}
