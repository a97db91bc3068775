#include "sph/plot/curve_script.h"

#include <gtest/gtest.h>

#include "plot_fixtures.h"

using namespace sph::plot;

namespace {
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
}  // namespace

TEST(CurveScript, SeriesFollowTrackLinesThenAppearance) {
  auto d = sph::io::read_column_text("STEP.DAT", plot_fixtures::step_dat());
  auto s = pick_series(d, 2, "track", "particle");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].key, 40);
  EXPECT_EQ(s[0].label, "crest");
  EXPECT_EQ(s[1].key, 12);
  EXPECT_EQ(s[1].label, "toe");
  EXPECT_EQ(s[2].key, 7);
  EXPECT_EQ(s[2].label, "particle 7");
  auto chosen = pick_series(d, 2, "track", "particle", {7, 12});
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].key, 7);
  EXPECT_EQ(chosen[1].label, "toe");
  try {
    pick_series(d, 2, "track", "particle", {12, 99});
    FAIL() << "no throw";
  } catch (const sph::InputError& e) {
    EXPECT_TRUE(has(e.what(), "particle 99"));
    EXPECT_TRUE(has(e.what(), "present: 12,40,7"));
  }
}

TEST(CurveScript, StepPlotSelectsRowsById) {
  auto d = sph::io::read_column_text("STEP.DAT", plot_fixtures::step_dat());
  CurvePlot p = step_plot(d, "../STEP.DAT", "time", "v", {12, 40});
  EXPECT_EQ(p.output, "step-v.png");
  const std::string g = curve_script({p}, "plotstep (geosph test): plotstep", 800, 600);
  EXPECT_TRUE(has(g, "# plotstep (geosph test): plotstep\n"));
  EXPECT_TRUE(has(g, "data1 = \"../STEP.DAT\"\n"));
  EXPECT_TRUE(has(g, "set datafile missing NaN\n"));
  EXPECT_TRUE(has(g, "set output tmp_prefix . \"step-v.png\"\n"));
  EXPECT_TRUE(has(g, "set xlabel \"time [s]\"\n"));
  EXPECT_TRUE(has(g, "set ylabel \"v [m/s]\"\n"));
  // time is column 2, id column 3, v column 10.
  EXPECT_TRUE(has(g, "data1 using (column(2)):(column(3) == 12 ? column(10) : NaN) with lines"));
  EXPECT_TRUE(has(g, "title \"toe\""));
  EXPECT_TRUE(has(g, "title \"crest\""));
  EXPECT_FALSE(has(g, "== 7 ?"));

  CurvePlot xy = step_plot(d, "STEP.DAT", "ux", "p", {});
  EXPECT_EQ(xy.output, "step-p-ux.png");
  EXPECT_THROW(step_plot(d, "STEP.DAT", "time", "sxx", {}), sph::InputError);
}

TEST(CurveScript, ForcePlotHasTwoPanelsPerGauge) {
  auto f = sph::io::read_column_text("FORCE.DAT", plot_fixtures::force_dat());
  CurvePlot p = force_plot(f, "../FORCE.DAT");
  EXPECT_EQ(p.output, "force.png");
  ASSERT_EQ(p.panels.size(), 2u);
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].label, "pile");  // named by '# gauge 1 pile', so listed first
  EXPECT_EQ(p.series[1].label, "gauge 0");
  const std::string g = curve_script({p}, "x", 800, 600);
  EXPECT_TRUE(has(g, "set multiplot layout 2,1"));
  EXPECT_TRUE(has(g, "(column(3) == 1 ? column(4) : NaN)"));  // fx
  EXPECT_TRUE(has(g, "(column(3) == 1 ? column(5) : NaN)"));  // fy
  EXPECT_TRUE(has(g, "set ylabel \"fy [N/m]\""));
  EXPECT_TRUE(has(g, "unset multiplot"));
}
