#include "figures.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace kitewake {

int period_halves(const DaeLayout& L, const OcpSettings& s) { return s.role_reversal && L.wings.size() == 2 ? 2 : 1; }

int source_wing(int halves, int wing, int half) { return halves == 2 ? (wing + half) % 2 : wing; }

namespace {

// Wing i's path over the whole period in 3-D, closed on its start.
PlotSeries wing_path(const DaeLayout& L, const OcpSettings& s, const OcpTrajectory& t, int i) {
  const int halves = period_halves(L, s);
  PlotSeries c(L.wings[i].name);
  for (int h = 0; h < halves; ++h) {
    const int p = L.wings[source_wing(halves, i, h)].position_index;
    for (const auto& x : t.x) c.x.push_back(x[p]), c.y.push_back(x[p + 1]), c.z.push_back(x[p + 2]);
  }
  c.x.push_back(c.x.front()), c.y.push_back(c.y.front()), c.z.push_back(c.z.front());
  return c;
}

}  // namespace

PlotFigure orbit_figure(const DaeLayout& L, const OcpSettings& s, const OcpTrajectory& t, const std::string& title) {
  PlotFigure f;
  f.title = title;
  f.xlabel = "y [m]", f.ylabel = "z [m]";
  for (int i = 0; i < static_cast<int>(L.wings.size()); ++i) {
    PlotSeries c = wing_path(L, s, t, i);  // seen from downwind: (y, z)
    c.x = std::move(c.y), c.y = std::move(c.z), c.z.clear();
    f.series.push_back(std::move(c));
  }
  return f;
}

PlotFigure orbit_and_wake_figure(const DaeLayout& L, const OcpSettings& s, const OcpTrajectory& t) {
  PlotFigure f;
  const int halves = period_halves(L, s), nw = static_cast<int>(L.wings.size());
  const double period = halves * t.period;
  f.title = s.loops_per_period == 1
                ? fmt::format("Optimal orbit over the period {:.3f} s", period)
                : fmt::format("Optimal orbit, {} loops over the period {:.3f} s", s.loops_per_period, period);
  f.xlabel = "x (downwind) [m]", f.ylabel = "y [m]", f.zlabel = "z [m]";
  for (int i = 0; i < nw; ++i) {
    PlotSeries c = wing_path(L, s, t, i);
    c.style = i == 0 ? "line" : "dashed";  // with role reversal the wings fly one path
    c.colour = i;
    f.series.push_back(std::move(c));
  }
  if (t.elements.empty()) return f;
  f.title += fmt::format(", and the wake at its end ({} duplicate{})", s.duplicates, s.duplicates == 1 ? "" : "s");
  // At t = T, an element wing i shed at sigma has the age 1 - sigma / T
  // periods, copy m one period more (paper B Eq. 53); with role reversal T
  // is the half period and copy m was shed by wing (i + m) mod 2.
  std::vector<PlotSeries> shed(nw);
  for (int i = 0; i < nw; ++i) {
    shed[i] = PlotSeries(fmt::format("elements shed by {}", L.wings[i].name), {}, {}, "points");
    shed[i].colour = i;
  }
  for (int i = 0; i < nw; ++i)
    for (std::size_t k = 0; k < t.shed_time.size(); ++k)
      for (int m = 0; m <= s.duplicates; ++m) {
        const auto& e = t.elements[i][k];
        const double age = 1 - t.shed_time[k] / t.period + m;
        PlotSeries& c = shed[source_wing(halves, i, m % 2)];
        c.x.push_back(e[0] + age * e[10]), c.y.push_back(e[1] + age * e[11]), c.z.push_back(e[2] + age * e[12]);
      }
  for (auto& c : shed) f.series.push_back(std::move(c));
  return f;
}

std::vector<std::vector<double>> induced_velocity_rows(const DaeLayout& L, const OcpSettings& s, double T,
                                                       const InducedVelocityProfile& p) {
  const int halves = period_halves(L, s), nw = static_cast<int>(L.wings.size());
  std::vector<std::vector<double>> rows;
  for (int h = 0; h < halves; ++h)
    for (std::size_t n = h == 0 ? 0 : 1; n < p.time.size(); ++n) {  // a half's start is the last one's end
      std::vector<double> r{p.time[n] + h * T, p.at_node[n] ? 1.0 : 0.0};
      for (int i = 0; i < nw; ++i) {
        const int src = source_wing(halves, i, h);
        r.insert(r.end(), p.w[n].begin() + 3 * src, p.w[n].begin() + 3 * src + 3);
      }
      rows.push_back(std::move(r));
    }
  return rows;
}

PlotFigure induced_velocity_figure(const DaeLayout& L, const OcpSettings& s, const std::vector<std::vector<double>>& rows) {
  PlotFigure f;
  const int nw = static_cast<int>(L.wings.size());
  f.title = fmt::format("Induced velocity at the wings (x) over the period{}, {} window",
                        s.loops_per_period == 1 ? "" : fmt::format(" of {} loops", s.loops_per_period),
                        s.continuous_window ? "continuous" : "discrete");
  f.xlabel = "t [s]", f.ylabel = "w_x [m/s]";
  for (int i = 0; i < nw; ++i) {
    PlotSeries between(L.wings[i].name, {}, {}, i == 0 ? "line" : "dashed");
    PlotSeries nodes(fmt::format("{}, collocation nodes", L.wings[i].name), {}, {}, "points");
    between.colour = nodes.colour = i;
    for (const auto& r : rows) {
      between.x.push_back(r[0]), between.y.push_back(r[2 + 3 * i]);
      if (r[1] != 0) nodes.x.push_back(r[0]), nodes.y.push_back(r[2 + 3 * i]);
    }
    f.series.push_back(std::move(between));
    f.series.push_back(std::move(nodes));
  }
  return f;
}

PlotFigure pumping_cycle_figure(const DaeLayout& L, const OcpTrajectory& t) {
  PlotFigure f;
  f.title = fmt::format("Pumping cycle, T = {:.2f} s", t.period);
  f.xlabel = "x (downwind) [m]", f.ylabel = "y [m]", f.zlabel = "z [m]";
  const int p = L.wings[0].position_index, dl = L.reel_speed_index;
  bool labelled[2] = {false, false};
  // One series per stretch of one reeling direction, each joined to the next.
  for (std::size_t n = 0; n < t.time.size();) {
    const bool out = t.x[n][dl] >= 0;
    PlotSeries s(labelled[out] ? "_nolegend_" : (out ? "reel-out" : "reel-in"), {}, {}, out ? "line" : "dashed");
    labelled[out] = true;
    std::size_t m = n;
    for (; m < t.time.size() && (t.x[m][dl] >= 0) == out; ++m)
      s.x.push_back(t.x[m][p]), s.y.push_back(t.x[m][p + 1]), s.z.push_back(t.x[m][p + 2]);
    const std::size_t next = m < t.time.size() ? m : 0;  // the cycle closes on its start
    s.x.push_back(t.x[next][p]), s.y.push_back(t.x[next][p + 1]), s.z.push_back(t.x[next][p + 2]);
    f.series.push_back(std::move(s));
    n = m;
  }
  return f;
}

PlotFigure reeling_figure(const DaeLayout& L, const OcpTrajectory& t) {
  PlotFigure f;
  f.title = fmt::format("Pumping cycle, T = {:.2f} s", t.period);
  f.xlabel = "t [s]";
  PlotSeries length("tether length", t.time), speed("reel-out speed", t.time);
  PlotSeries force("tether force", t.time), power("F l' (at the winch)", t.time);
  for (std::size_t n = 0; n < t.time.size(); ++n) {
    const double dl = t.x[n][L.reel_speed_index];
    length.y.push_back(t.x[n][L.tether_length_index]);
    speed.y.push_back(dl);
    if (L.tether_force_output >= 0) {
      const double F = t.outputs[n][L.tether_force_output];
      force.y.push_back(F / 1e3), power.y.push_back(F * dl / 1e3);
    }
  }
  f.panels = {{"l [m]", {length}}, {"l' [m/s]", {speed}}};
  if (L.tether_force_output >= 0) f.panels.push_back({"F [kN]", {force}}), f.panels.push_back({"P [kW]", {power}});
  return f;
}

}  // namespace kitewake
