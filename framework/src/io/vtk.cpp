#include "kitewake/io/vtk.hpp"

#include <fmt/format.h>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"

namespace kitewake {

namespace {
std::string header(const std::string& title) { return "# vtk DataFile Version 3.0\n" + title + "\nASCII\n"; }

std::string points_block(const std::vector<Vec3<double>>& pts) {
  std::string s = fmt::format("POINTS {} double\n", pts.size());
  for (const auto& p : pts) s += fmt::format("{:.10g} {:.10g} {:.10g}\n", p.x, p.y, p.z);
  return s;
}

std::string data_block(const std::vector<VtkPointData>& data, std::size_t n) {
  if (data.empty()) return "";
  std::string s = fmt::format("POINT_DATA {}\n", n);
  for (const auto& d : data) {
    if (!d.scalars.empty()) {
      if (d.scalars.size() != n) throw RunError("VTK: point data '" + d.name + "' has the wrong length");
      s += fmt::format("SCALARS {} double 1\nLOOKUP_TABLE default\n", d.name);
      for (double v : d.scalars) s += fmt::format("{:.10g}\n", v);
    } else {
      if (d.vectors.size() != n) throw RunError("VTK: point data '" + d.name + "' has the wrong length");
      s += fmt::format("VECTORS {} double\n", d.name);
      for (const auto& v : d.vectors) s += fmt::format("{:.10g} {:.10g} {:.10g}\n", v.x, v.y, v.z);
    }
  }
  return s;
}
}  // namespace

void write_vtk_polylines(const std::filesystem::path& file, const std::string& title,
                         const std::vector<Vec3<double>>& points, const std::vector<std::vector<int>>& lines,
                         const std::vector<VtkPointData>& data) {
  std::string s = header(title) + "DATASET POLYDATA\n" + points_block(points);
  std::size_t size = 0;
  for (const auto& l : lines) size += l.size() + 1;
  s += fmt::format("LINES {} {}\n", lines.size(), size);
  for (const auto& l : lines) {
    s += fmt::format("{}", l.size());
    for (int i : l) s += fmt::format(" {}", i);
    s += "\n";
  }
  s += data_block(data, points.size());
  write_file_atomically(file, s);
}

void write_vtk_grid(const std::filesystem::path& file, const std::string& title, int nu, int nv,
                    const std::vector<Vec3<double>>& points, const std::vector<VtkPointData>& data) {
  if (static_cast<std::size_t>(nu) * nv != points.size()) throw RunError("VTK: grid size does not match the points");
  std::string s = header(title) + fmt::format("DATASET STRUCTURED_GRID\nDIMENSIONS {} {} 1\n", nu, nv) + points_block(points);
  s += data_block(data, points.size());
  write_file_atomically(file, s);
}

void write_pvd_collection(const std::filesystem::path& file, const std::vector<VtkSeriesEntry>& entries) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries)
    s += fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  s += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(file, s);
}

}  // namespace kitewake
