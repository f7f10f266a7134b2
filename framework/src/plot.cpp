#include "kitewake/io/plot.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "kitewake/core/error.hpp"

extern char** environ;

namespace kitewake {

namespace {
// Reads the figure from argv[1] and saves the PNG to argv[2].
constexpr const char* kScript = R"PY(
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig = json.load(open(sys.argv[1]))
styles = {"line": dict(linestyle="-"), "dashed": dict(linestyle="--"), "dotted": dict(linestyle=":"),
          "markers": dict(linestyle="none", marker="s", markersize=7, markerfacecolor="none", markeredgewidth=1.5)}
f, ax = plt.subplots(figsize=(7, 4.8))
for s in fig["series"]:
    ax.plot(s["x"], s["y"], label=s["label"], **styles.get(s["style"], {}))
ax.set_title(fig["title"]); ax.set_xlabel(fig["xlabel"]); ax.set_ylabel(fig["ylabel"])
ax.grid(True, alpha=0.3); ax.legend(fontsize=8)
f.tight_layout(); f.savefig(sys.argv[2], dpi=120, format="png")
)PY";
}  // namespace

void write_plot_png(const std::filesystem::path& file, const PlotFigure& figure) {
  nlohmann::json j;
  j["title"] = figure.title;
  j["xlabel"] = figure.xlabel;
  j["ylabel"] = figure.ylabel;
  j["series"] = nlohmann::json::array();
  for (const auto& s : figure.series) j["series"].push_back({{"label", s.label}, {"x", s.x}, {"y", s.y}, {"style", s.style}});
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::filesystem::create_directories(dir);
  const std::string stem = fmt::format(".{}.{}", file.filename().string(), ::getpid());
  const std::filesystem::path json_file = dir / (stem + ".json"), png_tmp = dir / (stem + ".png");
  std::ofstream(json_file) << j.dump();
  const std::string json_s = json_file.string(), png_s = png_tmp.string();
  // Debian's interpreter first: python3-matplotlib is installed for it, and
  // another python3 earlier on PATH (pyenv, venv) may lack matplotlib.
  const char* python = ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  char* argv[] = {const_cast<char*>(python), const_cast<char*>("-c"), const_cast<char*>(kScript),
                  const_cast<char*>(json_s.c_str()), const_cast<char*>(png_s.c_str()), nullptr};
  pid_t pid = 0;
  int status = -1;
  const int rc = posix_spawnp(&pid, python, nullptr, nullptr, argv, environ);
  if (rc == 0) waitpid(pid, &status, 0);
  std::remove(json_s.c_str());
  if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(png_s.c_str());
    throw RunError(fmt::format("{}: the plot could not be drawn (python3 with matplotlib {}); the CSV results are "
                               "written. Run ./install-deps.sh to install python3-matplotlib",
                               file.string(), rc != 0 ? "not found" : "failed"));
  }
  std::filesystem::rename(png_tmp, file);
}

}  // namespace kitewake
