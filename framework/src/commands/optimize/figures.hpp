#pragma once
// The figures of an optimal orbit (drawn by write_orbit_files): the orbit
// seen from downwind (paper B Fig. 10), the orbit in 3-D with the element
// wake the OCP counts, the induced velocity at each wing over the period
// (Fig. 12), and a pumping cycle's shape and reeling. Private to optimize.

#include <string>

#include "kitewake/io/plot.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake {

// The halves of the period the trajectory's nodes cover: two with role
// reversal for two wings (the second half of wing i is the first half of
// the other wing, Eq. 60), else one. orbit.csv and the figures share them.
int period_halves(const DaeLayout& L, const OcpSettings& s);
// The wing whose first-half nodes wing `wing` flies in half `half`.
int source_wing(int halves, int wing, int half);

// The orbit's (y, z) over the whole period, a curve per wing; `title` heads it.
PlotFigure orbit_figure(const DaeLayout& L, const OcpSettings& s, const OcpTrajectory& t, const std::string& title);

// The orbit in 3-D over the whole period, and where an element wake's
// elements are at the period's end: every shed element and its N_d
// duplicates (the copies the OCP's window counts from), coloured by the
// wing that shed them.
PlotFigure orbit_and_wake_figure(const DaeLayout& L, const OcpSettings& s, const OcpTrajectory& t);

// The induced-velocity profile over the whole period (with role reversal
// the second half is the first with the wings swapped): a row per sample,
// t [s], 1 at a collocation node (else 0), then (x, y, z) per wing.
std::vector<std::vector<double>> induced_velocity_rows(const DaeLayout& L, const OcpSettings& s, double T,
                                                       const InducedVelocityProfile& p);

// The x component of the induced velocity at each wing over the whole
// period (K loops; with role reversal both halves): the profile between the
// nodes as lines, the nodes (the NLP's lifted values) as points.
PlotFigure induced_velocity_figure(const DaeLayout& L, const OcpSettings& s, const std::vector<std::vector<double>>& rows);

// A pumping cycle in 3-D (reel-out and reel-in apart), and its tether
// length, reel speed, force and power at the winch against time.
PlotFigure pumping_cycle_figure(const DaeLayout& L, const OcpTrajectory& t);
PlotFigure reeling_figure(const DaeLayout& L, const OcpTrajectory& t);

}  // namespace kitewake
