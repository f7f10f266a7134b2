#include "kitewake/io/plot.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "kitewake/core/error.hpp"

extern char** environ;

namespace kitewake {

namespace {
// Imports Matplotlib, waits for the end of its standard input, then reads a
// list of jobs {"figure": ..., "png": path} from the file argv[1] (none
// there: nothing to draw) and saves each PNG. One interpreter for all of a
// run's figures, started ahead of them: starting python3 and importing
// Matplotlib takes about 0.5 s, which then overlaps with the computation.
constexpr const char* kScript = R"PY(
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
styles = {"line": dict(linestyle="-"), "dashed": dict(linestyle="--"), "dotted": dict(linestyle=":"),
          "markers": dict(linestyle="none", marker="s", markersize=7, markerfacecolor="none", markeredgewidth=1.5),
          "points": dict(linestyle="none", marker=".", markersize=3)}
def colour(s):
    return {"color": "C%d" % s["colour"]} if s.get("colour", -1) >= 0 else {}
def draw(ax, series):
    for s in series:
        ax.plot(s["x"], s["y"], label=s["label"], **colour(s), **styles.get(s["style"], {}))
    ax.grid(True, alpha=0.3)
    if series: ax.legend(fontsize=8)
def plot(fig, png):
    if fig["images"]:
        n = len(fig["images"])
        f, axes = plt.subplots(1, n, figsize=(5.5 * n, 4.6), squeeze=False)
        for ax, im in zip(axes[0], fig["images"]):
            import numpy as np
            v = np.array(im["values"]).reshape(im["nv"], im["nu"])
            # Symmetric colour limits at the 98th percentile: points next to a
            # vortex filament would otherwise wash out the rest of the map.
            lim = float(np.percentile(np.abs(v), 98)) or 1.0
            h = ax.imshow(v, origin="lower", extent=[im["u0"], im["u1"], im["v0"], im["v1"]], cmap="RdBu_r",
                          aspect="equal", vmin=-lim, vmax=lim, interpolation="bilinear")
            f.colorbar(h, ax=ax, label=im["label"]); ax.set_xlabel(fig["xlabel"]); ax.set_ylabel(fig["ylabel"])
            ax.set_title(im["label"])
        f.suptitle(fig["title"])
    elif fig["panels"]:
        n = len(fig["panels"])
        f, axes = plt.subplots(n, 1, figsize=(8, 2.6 * n), sharex=True, squeeze=False)
        for ax, p in zip(axes[:, 0], fig["panels"]):
            draw(ax, p["series"]); ax.set_ylabel(p["ylabel"])
        axes[-1, 0].set_xlabel(fig["xlabel"]); axes[0, 0].set_title(fig["title"])
    elif any(s.get("z") for s in fig["series"]):
        # Curves in 3-D, on equal axes (a cycle's shape is its geometry).
        f = plt.figure(figsize=(7.5, 6.5)); ax = f.add_subplot(projection="3d")
        colours = {}  # unless given, one colour per line style: the stretches of one kind look alike
        for s in fig["series"]:
            c = colour(s).get("color") or colours.setdefault(s["style"], "C%d" % len(colours))
            ax.plot(s["x"], s["y"], s["z"], label=s["label"], color=c, **styles.get(s["style"], {}))
        xyz = [sum((s[k] for s in fig["series"]), []) for k in ("x", "y", "z")]
        # A little smaller than the figure: at full size Matplotlib clips the x label.
        ax.set_box_aspect([max(v) - min(v) or 1.0 for v in xyz], zoom=0.9)
        if fig["series"]: ax.legend(fontsize=8)
        ax.set_title(fig["title"], fontsize=10); ax.set_xlabel(fig["xlabel"]); ax.set_ylabel(fig["ylabel"])
        ax.set_zlabel(fig["zlabel"])
    else:
        f, ax = plt.subplots(figsize=(7, 4.8))
        draw(ax, fig["series"])
        ax.set_title(fig["title"], fontsize=10); ax.set_xlabel(fig["xlabel"]); ax.set_ylabel(fig["ylabel"])
    f.tight_layout(); f.savefig(png, dpi=120, format="png"); plt.close(f)
sys.stdin.read()
import os
if os.path.exists(sys.argv[1]):
    for job in json.load(open(sys.argv[1])):
        plot(job["figure"], job["png"])
)PY";

nlohmann::json figure_json(const PlotFigure& figure) {
  nlohmann::json j;
  j["title"] = figure.title;
  j["xlabel"] = figure.xlabel;
  j["ylabel"] = figure.ylabel;
  j["zlabel"] = figure.zlabel;
  auto series_json = [](const std::vector<PlotSeries>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& s : list) {
      a.push_back({{"label", s.label}, {"x", s.x}, {"y", s.y}, {"style", s.style}});
      if (!s.z.empty()) a.back()["z"] = s.z;
      if (s.colour >= 0) a.back()["colour"] = s.colour;
    }
    return a;
  };
  j["series"] = series_json(figure.series);
  j["panels"] = nlohmann::json::array();
  for (const auto& p : figure.panels) j["panels"].push_back({{"ylabel", p.ylabel}, {"series", series_json(p.series)}});
  j["images"] = nlohmann::json::array();
  for (const auto& im : figure.images)
    j["images"].push_back({{"nu", im.nu}, {"nv", im.nv}, {"values", im.values}, {"u0", im.u0}, {"u1", im.u1},
                           {"v0", im.v0}, {"v1", im.v1}, {"label", im.label}});
  return j;
}

// ".NAME.PID.TAG" beside `file`: private to this process and call.
std::filesystem::path hidden_beside(const std::filesystem::path& file, const std::string& tag) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  return dir / fmt::format(".{}.{}.{}", file.filename().string(), ::getpid(), tag);
}

}  // namespace

PlotProcess::PlotProcess(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  static std::atomic<int> count{0};
  jobs_ = dir / fmt::format(".plots.{}.{}.json", ::getpid(), count++);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return;  // drawing will say it could not start
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);  // its stdin: our pipe (CLOEXEC cleared by dup2)
  // Debian's interpreter first: python3-matplotlib is installed for it, and
  // another python3 earlier on PATH (pyenv, venv) may lack matplotlib.
  const char* python = ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  const std::string jobs = jobs_.string();
  char* argv[] = {const_cast<char*>(python), const_cast<char*>("-c"), const_cast<char*>(kScript),
                  const_cast<char*>(jobs.c_str()), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, python, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    return;
  }
  pid_ = pid;
  input_ = fds[1];  // CLOEXEC: other children (a sweep's cases) do not hold it open
}

// Closing its input lets the interpreter go on; it exits at once without a
// job file.
int PlotProcess::finish() {
  if (pid_ < 0) return -1;
  ::close(input_);
  int status = -1;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

PlotProcess::~PlotProcess() { finish(); }

void PlotProcess::draw(const std::vector<PlotJob>& jobs) {
  if (jobs.empty()) return;
  nlohmann::json list = nlohmann::json::array();
  std::vector<std::filesystem::path> tmp;
  for (const auto& job : jobs) {
    std::filesystem::create_directories(job.file.has_parent_path() ? job.file.parent_path() : ".");
    tmp.push_back(hidden_beside(job.file, "png"));
    list.push_back({{"figure", figure_json(job.figure)}, {"png", tmp.back().string()}});
  }
  const bool started = pid_ >= 0;
  std::ofstream(jobs_) << list.dump();
  const int code = finish();
  std::remove(jobs_.c_str());
  if (code != 0) {
    std::string names;
    for (const auto& t : tmp) std::remove(t.c_str());
    for (const auto& job : jobs) names += (names.empty() ? "" : ", ") + job.file.string();
    throw RunError(fmt::format("{}: the plot could not be drawn (python3 with matplotlib {}); the CSV results are "
                               "written. Run ./install-deps.sh to install python3-matplotlib",
                               names, started ? "failed" : "not found"));
  }
  for (std::size_t k = 0; k < jobs.size(); ++k) std::filesystem::rename(tmp[k], jobs[k].file);
}

void write_plot_pngs(const std::vector<PlotJob>& jobs, PlotProcess* started) {
  if (jobs.empty()) return;
  if (started && !started->used()) return started->draw(jobs);
  const std::filesystem::path& f = jobs.front().file;
  PlotProcess now(f.has_parent_path() ? f.parent_path() : ".");
  now.draw(jobs);
}

void write_plot_png(const std::filesystem::path& file, const PlotFigure& figure) { write_plot_pngs({{file, figure}}); }

}  // namespace kitewake
