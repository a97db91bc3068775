// The parameter table (sph/config/parameters) against its documentation: every 2.dat field
// has its row in docs/formats.md, with the scene keyword beside it.
#include <gtest/gtest.h>

#include <fstream>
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

}  // namespace
