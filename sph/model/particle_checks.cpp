#include "sph/model/particle_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sph/core/error.h"
#include "sph/neighbors/cell_search.h"

namespace sph::model {

namespace {
// 1.dat as write_particles writes it: a provenance line and a columns line, then particle id
// k on line k + 2.
template <int D>
int line_of(const ParticleSetOf<D>& s, int i) { return s.id[i] + 2; }
}  // namespace

namespace {
// |v| without overflow for the huge values this check is there to catch.
double speed(const Vec2& v) { return std::hypot(v.x, v.y); }
double speed(const Vec3& v) { return std::hypot(v.x, v.y, v.z); }
}  // namespace

template <int D>
void check_speeds(const ParticleSetOf<D>& s, const std::string& file, int header_lines) {
  for (int i = 0; i < s.size(); ++i)
    if (!(speed(s.v[i]) <= kMaxInitialSpeed)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "particle %d moves at %.3g m/s, above the %.0f m/s that any "
                    "flow of this field stays below (water's sound speed is 1500 m/s)",
                    s.id[i], speed(s.v[i]), kMaxInitialSpeed);
      throw InputError({file, i + header_lines + 1, D == 2 ? "vx vy" : "vx vy vz"}, buf);
    }
}

template <int D>
void check_particles(const ParticleSetOf<D>& s, const Parameters& p, const std::string& file) {
  using V = Vec<D>;
  check_speeds(s, file, 2);
  const int n = s.size();
  neighbors::NeighborRows rows;
  neighbors::cell_search(s.x, 0.1 * p.spacing, rows);
  for (int i = 0; i < n; ++i)
    for (int k = rows.offset[i]; k < rows.offset[i + 1]; ++k) {
      const int j = rows.index[k];
      // The soil-water mode's water (1) and soil (2) particles may share positions.
      if (p.mode == Mode::SoilWater && s.pmat[i] != s.pmat[j] && s.pmat[i] > 0 && s.pmat[j] > 0)
        continue;
      if (j > i)
        throw InputError({file, line_of(s, j), "x y"},
                         "particles " + std::to_string(s.id[i]) + " and " + std::to_string(s.id[j]) +
                             " lie closer than a tenth of the spacing DX");
    }
  V lo, hi;
  for (int c = 0; c < D; ++c) lo[c] = 1e300, hi[c] = -1e300;
  bool walls = false;
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i)) continue;
    walls = true;
    for (int c = 0; c < D; ++c) {
      lo[c] = std::min(lo[c], s.x[i][c]);
      hi[c] = std::max(hi[c], s.x[i][c]);
    }
  }
  // Only a fluid must lie within its walls; a solid may reach past them (a clamped plate).
  if (!walls || is_elastoplastic(p.mode)) return;
  const double tol = p.spacing;
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    // Below the floor or beyond the side walls (the top may be open): along every axis but
    // the vertical one (y in 2D, z in 3D) both ends, along the vertical the lower one.
    const V x = s.x[i];
    bool out = false;
    for (int c = 0; c < D; ++c)
      out = out || x[c] < lo[c] - tol || (c != D - 1 && x[c] > hi[c] + tol);
    if (out)
      throw InputError({file, line_of(s, i), "x y"}, "material particle " + std::to_string(s.id[i]) +
                                             " lies outside the domain of the boundary particles");
  }
}

template void check_speeds(const ParticleSetOf<2>&, const std::string&, int);
template void check_speeds(const ParticleSetOf<3>&, const std::string&, int);
template void check_particles(const ParticleSetOf<2>&, const Parameters&, const std::string&);
template void check_particles(const ParticleSetOf<3>&, const Parameters&, const std::string&);

}  // namespace sph::model
