// 2.dat round trip for every mode and rejection of bad lines.
#include "sph/io/parameters_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../test_support.h"
#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"

namespace {

// Distinct values (representable in the 10 digits written) for every field of the mode.
sph::Parameters distinct(sph::Mode mode) {
  sph::Parameters p;
  p.mode = mode;
  p.particle_count = 1538;
  p.tracks = {{800, "toe"}, {1, "top"}};
  p.gauges = {"left wall", "gate"};
  int k = 0;
  for (const sph::ParameterField& f : sph::parameter_table()) {
    ++k;
    if (!sph::field_applies(f, mode)) continue;
    switch (f.kind) {
      case sph::FieldKind::Real: break;
      case sph::FieldKind::Integer: *f.integer(p) = 7 + k; break;
      case sph::FieldKind::Text: *f.text(p) = "gauss"; break;
    }
  }
  // Physically consistent reals (check_parameters runs on reading).
  p.density = 1850.5;
  p.viscosity = 1.7e-3;
  p.gx = 0.25;
  p.gy = -9.81;
  p.dt = 5e-4;
  p.spacing = 0.005;
  p.smoothing_length = 0.0065;
  p.free_surface_beta = 0.85;
  p.xsph = 0.3;
  p.noslip_beta_max = 2.5;
  p.ppe_tolerance = 1e-8;
  p.ppe_divergence = 0;
  p.shift_velocity = 0;
  p.gradient_correction = 1;
  p.ppe_alpha = 0.5;
  p.cohesion = 1200.0;
  p.friction_angle = 31.5;
  p.eta_max = 1e9;
  p.young = 2.5e7;
  p.poisson = 0.33;
  p.av_alpha = 0.5;
  p.av_beta = 0.75;
  p.av_eps = 0.02;
  p.artificial_stress = 0.1;
  p.k0 = 0.45;
  p.continuity = 2;
  p.substep = 0;
  p.outflow = 1;
  p.stop_on_warning = 1;
  p.dimension = 2;  // 3 is a water-only key (ThreeDimensionalWaterRoundTrips)
  p.vtk = 1;
  p.scheme = "weakly-compressible";
  p.wall_stress = "extrapolated";
  p.stress_divergence = "corrected";
  p.ppe_solver = "amg";
  p.viscous_solver = "amg";
  p.amg_reuse = 7;
  p.viscous_form = "central";
  p.wall_viscosity = "material";
  p.viscous_split = "strang";
  p.sound_speed = 31.25;
  p.tait_gamma = 6.5;
  p.density_diffusion = 0.125;
  p.artificial_viscosity = 0.015;
  p.dilatancy_angle = 5.0;
  p.tension_cutoff = 10.0;
  p.mcc_lambda = 0.25;
  p.mcc_kappa = 0.04;
  p.mcc_e0 = 1.1;
  p.mcc_M = 1.3;
  p.mcc_p0 = 2e5;
  p.mcc_ocr = 1.5;
  return p;
}

const char* kWaterHead = "1538 N\n1 NNB\n1000 RHO\n100 NSTEP\n1e-3 DT\n0.005 DX\n";

}  // namespace

TEST(ParametersFile, RoundTripEveryMode) {
  sph::test::ScratchDir dir;
  for (sph::Mode mode : {sph::Mode::Water, sph::Mode::Bingham, sph::Mode::Elastic,
                         sph::Mode::DruckerPrager, sph::Mode::CamClay}) {
    sph::Parameters p = distinct(mode);
    ASSERT_TRUE(sph::check_parameters(p).empty()) << sph::mode_name(mode);
    sph::io::write_parameters(dir.file("2.dat"), p, "test");
    sph::Parameters r = sph::io::read_parameters(dir.file("2.dat"));
    EXPECT_EQ(r.mode, mode);
    EXPECT_EQ(r.particle_count, p.particle_count);
    for (const sph::ParameterField& f : sph::parameter_table()) {
      if (!sph::field_applies(f, mode)) continue;
      switch (f.kind) {
        case sph::FieldKind::Real: EXPECT_EQ(*f.real(r), *f.real(p)) << f.key; break;
        case sph::FieldKind::Integer: EXPECT_EQ(*f.integer(r), *f.integer(p)) << f.key; break;
        case sph::FieldKind::Text: EXPECT_EQ(*f.text(r), *f.text(p)) << f.key; break;
      }
    }
    ASSERT_EQ(r.tracks.size(), 2u);
    EXPECT_EQ(r.tracks[0].id, 800);
    EXPECT_EQ(r.tracks[0].label, "toe");
    EXPECT_EQ(r.tracks[1].id, 1);
    EXPECT_EQ(r.gauges, p.gauges);
  }
}

TEST(ParametersFile, ThreeDimensionalWaterRoundTrips) {
  sph::test::ScratchDir dir;
  sph::Parameters p = distinct(sph::Mode::Water);
  p.dimension = 3;
  p.gy = 0.0;
  p.gz = -9.81;
  p.gauges.clear();
  ASSERT_TRUE(sph::check_parameters(p).empty());
  sph::io::write_parameters(dir.file("2.dat"), p, "test");
  const sph::Parameters r = sph::io::read_parameters(dir.file("2.dat"));
  EXPECT_EQ(r.dimension, 3);
  EXPECT_EQ(r.gz, -9.81);
  // Every mode runs in 3D: the projection scheme, Bingham soil and the elasto-plastic laws.
  p.scheme = "projection";
  EXPECT_TRUE(sph::check_parameters(p).empty());
  p.mode = sph::Mode::Bingham;
  EXPECT_TRUE(sph::check_parameters(p).empty());
  p.mode = sph::Mode::Elastic;
  p.young = 1e6;
  p.poisson = 0.3;
  const auto problems = sph::check_parameters(p);
  EXPECT_TRUE(problems.empty()) << problems[0];
}

TEST(ParametersFile, AnAccelerationRecordRoundTripsToTheLastDigit) {
  sph::test::ScratchDir dir;
  sph::Parameters p = distinct(sph::Mode::Bingham);
  p.shake_amplitude = 0.0;
  p.shake_record_t = {0.0, 0.01, 0.025, 1.0 / 3.0};
  p.shake_record_a = {0.0, -1.2345678901234567, 3e-9, 2.5};
  ASSERT_TRUE(sph::check_parameters(p).empty());
  sph::io::write_parameters(dir.file("2.dat"), p, "test");
  const sph::Parameters r = sph::io::read_parameters(dir.file("2.dat"));
  EXPECT_EQ(r.shake_record_t, p.shake_record_t);
  EXPECT_EQ(r.shake_record_a, p.shake_record_a);
  EXPECT_EQ(r.tracks.size(), p.tracks.size());
  // Times that do not increase, or a sine beside the record, are refused.
  p.shake_record_t[2] = 0.01;
  std::string all;
  for (const auto& m : sph::check_parameters(p)) all += m + "\n";
  EXPECT_NE(all.find("SHAKE:"), std::string::npos) << all;
  p.shake_record_t[2] = 0.025;
  p.shake_amplitude = 1.0;
  all.clear();
  for (const auto& m : sph::check_parameters(p)) all += m + "\n";
  EXPECT_NE(all.find("SHAKEA:"), std::string::npos) << all;
}

TEST(ParametersFile, SoilLayersRoundTripAndBadRowsAreRefused) {
  // A soil-water scene with two soil layers, the upper one of its own porosity and permeability.
  const std::string text =
      "mode soil-water\ndensity 1000\nsoil_density 2650\nporosity 0.4\npermeability 1e-3\n"
      "young 1e6\npoisson 0.3\nspacing 0.02\nsteps 1\ndt 1e-4\ngravity 0 -9.81\n"
      "boundary box layers 3\n 0 0.4\n 0 0\n 0.2 0\n 0.2 0.4\nend\n"
      "material 1 water\n 0 0\n 0.2 0\n 0.2 0.2\n 0 0.2\nend\n"
      "material 2 sand\n 0 0\n 0.2 0\n 0.2 0.1\n 0 0.1\nend\n"
      "material 3 silt porosity 0.45 permeability 1.2345678901234567e-6\n 0 0.1\n 0.2 0.1\n 0.2 0.2\n 0 0.2\nend\n"
      "material 4 clay porosity 0.55\n 0 0.2\n 0.2 0.2\n 0.2 0.26\n 0 0.26\nend\n";
  const sph::Parameters p = sph::geometry::discretize(sph::io::parse_scene("t", text)).params;
  ASSERT_EQ(p.soil_materials.size(), 2u);
  EXPECT_EQ(p.permeability_of(2), 1e-3);
  EXPECT_EQ(p.porosity_of(2), 0.4);
  EXPECT_EQ(p.permeability_of(3), 1.2345678901234567e-6);
  EXPECT_EQ(p.porosity_of(3), 0.45);
  EXPECT_EQ(p.porosity_of(4), 0.55);
  EXPECT_EQ(p.permeability_of(4), 1e-3);   // the global k
  sph::test::ScratchDir dir;
  sph::io::write_parameters(dir.file("2.dat"), p, "test");
  const sph::Parameters r = sph::io::read_parameters(dir.file("2.dat"));
  ASSERT_EQ(r.soil_materials.size(), 2u);
  for (int m : {2, 3, 4}) {
    EXPECT_EQ(r.porosity_of(m), p.porosity_of(m)) << m;
    EXPECT_EQ(r.permeability_of(m), p.permeability_of(m)) << m;
  }
  // A row without its k, a count beyond the rows, a row for the water, a porosity out of range.
  std::ifstream in(dir.file("2.dat"));
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string row = "3                  SOIL      0.45000000000000001 1.2345678901234567e-06\n";
  ASSERT_NE(all.find(row), std::string::npos) << all;
  auto with = [&](const std::string& instead) {
    std::string t = all;
    t.replace(t.find(row), row.size(), instead);
    return dir.write("bad.dat", t);
  };
  const std::string bad = dir.file("bad.dat");
  EXPECT_INPUT_ERROR(sph::io::read_parameters(with("3 SOIL 0.45\n")), bad, "expected 4 fields", "'M SOIL n k'");
  EXPECT_INPUT_ERROR(sph::io::read_parameters(with("")), bad, "field 'SOIL'", "NSOIL says 2 rows");
  EXPECT_INPUT_ERROR(sph::io::read_parameters(with("1 SOIL 0.4 1e-3\n")), bad, "SOIL", "1 is the water");
  EXPECT_INPUT_ERROR(sph::io::read_parameters(with("3 SOIL 0.99 1e-3\n")), bad, "SOIL", "[0.02, 0.98]");
}

TEST(ParametersFile, DefaultsForOmittedFieldsAndFortranNumbers) {
  sph::test::ScratchDir dir;
  const auto p = sph::io::read_parameters(
      dir.write("2.dat", std::string(kWaterHead) + "1.7D-3 ETA viscosity [Pa s]\n1538 END\n"));
  EXPECT_DOUBLE_EQ(p.viscosity, 1.7e-3);
  EXPECT_DOUBLE_EQ(p.free_surface_beta, sph::Parameters{}.free_surface_beta);
  EXPECT_EQ(p.kernel, "bspline");
  EXPECT_TRUE(p.tracks.empty());
}

TEST(ParametersFile, BadLinesNameFileLineAndField) {
  sph::test::ScratchDir dir;
  const std::string f = dir.file("2.dat");
  auto read = [&](const std::string& text) { return sph::io::read_parameters(dir.write("2.dat", text)); };
  const std::string head = kWaterHead;  // lines 1-6
  EXPECT_INPUT_ERROR(read(head + "1.0 FOO\n"), f + ":7", "field 'FOO'", "unknown parameter");
  EXPECT_INPUT_ERROR(read(head + "1e5 E\n"), f + ":7", "field 'E'", "does not apply");
  EXPECT_INPUT_ERROR(read(head + "0.3x ETA\n"), f + ":7", "field 'ETA'", "not a number");
  EXPECT_INPUT_ERROR(read(head + "nan ETA\n"), f + ":7", "field 'ETA'", "finite");
  EXPECT_INPUT_ERROR(read(head + "2e-3 DT\n"), f + ":7", "field 'DT'", "given twice");
  EXPECT_INPUT_ERROR(read(head + "0.5\n"), f + ":7", "expected 'value NAME");
  EXPECT_INPUT_ERROR(read(head + "1.5 NOUT\n"), f + ":7", "field 'NOUT'", "not an integer");
  EXPECT_INPUT_ERROR(read("0 N\n1 NNB\n"), f + ":1", "field 'N'");
  EXPECT_INPUT_ERROR(read("10 N\n4 EP\n"), f + ":2", "field 'EP'", "unknown mode");
  EXPECT_INPUT_ERROR(read("10 NNB\n1 N\n"), f + ":1", "field 'N'");
  // Missing required field (no line: the file as a whole).
  EXPECT_INPUT_ERROR(read("1538 N\n1 NNB\n1000 RHO\n100 NSTEP\n1e-3 DT\n"), f, "field 'DX'",
                     "missing");
  // Bad values found by the physical checks.
  EXPECT_INPUT_ERROR(read(head + "-1 ETA\n1538 END\n"), f, "ETA");
  EXPECT_INPUT_ERROR(read(head + "'quintic' KERNEL\n1538 END\n"), f, "KERNEL", "unknown kernel");
  // Tracks and gauges.
  EXPECT_INPUT_ERROR(read(head + "2 NTRACK\n5 TRACK a\n"), f, "field 'TRACK'", "file ends");
  EXPECT_INPUT_ERROR(read(head + "1 NTRACK\n5000 TRACK a\n1538 END\n"), f, "TRACK", "is not a particle");
  EXPECT_INPUT_ERROR(read(head + "0 NTRACK\n1 NGAUGE\n2 GAUGE g\n"), f + ":9", "field 'GAUGE'");
  EXPECT_INPUT_ERROR(read(head + "0 NTRACK\n0 NGAUGE\n1 RHO\n"), f + ":9", "unexpected line");
}

// A keyed 2.dat ends with "N END": a file cut short, with the tracks or gauges missing, is
// refused instead of read without them.
TEST(ParametersFile, TruncationIsDetectedByTheEndLine) {
  sph::test::ScratchDir dir;
  const std::string f = dir.file("2.dat");
  sph::Parameters p = distinct(sph::Mode::Water);
  sph::io::write_parameters(f, p, "test");
  std::ifstream in(f);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  in.close();
  ASSERT_GT(lines.size(), 4u);
  for (std::size_t keep : {lines.size() / 2, lines.size() - 2}) {
    std::string text;
    for (std::size_t k = 0; k < keep; ++k) text += lines[k] + "\n";
    EXPECT_INPUT_ERROR(sph::io::read_parameters(dir.write("2.dat", text)), f, "field 'END'",
                       "cut short");
  }
  const std::string head = kWaterHead;
  EXPECT_INPUT_ERROR(sph::io::read_parameters(dir.write("2.dat", head + "1537 END\n")), f + ":7",
                     "field 'END'", "particle count");
  EXPECT_INPUT_ERROR(sph::io::read_parameters(dir.write("2.dat", head + "1538 END\n1 NTRACK\n")),
                     f + ":8", "after END");
  EXPECT_NO_THROW(sph::io::read_parameters(dir.write("2.dat", head + "1538 END\n# a comment\n")));
}
