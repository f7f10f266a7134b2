#pragma once
// The marched wake over time as a VTK series for ParaView (as DUST writes its
// wake): DIR/wake_series/wake_NNNN.vtk, one polyline per wing through its
// elements' centres in shedding order (point data: circulation, age, wing,
// normal, chord), and DIR/wake.pvd listing them with their times. The .pvd
// is rewritten after every snapshot, so a run that stops keeps its series.

#include <filesystem>
#include <vector>

#include "kitewake/io/vtk.hpp"
#include "kitewake/sim/wake_marcher.hpp"

namespace kitewake {

class WakeSeries {
 public:
  // `snapshots` spread evenly over `total_steps` wake steps, the last at the end.
  WakeSeries(std::filesystem::path out_dir, int snapshots, long total_steps);
  // After wake step `step` (1-based), at time t: a snapshot if it is one of them.
  void after_step(long step, const MarchedWake& wake);
  // The wake as it ends, unless the last snapshot is of it already.
  void at_end(const MarchedWake& wake);
  std::size_t written() const { return entries_.size(); }

 private:
  std::filesystem::path out_;
  long snapshots_, total_;
  std::vector<VtkSeriesEntry> entries_;
};

}  // namespace kitewake
