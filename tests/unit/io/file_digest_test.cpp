// The '# from:' record of what a file was made from, and the check against the inputs.
#include "sph/io/file_digest.h"

#include <gtest/gtest.h>

#include "../test_support.h"

TEST(FileDigest, KnownCrcAndRoundTrip) {
  sph::test::ScratchDir dir;
  const auto d = sph::io::digest_of(dir.write("a.txt", "123456789"), "a.txt");
  EXPECT_EQ(d.size, 9u);
  EXPECT_EQ(d.crc, 0xcbf43926u);  // the CRC-32 check value
  const std::string text = sph::io::digest_text({d, d});
  EXPECT_EQ(text, "a.txt 9 0xcbf43926 a.txt 9 0xcbf43926");
  const auto back = sph::io::parse_digests(text, "f", 1);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].crc, d.crc);
  EXPECT_EQ(back[1].size, d.size);
  EXPECT_INPUT_ERROR(sph::io::parse_digests("a.txt 9", "f", 3), "f:3", "field 'from'");
  EXPECT_INPUT_ERROR(sph::io::parse_digests("a.txt nine 0x1", "f", 3), "f:3", "bad size");
}

TEST(FileDigest, ChangedInputIsRefusedMissingOneIsNot) {
  sph::test::ScratchDir dir;
  const auto d = sph::io::digest_of(dir.write("1.dat", "one"), "1.dat");
  EXPECT_NO_THROW(sph::io::check_made_from("FC.DAT", {d}, dir.file(""), "run fc again"));
  dir.write("1.dat", "two");
  EXPECT_INPUT_ERROR(sph::io::check_made_from("FC.DAT", {d}, dir.file(""), "run fc again"),
                     "FC.DAT", "another 1.dat", "run fc again");
  sph::io::FileDigest gone = d;
  gone.name = "absent.dat";
  EXPECT_NO_THROW(sph::io::check_made_from("FC.DAT", {gone}, dir.file(""), "run fc again"));
}

TEST(FileDigest, RecordedSourcesReadTheFromLine) {
  sph::test::ScratchDir dir;
  EXPECT_TRUE(sph::io::recorded_sources(dir.write("x", "1 2\n# note\n")).empty());
  const auto r = sph::io::recorded_sources(dir.write("y", "1 2\n# from: s.txt 5 0x0000000a\n"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "s.txt");
  EXPECT_EQ(r[0].crc, 10u);
}
