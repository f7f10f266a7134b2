#include "wake_series.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace kitewake {

WakeSeries::WakeSeries(std::filesystem::path out_dir, int snapshots, long total_steps)
    : out_(std::move(out_dir)), snapshots_(std::max(1, snapshots)), total_(std::max(1L, total_steps)) {}

void WakeSeries::at_end(const MarchedWake& wake) {
  if (entries_.empty() || entries_.back().time != wake.time()) after_step(total_, wake);
}

void WakeSeries::after_step(long step, const MarchedWake& wake) {
  // Snapshot n (1-based) at the first step at or after n / snapshots of the run.
  if (step * snapshots_ < static_cast<long>(entries_.size() + 1) * total_ && step != total_) return;
  if (!entries_.empty() && entries_.back().time == wake.time()) return;
  std::vector<Vec3<double>> pts, normals, chords;
  std::vector<double> gamma, age, wing;
  std::vector<std::vector<int>> lines;
  int wings = 0;
  for (const auto& m : wake.elements()) wings = std::max(wings, m.wing + 1);
  for (int i = 0; i < wings; ++i) {
    std::vector<int> line;
    for (const auto& m : wake.elements()) {  // in shedding order
      if (m.wing != i) continue;
      line.push_back(static_cast<int>(pts.size()));
      pts.push_back(m.e.position);
      normals.push_back(m.e.normal);
      chords.push_back(m.e.chord);
      gamma.push_back(m.e.circulation);
      age.push_back(wake.time() - m.born);
      wing.push_back(i + 1);
    }
    if (!line.empty()) lines.push_back(line);
  }
  const std::string name = fmt::format("wake_series/wake_{:04d}.vtk", entries_.size());
  std::filesystem::create_directories(out_ / "wake_series");
  write_vtk_polylines(out_ / name, fmt::format("kitewake marched wake at t = {} s", wake.time()), pts, lines,
                      {{"circulation", gamma, {}}, {"age", age, {}}, {"wing", wing, {}},
                       {"normal", {}, normals}, {"chord", {}, chords}});
  entries_.push_back({wake.time(), name});
  write_pvd_collection(out_ / "wake.pvd", entries_);
}

}  // namespace kitewake
