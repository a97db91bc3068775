#include "sph/geometry/revolve.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "sph/core/error.h"

namespace sph::geometry {

namespace {

// The section's particles in cells of one spacing, for the lookup of a lattice point.
struct SectionCells {
  double dx;
  std::unordered_map<long long, std::vector<int>> cells;
  static long long key(long a, long b) { return (static_cast<long long>(a) << 32) ^ (b & 0xffffffffLL); }
  long cell(double v) const { return static_cast<long>(std::floor(v / dx)); }
  // The section particle whose cell holds (r, z), or -1.
  int find(const ParticleSet& s, double r, double z) const {
    const double half = 0.5 * dx * (1.0 + 1e-9);
    int best = -1;
    double best_d = 1e300;
    const long a = cell(r), b = cell(z);
    for (long da = -1; da <= 1; ++da)
      for (long db = -1; db <= 1; ++db) {
        const auto it = cells.find(key(a + da, b + db));
        if (it == cells.end()) continue;
        for (int k : it->second) {
          const double er = std::fabs(s.x[k].x - r), ez = std::fabs(s.x[k].y - z);
          if (er > half || ez > half) continue;
          const double d = er * er + ez * ez;
          if (d < best_d) {
            best_d = d;
            best = k;
          }
        }
      }
    return best;
  }
};

}  // namespace

Discretization3 revolve(const Scene& sc, const Discretization& sec) {
  const double dx = sc.params.spacing;
  const ParticleSet& s2 = sec.particles;
  const int n2 = s2.size();
  SectionCells cells{dx, {}};
  double rmax = 0.0;
  std::vector<double> rows;   // the z rows of the section
  for (int k = 0; k < n2; ++k) {
    if (s2.x[k].x < -0.5 * dx) continue;   // the half-plane r >= 0 only
    cells.cells[SectionCells::key(cells.cell(s2.x[k].x), cells.cell(s2.x[k].y))].push_back(k);
    rmax = std::max(rmax, s2.x[k].x);
    rows.push_back(s2.x[k].y);
  }
  if (rows.empty())
    throw InputError({sc.path, sc.revolve_line, "revolve"},
                     "the section has no particles at x >= 0 to turn about x = 0");
  std::sort(rows.begin(), rows.end());
  std::vector<double> z_rows;
  for (double z : rows)
    if (z_rows.empty() || z - z_rows.back() > 1e-6 * dx) z_rows.push_back(z);

  const long reach = static_cast<long>(std::ceil(rmax / dx)) + 1;
  Discretization3 out;
  ParticleSet3& s = out.particles;
  auto turn = [](Vec2 a, double c, double sn) { return Vec3{a.x * c, a.x * sn, a.y}; };
  std::vector<long> material_of_id;
  for (int pass = 0; pass < 2; ++pass)  // material, then boundary
    for (double z : z_rows)
      for (long i = -reach; i < reach; ++i)
        for (long j = -reach; j < reach; ++j) {
          const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, r = std::hypot(x, y);
          const int k = cells.find(s2, r, z);
          if (k < 0 || (pass == 0) == s2.is_boundary(k)) continue;
          const double c = x / r, sn = y / r;
          const int q = s.size();
          s.resize_geometry(q + 1);
          s.id[q] = q + 1;
          s.x[q] = {x, y, z};
          s.v[q] = turn(s2.v[k], c, sn);
          s.normal[q] = turn(s2.normal[k], c, sn);
          s.pmat[q] = s2.pmat[k];
          s.pnbf[q] = s2.pnbf[k];
          s.layer[q] = s2.layer[k];
          s.gauge[q] = s2.gauge[k];
        }
  std::map<int, int> counts;
  int boundary = 0;
  for (int q = 0; q < s.size(); ++q) {
    if (s.is_boundary(q)) ++boundary;
    else ++counts[s.pmat[q]];
  }
  out.boundary_count = boundary;
  for (const auto& mc : sec.material_counts) out.material_counts.push_back({mc.first, counts[mc.first]});

  Parameters& p = out.params;
  p = sec.params;
  p.particle_count = s.size();
  p.tracks.clear();
  for (std::size_t t = 0; t < sc.tracks.size(); ++t) {
    const TrackSpec& ts = sc.tracks[t];
    if (ts.by_id) {
      p.tracks.push_back(track_by_id(sc.path, ts, s.size()));
      continue;
    }
    const Vec3 at{ts.at.x, 0.0, ts.at.y};
    int best = 0;
    double best_d = 1e300;
    for (int q = 0; q < s.size(); ++q) {
      if (ts.material > 0 && s.pmat[q] != ts.material) continue;
      const double d = norm2(s.x[q] - at);
      if (d < best_d) {
        best_d = d;
        best = q;
      }
    }
    p.tracks.push_back({s.id[best], ts.label});
  }
  return out;
}

}  // namespace sph::geometry
