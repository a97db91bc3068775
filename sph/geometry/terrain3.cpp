#include "sph/geometry/terrain3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sph/core/error.h"
#include "sph/geometry/discretize.h"
#include "sph/geometry/polygon.h"

namespace sph::geometry {

namespace {

std::string map_point(double x, double y) {
  std::ostringstream os;
  os.precision(10);
  os << "map (" << x << ", " << y << ")";
  return os.str();
}

// The depth of release `r` at map (x, y): ground minus its sliding surface, its thickness
// raster, or its polygon's depth; 0 where it holds no data (no release there).
double release_depth(const Release3& r, double x, double y, double zg) {
  if (r.slip.cols > 0) {
    const double zs = sample(r.slip, x, y);
    return std::isfinite(zs) ? zg - zs : 0.0;
  }
  if (r.thickness.cols > 0) {
    const double d = sample(r.thickness, x, y);
    return std::isfinite(d) ? d : 0.0;
  }
  if (!r.polygon.empty()) return contains(r.polygon, {x, y}) ? r.depth : 0.0;
  return 0.0;
}

}  // namespace

Discretization3 discretize_terrain3(const Terrain3Spec& t, const Parameters& params,
                                    const std::vector<TrackSpec>& tracks,
                                    const std::string& scene_path, Terrain3Grid& g) {
  const double dx = params.spacing;
  const Raster& dem = t.ground;
  const Where at{scene_path, t.line, "terrain " + t.name};
  // The region: the crop, within the ground raster's extent (its cells' outer edges), so that
  // at a spacing equal to the cell size the columns stand on the cell centres.
  const double hx0 = std::min(dem.x0, dem.x0 + dem.cols * dem.cell_x);
  const double hx1 = std::max(dem.x0, dem.x0 + dem.cols * dem.cell_x);
  const double hy0 = std::min(dem.y0, dem.y0 + dem.rows * dem.cell_y);
  const double hy1 = std::max(dem.y0, dem.y0 + dem.rows * dem.cell_y);
  double x0 = hx0, y0 = hy0, x1 = hx1, y1 = hy1;
  if (t.has_crop) {
    x0 = std::max(hx0, t.crop[0]);
    y0 = std::max(hy0, t.crop[1]);
    x1 = std::min(hx1, t.crop[2]);
    y1 = std::min(hy1, t.crop[3]);
  }
  if (!(x1 - x0 >= dx) || !(y1 - y0 >= dx))
    throw InputError(at, "the region of interest does not overlap the raster " + dem.path +
                             " by one spacing (raster extent x " + std::to_string(hx0) +
                             " .. " + std::to_string(hx1) + ", y " + std::to_string(hy0) + " .. " +
                             std::to_string(hy1) + ")");
  g.origin_x = x0;
  g.origin_y = y0;
  g.dx = dx;
  g.cols = static_cast<int>(std::floor((x1 - x0) / dx + 1e-9));
  g.rows = static_cast<int>(std::floor((y1 - y0) / dx + 1e-9));
  g.crs_wkt = dem.crs_wkt;
  const std::size_t cells = static_cast<std::size_t>(g.cols) * g.rows;
  g.bed.assign(cells, std::numeric_limits<double>::quiet_NaN());
  g.surface = g.bed;
  const double tol = 1e-6 * (1.0 + dx);
  std::vector<double> depth(cells, 0.0);
  std::vector<int> owner(cells, -1);  // the release of each column (index into t.releases)
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i) {
      const double X = x0 + (i + 0.5) * dx, Y = y0 + (j + 0.5) * dx;
      const double zg = sample(dem, X, Y);
      if (!std::isfinite(zg)) continue;
      const std::size_t c = static_cast<std::size_t>(j) * g.cols + i;
      double d = 0.0;
      for (std::size_t q = 0; q < t.releases.size(); ++q) {
        const Release3& r = t.releases[q];
        const double dq = release_depth(r, X, Y, zg);
        if (dq < -tol)
          throw InputError({r.slip.cols ? r.slip.path : r.thickness.path, 0, "release"},
                           (r.slip.cols ? "the sliding surface lies above the terrain at "
                                        : "the release thickness is negative at ") +
                               map_point(X, Y));
        if (!(dq > tol)) continue;
        if (owner[c] >= 0)
          throw InputError({scene_path, r.line, "release"},
                           "overlaps the release of line " + std::to_string(t.releases[owner[c]].line) +
                               " at " + map_point(X, Y) + " (releases must not overlap)");
        owner[c] = static_cast<int>(q);
        d = dq;
      }
      g.surface[c] = zg;
      g.bed[c] = zg - d;
      depth[c] = d;
    }
  // No data inside the release: a column without ground next to one with release depth.
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.cols + i;
      if (!(depth[c] > tol)) continue;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= g.cols || b >= g.rows) continue;
          if (!std::isfinite(g.surface[static_cast<std::size_t>(b) * g.cols + a]))
            throw InputError({dem.path, 0, "raster"},
                             "no-data cell inside the release zone near " +
                                 map_point(x0 + (a + 0.5) * dx, y0 + (b + 0.5) * dx));
        }
    }
  // The input volume of each release: a polygon's area times its depth (the polygon must lie
  // inside the region and on the ground), or the rasters' own cells inside the region.
  g.release_volumes.assign(t.releases.size(), 0.0);
  const double cell_area = std::abs(dem.cell_x * dem.cell_y);
  for (std::size_t q = 0; q < t.releases.size(); ++q) {
    const Release3& r = t.releases[q];
    if (!r.polygon.empty()) {
      for (const Vec2& p : r.polygon) {
        const bool in_region = p.x >= x0 && p.x <= x0 + g.cols * dx && p.y >= y0 && p.y <= y0 + g.rows * dx;
        if (!in_region || !std::isfinite(sample(dem, p.x, p.y)))
          throw InputError({scene_path, r.line, "polygon"},
                           "the release polygon reaches outside the " +
                               std::string(in_region ? "ground raster's data" : "region of interest") +
                               " at " + map_point(p.x, p.y));
      }
      g.release_volumes[q] = std::abs(signed_area(r.polygon)) * r.depth;
      continue;
    }
    for (int row = 0; row < dem.rows; ++row)
      for (int col = 0; col < dem.cols; ++col) {
        const double X = dem.centre_x(col), Y = dem.centre_y(row);
        if (X < x0 || X >= x0 + g.cols * dx || Y < y0 || Y >= y0 + g.rows * dx) continue;
        const double zg = dem.value(col, row);
        if (!std::isfinite(zg)) continue;
        g.release_volumes[q] += std::max(0.0, release_depth(r, X, Y, zg)) * cell_area;
      }
  }

  Discretization3 out;
  ParticleSet3& s = out.particles;
  struct Item { Vec3 x, normal; int layer; int id = 0; };
  std::vector<Item> material, wall;
  // The bed at column (i, j), NaN outside the grid or the ground raster.
  auto bed_at = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= g.cols || j >= g.rows) return std::numeric_limits<double>::quiet_NaN();
    return g.bed[static_cast<std::size_t>(j) * g.cols + i];
  };
  for (int j = 0; j < g.rows; ++j) {
    // The material columns' rounding remainder (below), carried along the row and started
    // afresh in each, so that a terrain the same in every row gives the same rows.
    double carry = 0.0;
    for (int i = 0; i < g.cols; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.cols + i;
      const double zb = g.bed[c], zs = g.surface[c];
      if (!std::isfinite(zb)) continue;
      // The bed's upward normal from central differences (one-sided at the edges and next to
      // no data).
      auto slope = [&](int di, int dj) {
        const double a = bed_at(i - di, j - dj), b = bed_at(i + di, j + dj);
        if (std::isfinite(a) && std::isfinite(b)) return (b - a) / (2.0 * dx);
        if (std::isfinite(b)) return (b - zb) / dx;
        if (std::isfinite(a)) return (zb - a) / dx;
        return 0.0;
      };
      const double gxs = slope(1, 0), gys = slope(0, 1);
      const double len = std::sqrt(1.0 + gxs * gxs + gys * gys);
      const Vec3 nrm{-gxs / len, -gys / len, 1.0 / len};
      const double cosa = 1.0 / len;
      const double xl = (i + 0.5) * dx, yl = (j + 0.5) * dx;
      // Each column is a vertical stack at spacing dx that follows the bed, not the cubic
      // lattice: on a lattice the bed would be a staircase (a 15 deg slope steps by dx every
      // 3.7 columns), and each wall particle's layer, hence the wall line it implies
      // (physics/wall_geometry.h: layer k lies (k + 1/2) dx behind it), would be off the bed
      // by up to dx / 2, by an amount that changes from column to column. A block on such a
      // bed slid down 15 deg at 22 % less than the rigid-body acceleration, at either viscous
      // form, and at +1 % on a flat lattice bed under gravity tilted by the same angle
      // (docs/validation-terrain.md, "The energy line in 3D").
      // Material: at zb + (k + 1/2) dx, as many as the column's thickness holds spacings,
      // rounded with the remainder carried on to the next column of the row (error diffusion):
      // a release of uniform thickness 5.18 dx would otherwise lose 3.4 % of its volume
      // in every column alike, where the cubic lattice's levels fall differently in each.
      if (zs - zb > tol) {
        const int id = t.releases[owner[c]].id;
        const double want = (zs - zb) / dx + carry;
        const long count = std::max(0L, std::lround(want));
        carry = want - static_cast<double>(count);
        for (long k = 0; k < count; ++k)
          material.push_back({{xl, yl, zb + (k + 0.5) * dx}, {}, 0, id});
      }
      // Wall: the top particle half a spacing behind the bed along its normal, the rest
      // dx apart below it, down to `layers` spacings of normal depth; each with the layer of
      // its normal depth, so that the top row's wall line is the bed itself.
      for (long k = 0;; ++k) {
        const double dn = 0.5 * dx + k * dx * cosa;
        if (dn >= t.layers * dx) break;
        const double z = zb - 0.5 * dx / cosa - k * dx;
        const int layer = std::max(0, std::min(t.layers - 1, static_cast<int>(std::floor(dn / dx))));
        wall.push_back({{xl, yl, z}, nrm, layer, 0});
      }
    }
  }
  for (const Release3& r : t.releases) {
    bool any = false;
    for (const Item& m : material) any = any || m.id == r.id;
    if (!any)
      throw InputError({scene_path, r.line, "release"},
                       "the release zone holds no lattice point at spacing " + std::to_string(dx) +
                           " m (no release depth inside the region, or thinner than a spacing)");
  }
  if (material.empty())
    throw InputError({scene_path, t.line, "release"}, "the terrain has no release zone");
  const int n = static_cast<int>(material.size() + wall.size());
  s.resize_geometry(n);
  int k = 0;
  for (const Item& m : material) {
    s.id[k] = k + 1;
    s.x[k] = m.x;
    s.pmat[k] = m.id;
    s.pnbf[k] = 0;
    ++k;
  }
  for (const Item& w : wall) {
    s.id[k] = k + 1;
    s.x[k] = w.x;
    s.normal[k] = w.normal;
    s.pmat[k] = 0;
    s.pnbf[k] = 3;
    s.layer[k] = w.layer;
    ++k;
  }
  out.boundary_count = static_cast<int>(wall.size());
  for (const Item& m : material) {
    bool merged = false;
    for (auto& mc : out.material_counts)
      if (mc.first == m.id) { ++mc.second; merged = true; }
    if (!merged) out.material_counts.push_back({m.id, 1});
  }
  out.params = params;
  out.params.particle_count = n;
  out.params.tracks.clear();
  out.params.gauges.clear();
  for (const TrackSpec& tr : tracks) {
    if (tr.by_id) {
      out.params.tracks.push_back(track_by_id(scene_path, tr, n));
      continue;
    }
    const double x = tr.at.x - g.origin_x, y = tr.at.y - g.origin_y;
    int best = 0;
    double bd = 1e300;
    for (int i = 0; i < static_cast<int>(material.size()); ++i) {
      const double e = std::hypot(s.x[i].x - x, s.x[i].y - y) - 1e-9 * s.x[i].z;
      if (e < bd) { bd = e; best = i; }
    }
    out.params.tracks.push_back({s.id[best], tr.label});
  }
  return out;
}

Raster grid_raster(const Terrain3Grid& g, const std::vector<double>& values,
                   const std::string& name) {
  Raster r;
  r.path = name;
  r.cols = g.cols;
  r.rows = g.rows;
  r.cell_x = g.dx;
  r.cell_y = -g.dx;
  r.x0 = g.origin_x;
  r.y0 = g.origin_y + g.rows * g.dx;
  r.crs_wkt = g.crs_wkt;
  r.z.resize(static_cast<std::size_t>(g.cols) * g.rows);
  // Raster row 0 is the north edge, grid row 0 the south one.
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i)
      r.z[static_cast<std::size_t>(g.rows - 1 - j) * g.cols + i] =
          values[static_cast<std::size_t>(j) * g.cols + i];
  return r;
}

}  // namespace sph::geometry
