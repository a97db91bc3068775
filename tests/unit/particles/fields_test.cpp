// The field registry: what each mode allocates and writes, the files' headers as the formats
// document them, and the row formatting against printf's own.
#include "sph/particles/fields.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

namespace {

const sph::Mode kModes[] = {sph::Mode::Water,         sph::Mode::Bingham, sph::Mode::Elastic,
                            sph::Mode::DruckerPrager, sph::Mode::CamClay, sph::Mode::SoilWater};

template <int D>
sph::ParticleSetOf<D> make_set(sph::Mode mode, int n) {
  sph::ParticleSetOf<D> s;
  s.resize_geometry(n);
  for (int i = 0; i < n; ++i) s.id[i] = i + 1;
  s.allocate_state(mode);
  return s;
}

}  // namespace

// The headers of MOVE.MGF and STEP.DAT as docs/formats.md gives them.
TEST(Fields, HeadersOfTheSnapshotsAndTimeHistories) {
  using sph::Mode;
  EXPECT_EQ(sph::column_labels(Mode::Water, sph::kMoveFile, 2),
            " id pmat x[m] y[m] vx[m/s] vy[m/s] p[Pa] rho[kg/m3] free[-]");
  EXPECT_EQ(sph::column_labels(Mode::DruckerPrager, sph::kMoveFile, 2),
            " id pmat x[m] y[m] vx[m/s] vy[m/s] p[Pa] rho[kg/m3] sxx[Pa] syy[Pa] szz[Pa] sxy[Pa] epsp[-]");
  EXPECT_EQ(sph::column_labels(Mode::SoilWater, sph::kMoveFile, 3),
            " id pmat x[m] y[m] z[m] vx[m/s] vy[m/s] vz[m/s] p[Pa] rho[kg/m3] free[-] sxx[Pa] "
            "syy[Pa] szz[Pa] sxy[Pa] sxz[Pa] syz[Pa] epsp[-] pex[Pa]");
  EXPECT_EQ(sph::column_labels(Mode::Elastic, sph::kStepFile, 2),
            " id x[m] y[m] ux[m] uy[m] vx[m/s] vy[m/s] v[m/s] p[Pa] sxx[Pa] syy[Pa] szz[Pa] "
            "sxy[Pa] exx[-] eyy[-] exy[-] epsp[-]");
  EXPECT_EQ(sph::column_labels(Mode::Water, sph::kStepFile, 3),
            " id x[m] y[m] z[m] ux[m] uy[m] uz[m] vx[m/s] vy[m/s] vz[m/s] v[m/s] p[Pa]");
}

// Every stored column can be read back, names are unique within each file, and every column a
// mode writes reads an array the mode allocated (a column of a missing array would read past
// an empty vector).
TEST(Fields, EveryModesColumnsReadItsAllocatedArrays) {
  for (sph::Mode mode : kModes) {
    const auto s2 = make_set<2>(mode, 3);
    const auto s3 = make_set<3>(mode, 3);
    for (sph::FieldFile file : {sph::kStateFile, sph::kMoveFile, sph::kStepFile, sph::kVtkFile}) {
      std::set<std::string> names;
      for (const auto* c : sph::columns_of<2>(mode, file)) {
        EXPECT_TRUE(names.insert(c->name).second) << c->name << " twice, mode " << sph::mode_name(mode);
        const bool real = c->kind == sph::ValueKind::Real;
        if (file == sph::kStateFile) {
          EXPECT_NE(c->set, nullptr) << c->name;
        }
        if (file == sph::kMoveFile && real) {
          EXPECT_GT(c->move_digits, 0) << c->name;
        }
        if (file == sph::kStepFile && real) {
          EXPECT_GT(c->step_digits, 0) << c->name;
        }
        EXPECT_EQ(c->get(s2, 2), c->get(s2, 2)) << c->name;  // reads a real element
      }
      for (const auto* c : sph::columns_of<3>(mode, file)) EXPECT_EQ(c->get(s3, 2), c->get(s3, 2));
    }
  }
  // A water run holds no stress, a solid no pressure; only Cam-Clay its state variables.
  const auto water = make_set<2>(sph::Mode::Water, 2);
  EXPECT_TRUE(water.stress.sxx.empty());
  EXPECT_FALSE(water.has_stress());
  const auto dp = make_set<2>(sph::Mode::DruckerPrager, 2);
  EXPECT_TRUE(dp.p.empty());
  EXPECT_TRUE(dp.stress.pc.empty());
  EXPECT_TRUE(dp.stress.sxz.empty());   // 3D only
  EXPECT_EQ(make_set<2>(sph::Mode::CamClay, 2).stress.void_ratio.size(), 2u);
  EXPECT_EQ(make_set<3>(sph::Mode::Elastic, 2).stress.eyz.size(), 2u);
}

// Removing particles compacts every allocated array alike, in every mode and dimension.
TEST(Fields, RemoveCompactsEveryArrayOfTheMode) {
  for (sph::Mode mode : kModes) {
    auto s = make_set<3>(mode, 5);
    EXPECT_EQ(s.remove({0, 1, 0, 1, 0}), 2);
    sph::for_each_state_array(s, [&](const auto& a, sph::FieldGroup g, bool) {
      EXPECT_EQ(a.size(), sph::mode_holds(mode, g) ? 3u : 0u);
    });
    sph::for_each_geometry_array(s, [&](const auto& a) { EXPECT_EQ(a.size(), 3u); });
    EXPECT_EQ(s.id[2], 5);
  }
}

// A row is the text printf gives value by value: integers as %d, reals as %.Ng.
TEST(Fields, RowsAreWhatPrintfWritesValueByValue) {
  auto s = make_set<2>(sph::Mode::SoilWater, 2);
  s.id[1] = 123456;
  s.pmat[1] = 2;
  s.x[1] = {-1.23456789e-7, 98765.4321};
  s.v[1] = {0.0, -2.5e12};
  s.p[1] = 101325.123456;
  s.rho[1] = 999.99999;
  s.free_surface[1] = 1;
  s.stress.sxx[1] = -1.0 / 3.0;
  s.stress.plastic_strain[1] = 1e-300;
  s.pex[1] = -0.0;
  const auto cols = sph::columns_of<2>(sph::Mode::SoilWater, sph::kMoveFile);
  const sph::RowFormat<2> row(cols, &sph::FieldColumn<2>::move_digits);
  char buf[512];
  const int len = row.write(buf, sizeof buf, s, 1);
  std::string expect;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    char one[64];
    if (cols[k]->kind == sph::ValueKind::Real)
      std::snprintf(one, sizeof one, "%.*g", cols[k]->move_digits, cols[k]->get(s, 1));
    else
      std::snprintf(one, sizeof one, "%d", static_cast<int>(cols[k]->get(s, 1)));
    expect += (k ? " " : "") + std::string(one);
  }
  EXPECT_EQ(std::string(buf, len), expect);
  EXPECT_EQ(expect.substr(0, 31), "123456 2 -1.234568e-07 98765.43");
}
