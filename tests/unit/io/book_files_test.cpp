// The book's 2.dat and 1.dat layouts (ch. 3.2.2): read as they are, completed from each other.
#include "sph/io/book_files.h"

#include <gtest/gtest.h>

#include <string>

#include "../test_support.h"
#include "sph/io/parameters_file.h"

namespace {

// A 4 x 2 water block on a floor of two rows (book order: top to bottom, left to right).
std::string book_particles(const char* wall_flags = "0 3") {
  std::string t;
  for (int j = 1; j >= 0; --j)
    for (int i = 0; i < 4; ++i)
      t += std::to_string(0.01 * (i + 0.5)) + " " + std::to_string(0.01 * (j + 0.5)) + " 0 0 1 0\n";
  for (int j = -1; j >= -2; --j)
    for (int i = -2; i < 6; ++i)
      t += std::to_string(0.01 * (i + 0.5)) + " " + std::to_string(0.01 * (j + 0.5)) + " 0 -9.8 " +
           wall_flags + "\n";
  return t;
}

}  // namespace

TEST(BookFiles, ParametersInListDirectedLayout) {
  sph::test::ScratchDir dir;
  dir.write("1.dat", book_particles());
  const std::string f = dir.write("2.dat", "24, 1\n1000.0 1.0D-3 0.0,-9.81\n200 1.0E-4 10 50\n");
  ASSERT_TRUE(sph::io::is_book_parameters(f));
  const sph::Parameters p = sph::io::read_parameters(f);  // detected
  EXPECT_TRUE(p.book_layout);
  EXPECT_EQ(p.particle_count, 24);
  EXPECT_EQ(p.mode, sph::Mode::Water);
  EXPECT_DOUBLE_EQ(p.viscosity, 1e-3);
  EXPECT_DOUBLE_EQ(p.gy, -9.81);
  EXPECT_EQ(p.steps, 200);
  EXPECT_DOUBLE_EQ(p.dt, 1e-4);
  EXPECT_EQ(p.output_every, 10);
  EXPECT_EQ(p.screen_every, 50);
  EXPECT_NEAR(p.spacing, 0.01, 1e-12);  // from 1.dat
  EXPECT_NEAR(p.smoothing_length, 0.012, 1e-12);
  ASSERT_EQ(p.tracks.size(), 2u);
  EXPECT_EQ(p.tracks[0].id, 1);   // top left
  EXPECT_EQ(p.tracks[1].id, 8);   // bottom right, the last material particle
}

TEST(BookFiles, BinghamTakesCohesionAndFrictionAsValuesElevenAndTwelve) {
  sph::test::ScratchDir dir;
  dir.write("1.dat", book_particles());
  const auto p = sph::io::read_parameters(
      dir.write("2.dat", "24 2 1800 10 0 -9.8 100 1e-4 10 10 400 0\n"));
  EXPECT_EQ(p.mode, sph::Mode::Bingham);
  EXPECT_DOUBLE_EQ(p.cohesion, 400);
  EXPECT_DOUBLE_EQ(p.friction_angle, 0);
}

TEST(BookFiles, BadValuesNameLineAndValue) {
  sph::test::ScratchDir dir;
  dir.write("1.dat", book_particles());
  const std::string f = dir.file("2.dat");
  auto read = [&](const std::string& text) { return sph::io::read_parameters(dir.write("2.dat", text)); };
  EXPECT_INPUT_ERROR(read("24 1 1000 1e-3\n0 -9.8 200\n"), f + ":2", "field 'DT'", "holds 10 values");
  EXPECT_INPUT_ERROR(read("24 1 1000 1e-3 0 -9.8 200 1e-4 10 50 7\n"), f + ":1", "value 11");
  EXPECT_INPUT_ERROR(read("24 1 1000 1e-3 0 -9.8 2.5 1e-4 10 50\n"), f + ":1", "field 'NSTEP'",
                     "not an integer");
  EXPECT_INPUT_ERROR(read("24 1 -1000 1e-3 0 -9.8 200 1e-4 10 50\n"), f, "RHO");
  EXPECT_INPUT_ERROR(read("25 1 1000 1e-3 0 -9.8 200 1e-4 10 50\n"), f + ":1", "field 'N'",
                     "holds 24");
  EXPECT_INPUT_ERROR(read("24 2 1800 10 0 -9.8 100 1e-4 10 10\n"), f, "field 'COHESION'");
  dir.write("1.dat", book_particles("0 5"));
  EXPECT_INPUT_ERROR(read("24 1 1000 1e-3 0 -9.8 200 1e-4 10 50\n"), dir.file("1.dat") + ":9",
                     "field 'pnbf'");
}

TEST(BookFiles, ParticlesHaveZeroVelocityAndCountTheUnusedAccelerations) {
  sph::test::ScratchDir dir;
  const std::string f = dir.write("1.dat", book_particles());
  ASSERT_TRUE(sph::io::is_book_particles(f));
  int acc = 0;
  const sph::ParticleSet s = sph::io::read_book_particles(f, acc);
  EXPECT_EQ(s.size(), 24);
  EXPECT_EQ(acc, 16);  // the wall lines carry ay = -9.8
  EXPECT_EQ(s.id[23], 24);
  EXPECT_EQ(s.pmat[8], 0);
  EXPECT_EQ(s.pnbf[8], 3);
  EXPECT_EQ(s.v[8].y, 0.0);
}

TEST(BookFiles, ProjectFilesAreNotTakenForBookOnes) {
  sph::test::ScratchDir dir;
  EXPECT_FALSE(sph::io::is_book_parameters(dir.write("2.dat", "24 N\n1 NNB\n")));
  EXPECT_FALSE(sph::io::is_book_particles(dir.write("1.dat", "1 0 0 0 0 1 0 0 0 0 0\n")));
}
