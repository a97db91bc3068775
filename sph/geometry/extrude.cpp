#include "sph/geometry/extrude.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "sph/core/error.h"
#include "sph/geometry/revolve.h"

namespace sph::geometry {

namespace {

Vec3 lift(Vec2 a, double y) { return {a.x, y, a.y}; }

}  // namespace

Discretization3 extrude(const Scene& sc, const Discretization& sec) {
  const double dx = sc.params.spacing;
  const long slabs = std::lround(sc.width / dx);
  if (slabs < 1 || std::abs(slabs * dx - sc.width) > 1e-6 * dx)
    throw InputError({sc.path, sc.width_line, "width"},
                     "must be a whole number of spacings (width / spacing = " +
                         std::to_string(sc.width / dx) + ")");
  const ParticleSet& s2 = sec.particles;
  const int n2 = s2.size();
  int wall_layers = 0;
  for (const WallSpec& w : sc.walls) wall_layers = std::max(wall_layers, w.layers);

  Discretization3 out;
  ParticleSet3& s = out.particles;
  auto add = [&](int k, Vec3 x, Vec3 normal) {
    const int i = s.size();
    s.resize_geometry(i + 1);
    s.id[i] = i + 1;
    s.x[i] = x;
    s.v[i] = {s2.v[k].x, 0.0, s2.v[k].y};
    s.normal[i] = normal;
    s.pmat[i] = s2.pmat[k];
    s.pnbf[i] = s2.pnbf[k];
    s.layer[i] = s2.layer[k];
    s.gauge[i] = s2.gauge[k];
  };
  const long per_slab_material = n2 - sec.boundary_count;
  std::vector<int> mid_slab_id(n2, 0);  // 3D id of a section particle in the middle slab
  for (int pass = 0; pass < 2; ++pass)  // material, then boundary
    for (long j = 0; j < slabs; ++j) {
      const double y = (j + 0.5) * dx;
      for (int k = 0; k < n2; ++k) {
        if ((pass == 0) == s2.is_boundary(k)) continue;
        add(k, lift(s2.x[k], y), lift(s2.normal[k], 0.0));
        if (j == slabs / 2) mid_slab_id[k] = s.id.back();
      }
    }
  if (sc.side_walls && sec.boundary_count > 0) {
    // The end plates cover the section's wall extent on its lattice.
    double x0 = 1e300, x1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (int k = 0; k < n2; ++k) {
      if (!s2.is_boundary(k)) continue;
      x0 = std::min(x0, s2.x[k].x); x1 = std::max(x1, s2.x[k].x);
      z0 = std::min(z0, s2.x[k].y); z1 = std::max(z1, s2.x[k].y);
    }
    // The plates' rows start at the outermost wall particles, so they line up with the walls'.
    const int nx = static_cast<int>(std::floor((x1 - x0) / dx + 1e-6)) + 1;
    const int nz = static_cast<int>(std::floor((z1 - z0) / dx + 1e-6)) + 1;
    int rest = -1;  // a wall particle at rest, whose pnbf the plates copy
    for (int k = 0; k < n2 && rest < 0; ++k)
      if (s2.is_boundary(k) && norm(s2.v[k]) == 0.0) rest = k;
    if (rest < 0) throw InputError({sc.path, 0, "side_walls"}, "needs a wall at rest to copy");
    // A plate point that lies on a wall particle of the section (the floor's or a wall's
    // layers, seen end-on) carries that wall's gauge: next to the end walls the load on the
    // floor and the walls reaches these particles.
    std::map<std::pair<long, long>, int> section_gauge;
    for (int k = 0; k < n2; ++k)
      if (s2.is_boundary(k) && s2.gauge[k] > 0)
        section_gauge[{std::lround((s2.x[k].x - x0) / dx), std::lround((s2.x[k].y - z0) / dx)}] =
            s2.gauge[k];
    for (int side = 0; side < 2; ++side)
      for (int layer = 0; layer < wall_layers; ++layer) {
        const double y = side == 0 ? -(layer + 0.5) * dx : sc.width + (layer + 0.5) * dx;
        const Vec3 normal{0.0, side == 0 ? 1.0 : -1.0, 0.0};
        for (int a = 0; a < nx; ++a)
          for (int c = 0; c < nz; ++c) {
            add(rest, {x0 + a * dx, y, z0 + c * dx}, normal);
            if (sc.side_wall_rollers) s.pnbf.back() = kFixedAcross;
            s.layer.back() = layer;
            const auto g = section_gauge.find({a, c});
            s.gauge.back() = g == section_gauge.end() ? 0 : g->second;
          }
      }
  }
  out.boundary_count = s.size() - static_cast<int>(per_slab_material * slabs);
  for (const auto& mc : sec.material_counts)
    out.material_counts.push_back({mc.first, static_cast<int>(mc.second * slabs)});

  Parameters& p = out.params;
  p = sec.params;
  p.particle_count = s.size();
  // A track by point follows the section's nearest particle in the middle slab; a track by id
  // names a 3D particle.
  p.tracks.clear();
  for (std::size_t t = 0; t < sc.tracks.size(); ++t) {
    const TrackSpec& ts = sc.tracks[t];
    if (ts.by_id) {
      p.tracks.push_back(track_by_id(sc.path, ts, s.size()));
    } else {
      p.tracks.push_back({mid_slab_id[sec.params.tracks[t].id - 1], ts.label});
    }
  }
  return out;
}

Discretization3 discretize3(const Scene& scene) {
  if (scene.revolve) return revolve(scene, discretize(scene));
  return extrude(scene, discretize(scene));
}

}  // namespace sph::geometry
