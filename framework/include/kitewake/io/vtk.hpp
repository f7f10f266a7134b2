#pragma once
// Legacy-format ASCII VTK files that ParaView opens: polylines with point
// data (wake geometry) and structured grids (field planes). Written atomically.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/core/vec3.hpp"

namespace kitewake {

struct VtkPointData {
  std::string name;
  std::vector<double> scalars;           // one per point, or
  std::vector<Vec3<double>> vectors;     // one per point
};

// Points, polylines as index lists, per-point data.
KITEWAKE_API void write_vtk_polylines(const std::filesystem::path& file, const std::string& title,
                                      const std::vector<Vec3<double>>& points,
                                      const std::vector<std::vector<int>>& lines,
                                      const std::vector<VtkPointData>& data);

// An nu x nv grid of points (u fastest) with per-point data.
KITEWAKE_API void write_vtk_grid(const std::filesystem::path& file, const std::string& title, int nu, int nv,
                                 const std::vector<Vec3<double>>& points, const std::vector<VtkPointData>& data);

// A ParaView collection (.pvd) of files at instants: ParaView plays it as a
// time series. `files` relative to the .pvd's directory.
struct VtkSeriesEntry {
  double time = 0;
  std::string file;
};
KITEWAKE_API void write_pvd_collection(const std::filesystem::path& file, const std::vector<VtkSeriesEntry>& entries);

}  // namespace kitewake
