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
int line_of(const ParticleSet& s, int i) { return s.id[i] + 2; }
}  // namespace

void check_speeds(const ParticleSet& s, const std::string& file, int header_lines) {
  for (int i = 0; i < s.size(); ++i)
    if (std::hypot(s.v[i].x, s.v[i].y) > kMaxInitialSpeed) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "particle %d moves at %.3g m/s, above the %.0f m/s that any "
                    "flow of this field stays below (water's sound speed is 1500 m/s)",
                    s.id[i], std::hypot(s.v[i].x, s.v[i].y), kMaxInitialSpeed);
      throw InputError({file, i + header_lines + 1, "vx vy"}, buf);
    }
}

void check_particles(const ParticleSet& s, const Parameters& p, const std::string& file) {
  check_speeds(s, file, 2);
  const int n = s.size();
  neighbors::NeighborRows rows;
  neighbors::cell_search(s.x, 0.1 * p.spacing, rows);
  for (int i = 0; i < n; ++i)
    for (int k = rows.offset[i]; k < rows.offset[i + 1]; ++k) {
      const int j = rows.index[k];
      if (j > i)
        throw InputError({file, line_of(s, j), "x y"},
                         "particles " + std::to_string(s.id[i]) + " and " + std::to_string(s.id[j]) +
                             " lie closer than a tenth of the spacing DX");
    }
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  bool walls = false;
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i)) continue;
    walls = true;
    lo = {std::min(lo.x, s.x[i].x), std::min(lo.y, s.x[i].y)};
    hi = {std::max(hi.x, s.x[i].x), std::max(hi.y, s.x[i].y)};
  }
  // Only a fluid must lie within its walls; a solid may reach past them (a clamped plate).
  if (!walls || is_elastoplastic(p.mode)) return;
  const double tol = p.spacing;
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    const Vec2 x = s.x[i];
    if (x.x < lo.x - tol || x.x > hi.x + tol || x.y < lo.y - tol)
      throw InputError({file, line_of(s, i), "x y"}, "material particle " + std::to_string(s.id[i]) +
                                             " lies outside the domain of the boundary particles");
  }
}

}  // namespace sph::model
