#pragma once
// PNG plots of line and marker series, drawn by Matplotlib (python3, from
// Debian's python3-matplotlib, installed by install-deps.sh) from a JSON
// description, and written atomically. A plot that cannot be drawn is a
// RunError naming the file; callers write their CSV results first.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::string style = "line";  // "line", "dashed", "dotted", "markers" (squares)
};

struct PlotFigure {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
};

KITEWAKE_API void write_plot_png(const std::filesystem::path& file, const PlotFigure& figure);

}  // namespace kitewake
