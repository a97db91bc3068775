// The parameter table (sph/config/parameters) against its documentation: every 2.dat field
// has its row in docs/formats.md, with the scene keyword beside it.
#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "sph/config/parameters.h"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// check_parameters names `key` for none of the values `ok` of a field and for each of `bad`.
void expect_range(sph::Parameters p, double sph::Parameters::*field, const char* key,
                  std::initializer_list<double> ok, std::initializer_list<double> bad) {
  auto named = [&](double v) {
    p.*field = v;
    for (const auto& m : sph::check_parameters(p))
      if (m.find(key) != std::string::npos) return true;
    return false;
  };
  for (double v : ok) EXPECT_FALSE(named(v)) << key << " " << v;
  for (double v : bad) EXPECT_TRUE(named(v)) << key << " " << v;
}

TEST(ParameterTable, EveryFieldHasItsRowInFormatsDoc) {
  const std::string doc = read_text(GEOSPH_SOURCE_DIR "/docs/formats.md");
  ASSERT_FALSE(doc.empty());
  for (const sph::ParameterField& f : sph::parameter_table()) {
    const std::string scene = *f.scene_key ? std::string("`") + f.scene_key + "`" : "`-`";
    const std::string row = std::string("| `") + f.key + "` | " + scene + " |";
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/formats.md has no row " << row;
  }
}

TEST(ParameterTable, KeysAreUnique) {
  const auto& t = sph::parameter_table();
  for (std::size_t a = 0; a < t.size(); ++a)
    for (std::size_t b = a + 1; b < t.size(); ++b) EXPECT_STRNE(t[a].key, t[b].key);
}

// A multigrid hierarchy serves at least one solve: AMGREUSE below 1 is refused by name.
TEST(ParameterTable, AmgReuseBelowOneIsRefused) {
  sph::Parameters p;
  p.mode = sph::Mode::Water;
  std::string all;
  for (const auto& m : sph::check_parameters(p)) all += m + "\n";
  EXPECT_EQ(all.find("AMGREUSE"), std::string::npos) << all;
  p.amg_reuse = 0;
  all.clear();
  for (const auto& m : sph::check_parameters(p)) all += m + "\n";
  EXPECT_NE(all.find("AMGREUSE"), std::string::npos) << all;
}

// FSDIVR and FSALONE not given (-1), by mode: the position-divergence criterion in 2D for
// water with the projection scheme and for Bingham soil, the criterion of a particle alone at
// a wall for that water only (a Bingham particle flagged free loses its strength); off with
// the weakly compressible scheme and in 3D. A given value stands in every mode; values outside
// [0, NDIM) other than -1 are refused by name.
TEST(ParameterTable, FreeSurfaceCriteriaDefaultByMode) {
  struct Case {
    sph::Mode mode;
    const char* scheme;
    int dimension;
    double divr, alone;
  };
  const Case cases[] = {{sph::Mode::Water, "projection", 2, sph::kDefaultFreeSurfaceDivr2, sph::kDefaultFreeSurfaceAlone2},
                        {sph::Mode::Water, "weakly-compressible", 2, 0.0, 0.0},
                        {sph::Mode::Water, "projection", 3, 0.0, 0.0},
                        {sph::Mode::Bingham, "projection", 2, sph::kDefaultFreeSurfaceDivr2, 0.0},
                        {sph::Mode::Bingham, "projection", 3, 0.0, 0.0}};
  for (const Case& c : cases) {
    sph::Parameters p;
    EXPECT_EQ(p.free_surface_divr, -1.0);
    EXPECT_EQ(p.free_surface_alone, -1.0);
    p.mode = c.mode;
    p.scheme = c.scheme;
    p.dimension = c.dimension;
    EXPECT_EQ(sph::free_surface_divr_of(p), c.divr) << c.scheme << " " << c.dimension;
    EXPECT_EQ(sph::free_surface_alone_of(p), c.alone) << c.scheme << " " << c.dimension;
    p.free_surface_divr = 1.2;
    p.free_surface_alone = 0.3;
    EXPECT_EQ(sph::free_surface_divr_of(p), 1.2);
    EXPECT_EQ(sph::free_surface_alone_of(p), 0.3);
  }
  sph::Parameters p;
  p.mode = sph::Mode::Water;
  expect_range(p, &sph::Parameters::free_surface_divr, "FSDIVR", {-1.0, 0.0, 1.5}, {-0.5, 2.0});
  expect_range(p, &sph::Parameters::free_surface_alone, "FSALONE", {-1.0, 0.0, 0.5, 1.9}, {-0.5, 2.0});
}

// FSDEPTH not given (-1): half a spacing for 3D Bingham soil, 0 (the book's p = 0) otherwise;
// a given value stands; values outside [0, 2] other than -1 are refused by name.
TEST(ParameterTable, FreeSurfaceDepthDefaultsByMode) {
  sph::Parameters p;
  p.mode = sph::Mode::Bingham;
  EXPECT_EQ(p.free_surface_depth, -1.0);
  EXPECT_EQ(sph::free_surface_depth_of(p), 0.0);
  p.dimension = 3;
  EXPECT_EQ(sph::free_surface_depth_of(p), sph::kDefaultFreeSurfaceDepth3);
  p.mode = sph::Mode::Water;
  EXPECT_EQ(sph::free_surface_depth_of(p), 0.0);
  p.free_surface_depth = 0.5;
  EXPECT_EQ(sph::free_surface_depth_of(p), 0.5);
  p.mode = sph::Mode::Bingham;
  p.free_surface_depth = 0.0;
  EXPECT_EQ(sph::free_surface_depth_of(p), 0.0);
  expect_range(p, &sph::Parameters::free_surface_depth, "FSDEPTH", {-1.0, 0.0, 0.5, 2.0}, {-0.5, 2.5});
}

}  // namespace
