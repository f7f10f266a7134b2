#pragma once
// PNG plots of line and marker series, drawn by Matplotlib (python3, from
// Debian's python3-matplotlib, installed by install-deps.sh) from a JSON
// description, and written atomically. A plot that cannot be drawn is a
// RunError naming the files; callers write their CSV results first.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

struct PlotSeries {
  // A curve in the plane; z and colour are set after when wanted.
  PlotSeries(std::string label_ = {}, std::vector<double> x_ = {}, std::vector<double> y_ = {},
             std::string style_ = "line")
      : label(std::move(label_)), x(std::move(x_)), y(std::move(y_)), style(std::move(style_)) {}
  std::string label;
  std::vector<double> x, y;
  std::string style;       // "line", "dashed", "dotted", "markers" (squares), "points" (small dots)
  std::vector<double> z;   // given: a curve in 3-D (the figure's series are drawn in a 3-D box)
  int colour = -1;         // Matplotlib's cycle colour C<n>; -1: the figure's own choice
};

struct PlotPanel {
  std::string ylabel;
  std::vector<PlotSeries> series;
};

// A colour map of values on an nu x nv grid (u fastest) over [u0, u1] x [v0, v1].
struct PlotImage {
  int nu = 0, nv = 0;
  std::vector<double> values;
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  std::string label;  // colour bar
};

struct PlotFigure {
  std::string title, xlabel, ylabel, zlabel;
  std::vector<PlotSeries> series;  // one panel, or
  std::vector<PlotPanel> panels;   // several stacked panels sharing the x axis, or
  std::vector<PlotImage> images;   // colour maps side by side (xlabel/ylabel: the grid axes)
};

KITEWAKE_API void write_plot_png(const std::filesystem::path& file, const PlotFigure& figure);

struct PlotJob {
  std::filesystem::path file;
  PlotFigure figure;
};

// A Matplotlib interpreter started ahead of the figures it will draw, in
// `dir` (starting python3 and importing Matplotlib takes about 0.5 s, which
// then overlaps with the computation). Draws once; unused, it exits when
// destroyed.
class KITEWAKE_API PlotProcess {
 public:
  explicit PlotProcess(const std::filesystem::path& dir);
  ~PlotProcess();
  PlotProcess(const PlotProcess&) = delete;
  PlotProcess& operator=(const PlotProcess&) = delete;
  // All of the figures, or none and a RunError naming them.
  void draw(const std::vector<PlotJob>& jobs);
  bool used() const { return pid_ < 0; }

 private:
  int finish();  // its exit code, -1 if it never ran
  std::filesystem::path jobs_;
  int pid_ = -1, input_ = -1;
};

// Several figures drawn by one interpreter (a run's figures together), by
// `started` if it is given and unused, else by one started now.
KITEWAKE_API void write_plot_pngs(const std::vector<PlotJob>& jobs, PlotProcess* started = nullptr);

}  // namespace kitewake
