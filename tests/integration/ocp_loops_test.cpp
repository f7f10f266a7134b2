// Several loops per period (optimize.loops_per_period, paper B Sect. 7): an
// identity of the transcription. K copies of a one-loop orbit flown as one
// period of K loops leave a wake whose copies at any node are the one-loop
// wake's, if both keep the same length of wake behind the wing: at K = 1 the
// copies of an element are whole loops apart, ages a .. a + N_d loops; at K
// loops the elements of the K loops at the same place are a loop apart and
// their copies whole periods (K loops), so N_d' = (N_d + 1) / K - 1 covers the
// same ages. The two OCPs then share no element, no window index and no copy
// count, yet must give the same induced velocity at every node: the window
// must compare loop positions (not times within the period), ages must run
// across loops and the copies count periods, and the wake's age thresholds,
// given in periods, must be the one-loop thresholds over K.
//
// The OCP against independent code on a genuine several-loop orbit (the
// loops differ) is OcpWakeAgainstPeriodicWake.TwoLoopsSingleKite... .
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include <fmt/format.h>

#include "components.hpp"
#include "stored_optima.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

using namespace kitewake;
using namespace kitewake::testing;

namespace {

// The single kite of models/single_kite_hybrid.yaml, its settings at K loops
// per period resolving each loop as the one-loop problem does.
OcpSettings single_kite_settings(int K, int duplicates) {
  OcpSettings s;
  s.intervals = 8 * K, s.degree = 4, s.role_reversal = false, s.loops_per_period = K;
  s.period_min = 4 * K, s.period_max = 60 * K, s.phase_fix = "dq.z";
  s.induction = true, s.wake_elements = 16 * K, s.duplicates = duplicates;
  s.window_intervals = 8 * K, s.window_neighbours = 2;
  return s;
}

std::unique_ptr<YamlComponents> single_kite_components(int K) {
  const double near = 0.5 / K;  // half a loop, in periods
  return std::make_unique<YamlComponents>(fmt::format(
      "dynamics: {{type: single_kite, fictitious_forces: true, min_height: 50}}\nconvection: far\n"
      "wake: {{type: hybrid, near_wake_time: {}, own_loop_time: {}, core_radius: 1.4}}\n",
      near, near));
}

// The stored one-loop optimum's variables renamed onto K loops: node and
// interval variables "[k,j] ..." and "[k] ..." repeated for k + 8 r, the
// period K times longer (the rates are per second, so they stay).
std::map<std::string, double> repeated(const std::map<std::string, double>& one, int K) {
  std::map<std::string, double> out;
  const std::regex node(R"(^\[(\d+)(,\d+)?\] (.*)$)");
  for (const auto& [name, value] : one) {
    std::smatch m;
    if (name == "T") {
      out[name] = K * value;
    } else if (std::regex_match(name, m, node)) {
      const int k = std::stoi(m[1]);
      const bool start = m[2] == ",0";  // x at t = 0: there once
      for (int r = 0; r < (start ? 1 : K); ++r) out[fmt::format("[{}{}] {}", k + 8 * r, m[2].str(), m[3].str())] = value;
    } else {
      out[name] = value;
    }
  }
  return out;
}

void expect_repeated_loop_sees_the_one_loop_wake(int K, int duplicates_one_loop, double bound) {
  ASSERT_EQ((duplicates_one_loop + 1) % K, 0);
  const auto stored = stored_optimum("single_kite_hybrid.json");
  auto c1 = single_kite_components(1), cK = single_kite_components(K);
  const PeriodicOcp one(c1->make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                        c1->make<ElementWakeModel>("wake", ComponentKind::wake),
                        c1->make<ConvectionLaw>("convection", ComponentKind::convection),
                        single_kite_settings(1, duplicates_one_loop));
  const PeriodicOcp loops(cK->make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                          cK->make<ElementWakeModel>("wake", ComponentKind::wake),
                          cK->make<ConvectionLaw>("convection", ComponentKind::convection),
                          single_kite_settings(K, (duplicates_one_loop + 1) / K - 1));
  int unused = -1;
  const auto x1 = point_from(one, stored, &unused);
  const auto t1 = one.trajectory(x1);
  EXPECT_EQ(unused, 0);
  const auto xK = point_from(loops, repeated(stored, K), &unused);
  const auto tK = loops.trajectory(xK);
  EXPECT_EQ(unused, 0);  // every renamed value has its variable
  ASSERT_EQ(tK.time.size(), K * t1.time.size());
  EXPECT_GT(loops.wake_blocks(), one.wake_blocks());  // different transcriptions of the same wake
  double scale = 0, err = 0;
  for (std::size_t n = 0; n < tK.time.size(); ++n) {
    const auto& w1 = t1.w[n % t1.time.size()];
    for (int c = 0; c < 3; ++c) {
      scale = std::max(scale, std::abs(w1[c]));
      err = std::max(err, std::abs(tK.w[n][c] - w1[c]));
    }
  }
  std::printf("K = %d loops of the one-loop optimum: max |w_K - w_1| = %.3g m/s of max |w| %.4g m/s (%zu against %zu "
              "element blocks)\n",
              K, err, scale, loops.wake_blocks(), one.wake_blocks());
  ASSERT_GT(scale, 0.1);  // the wake is felt (m/s)
  EXPECT_LT(err, bound * scale);
  // Each loop's average tether force is the one loop's (the same nodes, the
  // same Radau weights), and so is the period's.
  const double f1 = one.average_output(x1, one.output_index("tether_force"));
  const auto per_loop = loops.loop_averages(xK, loops.output_index("tether_force"));
  ASSERT_EQ(per_loop.size(), static_cast<std::size_t>(K));
  for (double f : per_loop) EXPECT_NEAR(f, f1, 1e-12 * f1);
  EXPECT_NEAR(loops.average_output(xK, loops.output_index("tether_force")), f1, 1e-12 * f1);
}

}  // namespace

// Identity: N_d = 3 at one loop, N_d' = 1 at two (ages up to 4 loops each).
TEST(OcpLoops, TwoLoopsOfTheOneLoopOptimumSeeTheOneLoopWake) {
  expect_repeated_loop_sees_the_one_loop_wake(2, 3, 1e-12);  // we measured round-off, 1e-15 of max |w|
}

// Identity: N_d = 2 at one loop (the scenario's), N_d' = 0 at three.
TEST(OcpLoops, ThreeLoopsOfTheOneLoopOptimumSeeTheOneLoopWake) {
  expect_repeated_loop_sees_the_one_loop_wake(3, 2, 1e-12);
}

// A setting the several loops cannot take, refused before anything is built.
TEST(OcpLoops, SettingsThatDoNotFitKLoopsAreRefused) {
  auto has = [](const OcpSettings& s, const std::string& key) {
    for (const auto& p : settings_problems(s))
      if (p.key == key) return true;
    return false;
  };
  OcpSettings s = single_kite_settings(2, 1);
  EXPECT_TRUE(settings_problems(s).empty());
  s.role_reversal = true;  // half of two loops ends where it began
  EXPECT_TRUE(has(s, "loops_per_period"));
  s.loops_per_period = 3, s.intervals = 8, s.wake_elements = 16, s.window_intervals = 8;
  EXPECT_TRUE(has(s, "intervals"));  // 2 N = 16 intervals do not make 3 loops
  s.intervals = 12, s.wake_elements = 24, s.window_intervals = 4;
  EXPECT_TRUE(has(s, "window_intervals"));  // 2 N_w = 8 do not either
  s.window_intervals = 6, s.window_neighbours = 2;  // a loop of 4 window intervals: 2 N_f + 1 = 5 is wider
  EXPECT_TRUE(has(s, "window_neighbours"));
  s.window_neighbours = 1;
  EXPECT_TRUE(settings_problems(s).empty());
  s.loops_per_period = 0;
  EXPECT_TRUE(has(s, "loops_per_period"));
}
