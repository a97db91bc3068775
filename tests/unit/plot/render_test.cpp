// End to end through gnuplot: skipped where gnuplot is not installed.
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "plot_fixtures.h"
#include "sph/plot/curve_script.h"
#include "sph/plot/gnuplot.h"
#include "sph/plot/move_script.h"
#include "sph/plot/paths.h"
#include "sph/plot/staged_outputs.h"

namespace fs = boost::filesystem;
using namespace sph::plot;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / fs::unique_path("geosph-plot-%%%%-%%%%");
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    boost::system::error_code ec;
    fs::remove_all(path, ec);
  }
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p.string(), std::ios::binary) << text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p.string(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A PNG file starts with \x89PNG, a GIF with GIF8.
bool starts_with(const fs::path& p, const std::string& magic) {
  return slurp(p).compare(0, magic.size(), magic) == 0;
}

}  // namespace

TEST(Render, MoveFramesAndGif) {
  if (find_on_path("gnuplot").empty()) GTEST_SKIP() << "gnuplot not on PATH";
  TempDir tmp;
  const fs::path data = tmp.path / "MOVE.MGF";
  write(data, plot_fixtures::two_frame_move());
  const fs::path out = tmp.path / "frames";
  fs::create_directories(out);
  // A frame of an earlier, longer run, which the tool removes after rendering.
  write(out / "frame-0009.png", "old");

  MoveSummary s = summarize_move(data.string(), "velocity");
  MoveScriptOptions o;
  o.data = path_from(out.string(), data.string());
  EXPECT_EQ(o.data, "../MOVE.MGF");
  o.width = 320;
  o.height = 240;
  write(out / "plotmove.gp", move_script(s, o));

  StagedOutputs staged(out.string(), ".test-");
  std::vector<std::string> keep;
  for (long k : selected_frames(s.table.frames.size(), 1)) {
    staged.add(frame_file(k));
    keep.push_back(frame_file(k));
  }
  staged.add("move.gif");
  run_gnuplot("plotmove.gp", out.string(), {"tmp_prefix = " + gp_string(staged.prefix())});
  EXPECT_TRUE(fs::exists(out / ".test-frame-0000.png"));  // staged until published
  EXPECT_FALSE(fs::exists(out / "frame-0000.png"));
  staged.publish();
  EXPECT_EQ(remove_stale_numbered(out.string(), "frame", ".png", keep), 1);

  for (const char* name : {"frame-0000.png", "frame-0001.png"}) {
    ASSERT_TRUE(fs::exists(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 1000u) << name;
    EXPECT_TRUE(starts_with(out / name, "\x89PNG")) << name;
  }
  ASSERT_TRUE(fs::exists(out / "move.gif"));
  EXPECT_GT(fs::file_size(out / "move.gif"), 100u);
  EXPECT_TRUE(starts_with(out / "move.gif", "GIF8"));
  EXPECT_FALSE(fs::exists(out / "frame-0009.png"));
  EXPECT_FALSE(fs::exists(out / ".test-frame-0000.png"));
}

TEST(Render, GnuplotIndexSelectsTheFrame) {
  // The reader's layout check promises that 'index K' is frame K; ask gnuplot itself.
  if (find_on_path("gnuplot").empty()) GTEST_SKIP() << "gnuplot not on PATH";
  TempDir tmp;
  write(tmp.path / "MOVE.MGF", plot_fixtures::two_frame_move());
  write(tmp.path / "probe.gp",
        "set print \"probe.txt\"\n"
        "stats \"MOVE.MGF\" index 1 using 3 nooutput\n"
        "print STATS_records, STATS_max\n"
        "stats \"MOVE.MGF\" index 0 using 3 nooutput\n"
        "print STATS_records, STATS_max\n");
  run_gnuplot("probe.gp", tmp.path.string());
  std::istringstream in(slurp(tmp.path / "probe.txt"));
  double n1, max1, n0, max0;
  in >> n1 >> max1 >> n0 >> max0;
  EXPECT_EQ(n1, 3);
  EXPECT_EQ(max1, 3);  // frame 1: x reaches 3
  EXPECT_EQ(n0, 3);
  EXPECT_EQ(max0, 2);
}

TEST(Render, StepAndForceCurves) {
  if (find_on_path("gnuplot").empty()) GTEST_SKIP() << "gnuplot not on PATH";
  TempDir tmp;
  write(tmp.path / "STEP.DAT", plot_fixtures::step_dat());
  write(tmp.path / "FORCE.DAT", plot_fixtures::force_dat());
  const fs::path out = tmp.path / "plots";
  fs::create_directories(out);
  auto step = sph::io::read_column_file((tmp.path / "STEP.DAT").string());
  auto force = sph::io::read_column_file((tmp.path / "FORCE.DAT").string());
  std::vector<CurvePlot> plots{step_plot(step, "../STEP.DAT", "time", "v", {}),
                               force_plot(force, "../FORCE.DAT")};
  write(out / "plotstep.gp", curve_script(plots, "test", 400, 300));
  run_gnuplot("plotstep.gp", out.string());
  for (const char* name : {"step-v.png", "force.png"}) {
    ASSERT_TRUE(fs::exists(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 1000u) << name;
  }
}

TEST(Render, BrokenScriptIsReported) {
  if (find_on_path("gnuplot").empty()) GTEST_SKIP() << "gnuplot not on PATH";
  TempDir tmp;
  write(tmp.path / "bad.gp", "this is not gnuplot\n");
  try {
    run_gnuplot("bad.gp", tmp.path.string());
    FAIL() << "no throw";
  } catch (const GnuplotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot failed on bad.gp"), std::string::npos) << e.what();
  }
}

TEST(Render, MissingGnuplotIsReported) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent-geosph", 1);
  std::string message;
  try {
    run_gnuplot("plotmove.gp", ".");
  } catch (const GnuplotError& e) {
    message = e.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(message, "gnuplot not found: apt-get install gnuplot-nox");
}
