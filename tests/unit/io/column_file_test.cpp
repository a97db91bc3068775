#include "sph/io/column_file.h"

#include <gtest/gtest.h>

#include <string>

using sph::InputError;
using sph::io::TableLayout;
using sph::io::read_column_text;
using sph::io::scan_column_text;

namespace {

const char* kMove =
    "# dlsph (geosph 0.1.0): dlsph scene.txt\n"
    "# columns: id pmat x[m] y[m] vx[m/s] vy[m/s] p[Pa] rho[kg/m3] epsp[-]\n"
    "# frame 0 step 0 time 0\n"
    "1 0 0.0 0.0 0 0 0 1000 0\n"
    "2 1 0.1 0.1 1 0 5 1000 0\n"
    "\n"
    "\n"
    "# frame 1 step 100 time 0.05\n"
    "1 0 0.0 0.0 0 0 0 1000 0\n"
    "2 1 0.2 0.1 3 4 6 1000 0.01\n";

// The message of the InputError thrown by parsing `text`, or "" if none.
std::string error_of(const std::string& text) {
  try {
    scan_column_text("T.MGF", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ColumnFile, ReadsNamesUnitsFramesAndRows) {
  auto d = read_column_text("MOVE.MGF", kMove);
  const TableLayout& t = d.table;
  EXPECT_EQ(t.provenance, "dlsph (geosph 0.1.0): dlsph scene.txt");
  EXPECT_EQ(t.header_line, 2);
  ASSERT_EQ(t.columns.size(), 9u);
  EXPECT_EQ(t.columns[2].name, "x");
  EXPECT_EQ(t.columns[2].unit, "m");
  EXPECT_EQ(t.columns[0].unit, "");
  EXPECT_EQ(t.columns[8].unit, "-");
  EXPECT_EQ(t.find("rho"), 7);
  EXPECT_EQ(t.find("sxx"), -1);
  EXPECT_EQ(t.label(7), "rho [kg/m3]");
  ASSERT_EQ(t.frames.size(), 2u);
  EXPECT_EQ(t.frames[1].number, 1);
  EXPECT_EQ(t.frames[1].step, 100);
  EXPECT_DOUBLE_EQ(t.frames[1].time, 0.05);
  EXPECT_EQ(t.frames[1].line, 8);
  EXPECT_EQ(t.frames[0].rows, 2u);
  EXPECT_EQ(t.rows, 4u);
  EXPECT_DOUBLE_EQ(d.at(3, 4), 3.0);
  EXPECT_DOUBLE_EQ(d.at(3, 8), 0.01);
}

TEST(ColumnFile, VisitorSeesEveryRowWithItsFrame) {
  std::vector<long> frame_of_row;
  std::vector<int> lines;
  scan_column_text("MOVE.MGF", kMove, [&](const TableLayout& t, const double*, int line) {
    frame_of_row.push_back(t.frames.back().number);
    lines.push_back(line);
  });
  EXPECT_EQ(frame_of_row, (std::vector<long>{0, 0, 1, 1}));
  EXPECT_EQ(lines, (std::vector<int>{4, 5, 9, 10}));
}

TEST(ColumnFile, ReadsTagsAndFilesWithoutFrames) {
  const char* step =
      "# dlsph (geosph 0.1.0): dlsph\n"
      "# columns: step time[s] id v[m/s]\n"
      "# track 12 toe of slope\n"
      "# track 40\n"
      "0 0 12 0\n0 0 40 0\n\n\n10 0.01 12 1.5\n10 0.01 40 2\n";
  auto d = read_column_text("STEP.DAT", step);
  EXPECT_TRUE(d.table.frames.empty());
  EXPECT_EQ(d.table.rows, 4u);
  ASSERT_EQ(d.table.tags.size(), 2u);
  EXPECT_EQ(d.table.tags[0].keyword, "track");
  EXPECT_EQ(d.table.tags[0].id, 12);
  EXPECT_EQ(d.table.tags[0].label, "toe of slope");
  EXPECT_EQ(d.table.tags[1].label, "");
  EXPECT_EQ(d.table.require("v"), 3u);
}

TEST(ColumnFile, MissingColumnNamesTheHeaderLine) {
  auto d = read_column_text("MOVE.MGF", kMove);
  try {
    d.table.require("sxx");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().field, "sxx");
    EXPECT_NE(std::string(e.what()).find("rho[kg/m3]"), std::string::npos);
  }
}

TEST(ColumnFile, WrongFieldCountNamesTheLine) {
  std::string text = kMove;
  text.replace(text.find("2 1 0.2 0.1 3 4 6 1000 0.01"), 27, "2 1 0.2 0.1 3 4 6 1000");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("T.MGF:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 9 fields"), std::string::npos) << e;
  EXPECT_NE(e.find("found 8"), std::string::npos) << e;
}

TEST(ColumnFile, BadNumberNamesLineAndColumn) {
  std::string text = kMove;
  text.replace(text.find("2 1 0.1 0.1 1"), 13, "2 1 0.1 abc 1");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("T.MGF:5: field 'y'"), std::string::npos) << e;
  EXPECT_NE(e.find("'abc' is not a finite number"), std::string::npos) << e;
  std::string nan = kMove;
  nan.replace(nan.find("1 0 0.0 0.0 0 0 0 1000 0\n2 1 0.2"), 9, "1 0 0.0 nan");
  EXPECT_NE(error_of(nan).find("T.MGF:9: field 'y'"), std::string::npos) << error_of(nan);
}

TEST(ColumnFile, MalformedHeaderIsReported) {
  EXPECT_NE(error_of("# columns: id x[m y[m]\n1 2 3\n").find("T.MGF:1: field 'x[m'"),
            std::string::npos);
  EXPECT_NE(error_of("# columns: id x[m] x[m]\n1 2 3\n").find("named twice"), std::string::npos);
  EXPECT_NE(error_of("# columns: id [m]\n1 2\n").find("without a name"), std::string::npos);
  EXPECT_NE(error_of("1 2 3\n# columns: a b c\n").find("T.MGF:1:"), std::string::npos);
  EXPECT_NE(error_of("# just a comment\n").find("no '# columns:' header"), std::string::npos);
  EXPECT_NE(error_of("# columns: a b\n").find("no data rows"), std::string::npos);
  EXPECT_NE(error_of("# columns: a\n# columns: b\n1\n").find("T.MGF:2:"), std::string::npos);
}

TEST(ColumnFile, FrameLayoutMustSuitGnuplotIndex) {
  // Only one blank line between frames: gnuplot would see one data set.
  std::string one_blank = kMove;
  one_blank.replace(one_blank.find("\n\n\n# frame 1"), 3, "\n\n");
  std::string e = error_of(one_blank);
  EXPECT_NE(e.find("T.MGF:7: field 'frame'"), std::string::npos) << e;
  EXPECT_NE(e.find("index"), std::string::npos) << e;

  // Two blank lines inside a frame split it.
  std::string split = kMove;
  split.replace(split.find("1 0 0.0 0.0 0 0 0 1000 0\n2 1 0.1"), 25,
                "1 0 0.0 0.0 0 0 0 1000 0\n\n\n");
  e = error_of(split);
  EXPECT_NE(e.find("T.MGF:7:"), std::string::npos) << e;  // the row after the blanks
  EXPECT_NE(e.find("inside frame 0"), std::string::npos) << e;

  // Frames out of order, a malformed marker, rows before the first frame, an empty frame.
  std::string order = kMove;
  order.replace(order.find("# frame 1"), 9, "# frame 2");
  EXPECT_NE(error_of(order).find("expected 1, found 2"), std::string::npos) << error_of(order);
  std::string marker = kMove;
  marker.replace(marker.find("step 100"), 8, "stp 100");
  EXPECT_NE(error_of(marker).find("T.MGF:8:"), std::string::npos) << error_of(marker);
  std::string before = kMove;
  before.replace(before.find("# frame 0 step 0 time 0\n"), 24, "");
  before.insert(before.find("\n\n\n") + 3, "# frame 0 step 0 time 0\n");
  EXPECT_NE(error_of(before).find("precede the first frame"), std::string::npos)
      << error_of(before);
  EXPECT_NE(error_of("# columns: a b\n# frame 0 step 0 time 0\n1 2\n\n\n"
                     "# frame 1 step 1 time 1\n")
                .find("frame 1 has no particle rows"),
            std::string::npos);
}

TEST(ColumnFile, MalformedTagIsReported) {
  const std::string e = error_of("# columns: id v\n# track toe 12\n1 2\n");
  EXPECT_NE(e.find("T.MGF:2: field 'track'"), std::string::npos) << e;
  EXPECT_NE(error_of("# columns: id v\n# track 1 a\n# track 1 b\n1 2\n").find("already named"),
            std::string::npos);
}

TEST(ColumnFile, MissingFileIsReported) {
  EXPECT_THROW(sph::io::scan_column_file("/nonexistent/MOVE.MGF"), InputError);
}
