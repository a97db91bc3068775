// The state file (FC.DAT and restart): exact round trip for every mode's fields, and
// rejection of bad content.
#include "sph/io/state_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"

namespace {

// A set whose values use all 17 significant digits, as a restart holds after many steps.
sph::ParticleSet state(sph::Mode mode, int n) {
  sph::ParticleSet s;
  s.resize_geometry(n);
  s.allocate_state(mode);
  for (int i = 0; i < n; ++i) {
    const double a = 0.1 + i / 3.0;
    s.id[i] = i + 1;
    s.pmat[i] = i % 3 == 0 ? 0 : 1;
    s.pnbf[i] = i % 4;
    s.layer[i] = i % 3 == 0 ? i % 2 : 0;
    s.gauge[i] = i % 3 == 0 ? 1 : 0;
    s.x[i] = {std::sqrt(a), -a / 7.0};
    s.v[i] = {std::sin(a), std::cos(a) * 1e-7};
    s.normal[i] = {std::cos(a), std::sin(a)};
    s.x0[i] = {a / 11.0, std::exp(-a)};
    s.m[i] = 0.0250000001 * (1 + a / 1e5);
    s.rho[i] = 1000.0 + a / 3.0;
    if (sph::is_hydrodynamic(mode)) {
      s.p[i] = 9.8 * 1000 * a / 9.0;
      s.free_surface[i] = i % 2;
    } else {
      s.stress.sxx[i] = -a * 1e4 / 3;
      s.stress.syy[i] = -a * 2e4 / 7;
      s.stress.szz[i] = -a * 1e4 / 9;
      s.stress.sxy[i] = a / 13;
      s.stress.exx[i] = 1e-5 / (a + 1);
      s.stress.eyy[i] = -1e-5 / (a + 3);
      s.stress.exy[i] = 1e-6 * a / 17;
      s.stress.plastic_strain[i] = a / 19;
      if (mode == sph::Mode::CamClay) {
        s.stress.pc[i] = 1e5 * (1 + a / 23);
        s.stress.void_ratio[i] = 1.0 + a / 29;
      }
    }
  }
  return s;
}

void expect_equal(const sph::ParticleSet& a, const sph::ParticleSet& b, sph::Mode mode) {
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.id[i], b.id[i]);
    EXPECT_EQ(a.pmat[i], b.pmat[i]);
    EXPECT_EQ(a.pnbf[i], b.pnbf[i]);
    EXPECT_EQ(a.layer[i], b.layer[i]);
    EXPECT_EQ(a.gauge[i], b.gauge[i]);
    EXPECT_EQ(a.x[i].x, b.x[i].x);
    EXPECT_EQ(a.x[i].y, b.x[i].y);
    EXPECT_EQ(a.v[i].x, b.v[i].x);
    EXPECT_EQ(a.v[i].y, b.v[i].y);
    EXPECT_EQ(a.normal[i].x, b.normal[i].x);
    EXPECT_EQ(a.normal[i].y, b.normal[i].y);
    EXPECT_EQ(a.x0[i].x, b.x0[i].x);
    EXPECT_EQ(a.x0[i].y, b.x0[i].y);
    EXPECT_EQ(a.m[i], b.m[i]);
    EXPECT_EQ(a.rho[i], b.rho[i]);
    if (sph::is_hydrodynamic(mode)) {
      EXPECT_EQ(a.p[i], b.p[i]);
      EXPECT_EQ(a.free_surface[i], b.free_surface[i]);
    } else {
      EXPECT_EQ(a.stress.sxx[i], b.stress.sxx[i]);
      EXPECT_EQ(a.stress.syy[i], b.stress.syy[i]);
      EXPECT_EQ(a.stress.szz[i], b.stress.szz[i]);
      EXPECT_EQ(a.stress.sxy[i], b.stress.sxy[i]);
      EXPECT_EQ(a.stress.exx[i], b.stress.exx[i]);
      EXPECT_EQ(a.stress.eyy[i], b.stress.eyy[i]);
      EXPECT_EQ(a.stress.exy[i], b.stress.exy[i]);
      EXPECT_EQ(a.stress.plastic_strain[i], b.stress.plastic_strain[i]);
      if (mode == sph::Mode::CamClay) {
        EXPECT_EQ(a.stress.pc[i], b.stress.pc[i]);
        EXPECT_EQ(a.stress.void_ratio[i], b.stress.void_ratio[i]);
      }
    }
  }
}

}  // namespace

TEST(StateFile, ExactRoundTripEveryMode) {
  sph::test::ScratchDir dir;
  for (sph::Mode mode : {sph::Mode::Water, sph::Mode::Bingham, sph::Mode::Elastic,
                         sph::Mode::DruckerPrager, sph::Mode::CamClay}) {
    const sph::ParticleSet s = state(mode, 12);
    sph::io::StateHeader h;
    h.step = 12345;
    h.time = 0.1 + 12345 * 5e-4 / 3.0;
    sph::io::write_state(dir.file("FC.DAT"), s, mode, h, "test");
    sph::io::StateHeader r{};
    const sph::ParticleSet back = sph::io::read_state(dir.file("FC.DAT"), mode, 12, r);
    EXPECT_EQ(r.step, h.step);
    EXPECT_EQ(r.time, h.time);  // a restart continues at exactly the same time
    expect_equal(s, back, mode);
    EXPECT_EQ(back.has_pressure(), sph::is_hydrodynamic(mode));
    EXPECT_EQ(back.has_stress(), !sph::is_hydrodynamic(mode));
  }
}

TEST(StateFile, BadContentNamesFileLineAndField) {
  sph::test::ScratchDir dir;
  const std::string f = dir.file("FC.DAT");
  const sph::Mode water = sph::Mode::Water;
  sph::io::write_state(f, state(water, 3), water, sph::io::StateHeader{}, "test");
  sph::io::StateHeader h;
  // Wrong particle count.
  EXPECT_INPUT_ERROR(sph::io::read_state(f, water, 4, h), f, "field 'N'", "2.dat says N = 4");
  // Wrong mode.
  EXPECT_INPUT_ERROR(sph::io::read_state(f, sph::Mode::Elastic, 3, h), f + ":2", "field 'mode'");
  const std::string head =
      "# p\n# state: step 0 time 0 mode NNB=1 particles 2\n"
      "# columns: id pmat pnbf layer gauge x y vx vy nx ny x0 y0 m rho p free\n";
  const std::string good = "1 1 0 0 0 0.1 0.2 0 0 0 0 0.1 0.2 0.025 1000 0 0\n";
  auto read = [&](const std::string& body) {
    dir.write("FC.DAT", head + good + body);
    sph::io::StateHeader hh;
    return sph::io::read_state(f, water, 2, hh);
  };
  EXPECT_NO_THROW(read("2 1 0 0 0 0.1 0.3 0 0 0 0 0.1 0.3 0.025 1000 0 0\n"));
  EXPECT_INPUT_ERROR(read("2 1 0 0 0 0.1 0.3 0 0 0 0 0.1 0.3 0.025 -1000 0 0\n"), f + ":5",
                     "field 'rho'", "positive");
  EXPECT_INPUT_ERROR(read("2 1 0 0 0 0.1 nan 0 0 0 0 0.1 0.3 0.025 1000 0 0\n"), f + ":5",
                     "field 'y'", "finite");
  EXPECT_INPUT_ERROR(read("2 1 0 0 0 0.1 0.3 0 0 0 0 0.1 0.3 0.025 1000 1..0 0\n"), f + ":5",
                     "field 'p'", "not a number");
  EXPECT_INPUT_ERROR(read("2 1 0 0 0 0.1 0.3 0 0 0 0 0.1 0.3 0.025 1000 0\n"), f + ":5",
                     "expected 17 fields");
  EXPECT_INPUT_ERROR(read("2 1 0 0 0 0.1 0.3 0 0 0 0 0.1 0.3 0 1000 0 0\n"), f + ":5",
                     "field 'm'");
  EXPECT_INPUT_ERROR(read("3 1 0 0 0 0.1 0.3 0 0 0 0 0.1 0.3 0.025 1000 0 0\n"), f + ":5",
                     "field 'id'");
  // Missing headers and columns.
  dir.write("FC.DAT", std::string("# columns: id\n") + good);
  EXPECT_INPUT_ERROR(sph::io::read_state(f, water, 1, h), f, "state");
  dir.write("FC.DAT", "# state: step 0 time 0 mode NNB=1 particles 1\n"
                      "# columns: id pmat pnbf layer gauge x y vx vy nx ny x0 y0 m rho free\n" +
                          std::string("1 1 0 0 0 0.1 0.2 0 0 0 0 0.1 0.2 0.025 1000 0\n"));
  EXPECT_INPUT_ERROR(sph::io::read_state(f, water, 1, h), f, "field 'p'", "column missing");
}
