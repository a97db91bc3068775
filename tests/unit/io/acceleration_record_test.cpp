// A recorded base acceleration: rows "t a", scaled, with each bad row named by file and line.
#include "sph/io/acceleration_record.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sph/core/error.h"
#include "../test_support.h"

namespace {
std::string write(sph::test::ScratchDir& dir, const std::string& text) {
  const std::string f = dir.file("rec.txt");
  std::ofstream(f) << text;
  return f;
}
std::string error_of(const std::string& path) {
  try {
    sph::io::read_acceleration_record(path);
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(AccelerationRecord, ReadsScaledRowsAndSkipsComments) {
  sph::test::ScratchDir dir;
  const auto rec = sph::io::read_acceleration_record(
      write(dir, "# an accelerogram in g\n0 0\n0.01 0.5  # a peak\n0.02 -0.25\n"), 9.81);
  ASSERT_EQ(rec.t.size(), 3u);
  EXPECT_EQ(rec.t[1], 0.01);
  EXPECT_DOUBLE_EQ(rec.a[1], 0.5 * 9.81);
  EXPECT_DOUBLE_EQ(rec.a[2], -0.25 * 9.81);
}

TEST(AccelerationRecord, BadRowsNameTheLine) {
  sph::test::ScratchDir dir;
  EXPECT_NE(error_of(write(dir, "0 0\n0.1 1\n0.1 2\n")).find("rec.txt:3"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "0 0\n0.1 1 7\n")).find("rec.txt:2"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "0 0\n0.1 nan\n")).find("rec.txt:2"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "-1 0\n0.1 1\n")).find("rec.txt:1"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "0 0\n")).find("two rows"), std::string::npos);
  EXPECT_NE(error_of(dir.file("missing.txt")).find("missing.txt"), std::string::npos);
}
