// VTK XML series: the .vtu files are read back by hand (no VTK library in the build): the
// inline base64 arrays are decoded (UInt32 byte count, then little-endian values) and compared
// exactly with the particle set; the .pvd must list every frame with its time.
#include "sph/output/vtk_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../test_support.h"

namespace {

using sph::test::Contains;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string decode_base64(const std::string& text) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else if (c == '=') break;
    else { ADD_FAILURE() << "bad base64 character '" << c << "'"; return out; }
    acc = acc << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>(acc >> bits & 0xffu));
    }
  }
  return out;
}

std::uint64_t little_endian(const std::string& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = v << 8 | static_cast<unsigned char>(b[at + k]);
  return v;
}

// The values of the DataArray `name` (header checked and stripped); "" if absent.
std::string array_bytes(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return "";
  const std::size_t open = xml.find('>', at);
  const std::size_t close = xml.find("</DataArray>", open);
  std::string text = xml.substr(open + 1, close - open - 1);
  const std::size_t b = text.find_first_not_of(" \n");
  const std::size_t e = text.find_last_not_of(" \n");
  const std::string raw = decode_base64(text.substr(b, e - b + 1));
  EXPECT_GE(raw.size(), 4u) << name;
  if (raw.size() < 4) return "";
  EXPECT_EQ(little_endian(raw, 0, 4), raw.size() - 4) << "UInt32 byte count of " << name;
  return raw.substr(4);
}

std::vector<double> doubles(const std::string& xml, const std::string& name) {
  const std::string b = array_bytes(xml, name);
  EXPECT_EQ(b.size() % 8, 0u) << name;
  std::vector<double> out(b.size() / 8);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint64_t u = little_endian(b, 8 * i, 8);
    std::memcpy(&out[i], &u, 8);
  }
  return out;
}

std::vector<std::int64_t> ints(const std::string& xml, const std::string& name, int width) {
  const std::string b = array_bytes(xml, name);
  EXPECT_EQ(b.size() % width, 0u) << name;
  std::vector<std::int64_t> out(b.size() / width);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::int64_t>(little_endian(b, width * i, width));
  return out;
}

// The timestep and file attributes of the .pvd's DataSet lines, in order.
std::vector<std::pair<double, std::string>> pvd_frames(const std::string& pvd) {
  std::vector<std::pair<double, std::string>> out;
  for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos;
       at = pvd.find("<DataSet", at + 1)) {
    const std::size_t t = pvd.find("timestep=\"", at) + 10;
    const std::size_t f = pvd.find("file=\"", at) + 6;
    out.emplace_back(std::stod(pvd.substr(t, pvd.find('"', t) - t)),
                     pvd.substr(f, pvd.find('"', f) - f));
  }
  return out;
}

sph::ParticleSet water_set() {
  sph::ParticleSet s = sph::test::material_set(
      {{0.1, 0.2}, {1.0 / 3.0, -2.5e-7}, {12345.678, 1e-300}}, sph::Mode::Water, 0.01, 1000.0);
  s.pmat[2] = 0;
  for (int i = 0; i < s.size(); ++i) {
    s.v[i] = {0.5 * i, -0.25 * i};
    s.p[i] = 100.0 * (i + 1);
    s.rho[i] = 1000.0 + i;
  }
  s.free_surface[1] = 1;
  return s;
}

sph::ParticleSet3 solid_set3() {
  sph::ParticleSet3 s;
  s.resize_geometry(2);
  s.id = {7, 8};
  s.pmat = {1, 2};
  s.x = {{0.1, 0.2, 0.3}, {-1.0 / 7.0, 2.0, 1e-9}};
  s.allocate_state(sph::Mode::DruckerPrager);
  s.v = {{1.0, 2.0, 3.0}, {-4.0, 5.0, -6.0}};
  for (int i = 0; i < s.size(); ++i) {
    s.rho[i] = 2000.0;
    s.stress.sxx[i] = -300.0 * (i + 1);
    s.stress.syy[i] = -600.0;
    s.stress.szz[i] = -900.0;
    s.stress.sxy[i] = 12.5 * i;
    s.stress.plastic_strain[i] = 0.001 * i;
  }
  return s;
}

}  // namespace

TEST(VtkSeries, Water2DPointsFieldsAndIndex) {
  sph::test::ScratchDir dir;
  const sph::ParticleSet s = water_set();
  sph::output::VtkSeries vtk(dir.file("out"), "move", sph::Mode::Water);
  vtk.write_frame(s, 0, 0.0);
  vtk.write_frame(s, 40, 1.0 / 3.0);
  EXPECT_EQ(vtk.frames(), 2);
  vtk.commit();

  const std::string xml = slurp(dir.file("out/move_00001.vtu"));
  ASSERT_FALSE(xml.empty());
  EXPECT_TRUE(Contains(xml, "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                            "byte_order=\"LittleEndian\" header_type=\"UInt32\">"));
  EXPECT_TRUE(Contains(xml, "<Piece NumberOfPoints=\"3\" NumberOfCells=\"3\">"));

  const std::vector<double> x = doubles(xml, "Points");
  ASSERT_EQ(x.size(), 9u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(x[3 * i], s.x[i].x);
    EXPECT_EQ(x[3 * i + 1], s.x[i].y);
    EXPECT_EQ(x[3 * i + 2], 0.0);
  }
  const std::vector<double> v = doubles(xml, "velocity");
  ASSERT_EQ(v.size(), 9u);
  EXPECT_EQ(v[3], 0.5);
  EXPECT_EQ(v[4], -0.25);
  EXPECT_EQ(v[5], 0.0);
  EXPECT_EQ(ints(xml, "id", 4), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(ints(xml, "pmat", 4), (std::vector<std::int64_t>{1, 1, 0}));
  EXPECT_EQ(doubles(xml, "rho"), (std::vector<double>{1000.0, 1001.0, 1002.0}));
  EXPECT_EQ(doubles(xml, "p"), (std::vector<double>{100.0, 200.0, 300.0}));
  EXPECT_TRUE(Contains(xml, "type=\"UInt8\" Name=\"free\""));
  EXPECT_EQ(ints(xml, "free", 1), (std::vector<std::int64_t>{0, 1, 0}));
  EXPECT_EQ(xml.find("Name=\"sxx\""), std::string::npos);
  EXPECT_EQ(doubles(xml, "TimeValue"), std::vector<double>{1.0 / 3.0});
  EXPECT_EQ(ints(xml, "step", 8), std::vector<std::int64_t>{40});

  // One vertex per particle.
  EXPECT_EQ(ints(xml, "connectivity", 4), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(ints(xml, "offsets", 4), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(ints(xml, "types", 1), (std::vector<std::int64_t>{1, 1, 1}));

  const auto frames = pvd_frames(slurp(dir.file("out/move.pvd")));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].first, 0.0);
  EXPECT_EQ(frames[0].second, "move_00000.vtu");
  EXPECT_EQ(frames[1].first, 1.0 / 3.0);
  EXPECT_EQ(frames[1].second, "move_00001.vtu");

  // Atomic writes leave no temporaries behind.
  std::vector<std::string> entries;
  for (const auto& e : boost::filesystem::directory_iterator(dir.file("out")))
    entries.push_back(e.path().filename().string());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"move.pvd", "move_00000.vtu", "move_00001.vtu"}));
}

TEST(VtkSeries, Solid3DWritesStressAndMeanPressure) {
  sph::test::ScratchDir dir;
  const sph::ParticleSet3 s = solid_set3();
  sph::output::VtkSeries vtk(dir.dir(), "snap", sph::Mode::DruckerPrager);
  vtk.write_frame(s, 5, 2.5e-3);
  vtk.commit();

  const std::string xml = slurp(dir.file("snap_00000.vtu"));
  EXPECT_TRUE(Contains(xml, "<Piece NumberOfPoints=\"2\" NumberOfCells=\"2\">"));
  const std::vector<double> x = doubles(xml, "Points");
  ASSERT_EQ(x.size(), 6u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(x[3 * i], s.x[i].x);
    EXPECT_EQ(x[3 * i + 1], s.x[i].y);
    EXPECT_EQ(x[3 * i + 2], s.x[i].z);
  }
  EXPECT_EQ(doubles(xml, "velocity"), (std::vector<double>{1, 2, 3, -4, 5, -6}));
  EXPECT_EQ(ints(xml, "id", 4), (std::vector<std::int64_t>{7, 8}));
  EXPECT_EQ(doubles(xml, "sxx"), (std::vector<double>{-300.0, -600.0}));
  EXPECT_EQ(doubles(xml, "syy"), (std::vector<double>{-600.0, -600.0}));
  EXPECT_EQ(doubles(xml, "szz"), (std::vector<double>{-900.0, -900.0}));
  EXPECT_EQ(doubles(xml, "sxy"), (std::vector<double>{0.0, 12.5}));
  EXPECT_EQ(doubles(xml, "epsp"), (std::vector<double>{0.0, 0.001}));
  EXPECT_EQ(doubles(xml, "p"), (std::vector<double>{600.0, 700.0}));  // -(sxx+syy+szz)/3
  EXPECT_EQ(xml.find("Name=\"free\""), std::string::npos);

  const auto frames = pvd_frames(slurp(dir.file("snap.pvd")));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].first, 2.5e-3);
  EXPECT_EQ(frames[0].second, "snap_00000.vtu");
}

// Sets of 1..4 particles give base64 blocks ending with every padding ('==', '=', none).
TEST(VtkSeries, Base64PaddingRoundTrips) {
  for (int n = 1; n <= 4; ++n) {
    sph::test::ScratchDir dir;
    std::vector<sph::Vec2> pos;
    for (int i = 0; i < n; ++i) pos.push_back({0.1 * i - 3.0, 7.0 / (i + 1)});
    const sph::ParticleSet s = sph::test::material_set(pos, sph::Mode::Water, 1.0, 1000.0);
    sph::output::VtkSeries vtk(dir.dir(), "p", sph::Mode::Water);
    vtk.write_frame(s, 0, 0.0);
    const std::string xml = slurp(dir.file("p_00000.vtu"));
    std::vector<std::int64_t> ids(n);
    for (int i = 0; i < n; ++i) ids[i] = i + 1;
    EXPECT_EQ(ints(xml, "id", 4), ids) << n;
    EXPECT_EQ(ints(xml, "types", 1), std::vector<std::int64_t>(n, 1)) << n;
    const std::vector<double> x = doubles(xml, "Points");
    ASSERT_EQ(x.size(), 3u * n);
    for (int i = 0; i < n; ++i) EXPECT_EQ(x[3 * i + 1], pos[i].y) << n;
  }
}

TEST(VtkSeries, SetWithoutTheModeFieldsIsRefused) {
  sph::test::ScratchDir dir;
  const sph::ParticleSet water = water_set();
  sph::output::VtkSeries vtk(dir.dir(), "x", sph::Mode::Elastic);
  EXPECT_THROW(vtk.write_frame(water, 0, 0.0), std::logic_error);
  EXPECT_EQ(vtk.frames(), 0);
  EXPECT_TRUE(dir.entries().empty());
}
