// The shared tokenizer and its strict number conversions.
#include "sph/io/records.h"

#include <gtest/gtest.h>

#include "../test_support.h"

using sph::io::RecordFile;

TEST(Records, CommentsBlankLinesAndLineNumbers) {
  const RecordFile f("x.dat", "# header\n\n  1 2   3  # trailing\r\n\t\nfour # c\n   # only\n", false);
  ASSERT_EQ(f.records().size(), 2u);
  EXPECT_EQ(f.records()[0].line, 3);
  EXPECT_EQ(f.records()[0].tokens, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(f.records()[0].comment, " trailing");
  EXPECT_EQ(f.records()[1].line, 5);
  const RecordFile g("x.dat", "# header\n1\n  # only\n", true);
  ASSERT_EQ(g.records().size(), 3u);
  EXPECT_TRUE(g.records()[0].tokens.empty());
  EXPECT_EQ(g.records()[0].comment, " header");
  EXPECT_EQ(g.records()[2].line, 3);
}

TEST(Records, NumbersIncludingFortranExponents) {
  double v = 0;
  EXPECT_TRUE(sph::parse_double("1.0D-3", v));
  EXPECT_DOUBLE_EQ(v, 1.0e-3);
  EXPECT_TRUE(sph::parse_double("2.5d2", v));
  EXPECT_DOUBLE_EQ(v, 250.0);
  EXPECT_TRUE(sph::parse_double("-7", v));
  EXPECT_DOUBLE_EQ(v, -7.0);
  EXPECT_TRUE(sph::parse_double(".5E+1", v));
  EXPECT_DOUBLE_EQ(v, 5.0);
  for (const char* bad : {"", "nan", "NaN", "inf", "-Infinity", "1e400", "1.0x", "1,5", "--1",
                          "1.0 ", " "})
    EXPECT_FALSE(sph::parse_double(bad, v)) << "'" << bad << "'";
  long n = 0;
  EXPECT_TRUE(sph::parse_long("-42", n));
  EXPECT_EQ(n, -42);
  for (const char* bad : {"", "1.0", "1e3", "12a", "99999999999999999999999"})
    EXPECT_FALSE(sph::parse_long(bad, n)) << "'" << bad << "'";
}

TEST(Records, FieldErrorsNameFileLineAndField) {
  const RecordFile f("dir/in.dat", "1.0D-3 abc\n\nNaN inf 7.5 3\n", false);
  const auto& r = f.records();
  EXPECT_DOUBLE_EQ(f.number(r[0], 0, "dt"), 1e-3);
  EXPECT_INPUT_ERROR(f.number(r[0], 1, "rho"), "dir/in.dat:1", "field 'rho'", "'abc' is not a number");
  EXPECT_INPUT_ERROR(f.number(r[1], 0, "x"), "dir/in.dat:3", "field 'x'", "not a finite number");
  EXPECT_INPUT_ERROR(f.number(r[1], 1, "y"), "dir/in.dat:3", "field 'y'", "not a finite number");
  EXPECT_INPUT_ERROR(f.number(r[1], 9, "vx"), "dir/in.dat:3", "field 'vx'", "missing");
  EXPECT_INPUT_ERROR(f.integer(r[1], 2, "N"), "dir/in.dat:3", "field 'N'", "not an integer");
  EXPECT_EQ(f.integer(r[1], 3, "N"), 3);
  EXPECT_INPUT_ERROR(f.require_fields(r[0], 3, "a b c"), "dir/in.dat:1", "expected 3 fields");
  EXPECT_INPUT_ERROR(RecordFile("/nonexistent/geosph/file.dat"), "/nonexistent/geosph/file.dat",
                     "cannot open");
}
