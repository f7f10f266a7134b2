// PNG plots through Matplotlib (io/plot.hpp): a pre-started interpreter
// draws every figure of a batch, an unused one exits without leaving files,
// and a batch that cannot be drawn is a RunError naming its files with none
// of them written.
#include "kitewake/io/plot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "kitewake/core/error.hpp"

namespace fs = std::filesystem;
using namespace kitewake;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kitewake_plot_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

PlotFigure sine() {
  PlotFigure f;
  f.title = "sine";
  PlotSeries s{"sin", {}, {}, "line"};
  for (int i = 0; i <= 20; ++i) s.x.push_back(0.1 * i), s.y.push_back(std::sin(0.1 * i));
  f.series.push_back(s);
  return f;
}

// PNG files start with the 8-byte signature 0x89 'P' 'N' 'G' ...
bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[4] = {};
  in.read(sig, 4);
  return in && static_cast<unsigned char>(sig[0]) == 0x89 && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G';
}

std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

}  // namespace

TEST(Plot, APreStartedInterpreterDrawsTheWholeBatch) {
  const fs::path d = fresh_dir("batch");
  PlotProcess p(d);
  EXPECT_FALSE(p.used());
  write_plot_pngs({{d / "a.png", sine()}, {d / "sub" / "b.png", sine()}}, &p);
  EXPECT_TRUE(p.used());
  EXPECT_TRUE(is_png(d / "a.png"));
  EXPECT_TRUE(is_png(d / "sub" / "b.png"));
  EXPECT_EQ(entries(d), 2u);  // a.png and sub/: no job or temporary files left
  // Used once: the next batch gets an interpreter of its own.
  write_plot_pngs({{d / "c.png", sine()}}, &p);
  EXPECT_TRUE(is_png(d / "c.png"));
  fs::remove_all(d);
}

TEST(Plot, AnUnusedInterpreterExitsAndLeavesNothing) {
  const fs::path d = fresh_dir("unused");
  { PlotProcess p(d); }
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

TEST(Plot, AFigureThatCannotBeDrawnFailsTheBatchAndNamesIt) {
  const fs::path d = fresh_dir("bad");
  PlotFigure bad = sine();
  bad.images.push_back({2, 2, {1.0}, 0, 1, 0, 1, "a 2 x 2 grid with one value"});  // reshape fails in Python
  try {
    write_plot_pngs({{d / "good.png", sine()}, {d / "bad.png", bad}});
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(d), 0u) << "all or none: not even the figure drawn before the failure";
  fs::remove_all(d);
}
