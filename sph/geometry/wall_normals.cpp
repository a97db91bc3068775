#include "sph/geometry/wall_normals.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

namespace sph::geometry {

WallNormalsReport derive_wall_normals(ParticleSet& s, double dx) {
  WallNormalsReport rep;
  const int n = s.size();
  if (n == 0 || !(dx > 0)) return rep;
  Vec2 lo = s.x[0], hi = s.x[0];
  for (const Vec2& p : s.x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  // Boundary particles in cells of dx, for the distance of a sample to the nearest one.
  const long cx = static_cast<long>(std::floor((hi.x - lo.x) / dx)) + 1;
  const long cy = static_cast<long>(std::floor((hi.y - lo.y) / dx)) + 1;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(cx * cy));
  auto cell_of = [&](const Vec2& p, long& i, long& j) {
    i = std::clamp(static_cast<long>(std::floor((p.x - lo.x) / dx)), 0L, cx - 1);
    j = std::clamp(static_cast<long>(std::floor((p.y - lo.y) / dx)), 0L, cy - 1);
  };
  for (int k = 0; k < n; ++k) {
    if (s.pmat[k] != 0) continue;
    long i, j;
    cell_of(s.x[k], i, j);
    cells[static_cast<std::size_t>(j * cx + i)].push_back(k);
    ++rep.walls;
  }
  if (rep.walls == 0) return rep;

  // Open samples: farther than r from every boundary particle.
  const double g = 0.5 * dx, r = 0.8 * dx;
  const long gx = static_cast<long>(std::floor((hi.x - lo.x) / g)) + 1;
  const long gy = static_cast<long>(std::floor((hi.y - lo.y) / g)) + 1;
  auto sample = [&](long i, long j) { return Vec2{lo.x + i * g, lo.y + j * g}; };
  std::vector<char> open(static_cast<std::size_t>(gx * gy), 0);
  for (long j = 0; j < gy; ++j)
    for (long i = 0; i < gx; ++i) {
      const Vec2 q = sample(i, j);
      long ci, cj;
      cell_of(q, ci, cj);
      bool near = false;
      for (long b = std::max(0L, cj - 1); b <= std::min(cy - 1, cj + 1) && !near; ++b)
        for (long a = std::max(0L, ci - 1); a <= std::min(cx - 1, ci + 1) && !near; ++a)
          for (int k : cells[static_cast<std::size_t>(b * cx + a)])
            if (dot(s.x[k] - q, s.x[k] - q) <= r * r) { near = true; break; }
      open[static_cast<std::size_t>(j * gx + i)] = near ? 0 : 1;
    }

  // The flow's side: open samples connected to a material particle (every open sample when
  // there is no material).
  std::vector<char> side(open.size(), 0);
  std::deque<long> queue;
  bool any_material = false;
  for (int k = 0; k < n; ++k) {
    if (s.pmat[k] == 0) continue;
    any_material = true;
    const long i0 = static_cast<long>(std::lround((s.x[k].x - lo.x) / g));
    const long j0 = static_cast<long>(std::lround((s.x[k].y - lo.y) / g));
    for (long j = std::max(0L, j0 - 2); j <= std::min(gy - 1, j0 + 2); ++j)
      for (long i = std::max(0L, i0 - 2); i <= std::min(gx - 1, i0 + 2); ++i) {
        const long q = j * gx + i;
        if (open[q] && !side[q]) { side[q] = 1; queue.push_back(q); }
      }
  }
  if (!any_material) side = open;
  while (!queue.empty()) {
    const long q = queue.front();
    queue.pop_front();
    const long i = q % gx, j = q / gx;
    const long next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& ij : next) {
      if (ij[0] < 0 || ij[0] >= gx || ij[1] < 0 || ij[1] >= gy) continue;
      const long t = ij[1] * gx + ij[0];
      if (open[t] && !side[t]) { side[t] = 1; queue.push_back(t); }
    }
  }

  // Each boundary particle: the flow-side samples nearest it (the closest open points of the
  // flow's side; several at the same distance are averaged).
  std::vector<double> depth(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    if (s.pmat[k] != 0) continue;
    const Vec2 x = s.x[k];
    const long i0 = static_cast<long>(std::lround((x.x - lo.x) / g));
    const long j0 = static_cast<long>(std::lround((x.y - lo.y) / g));
    double d_min = std::numeric_limits<double>::infinity();
    for (long reach : {6L, 20L}) {  // 3 dx, then 10 dx
      for (long j = std::max(0L, j0 - reach); j <= std::min(gy - 1, j0 + reach); ++j)
        for (long i = std::max(0L, i0 - reach); i <= std::min(gx - 1, i0 + reach); ++i)
          if (side[static_cast<std::size_t>(j * gx + i)])
            d_min = std::min(d_min, norm(sample(i, j) - x));
      if (d_min <= reach * g) break;
    }
    depth[k] = d_min;
    if (!std::isfinite(d_min) || d_min > 10.0 * dx) {
      s.normal[k] = {0.0, 0.0};
      ++rep.unresolved;
      continue;
    }
    const double tie = d_min + 0.05 * dx;
    const long reach = static_cast<long>(std::ceil(tie / g));
    Vec2 sum{0.0, 0.0};
    for (long j = std::max(0L, j0 - reach); j <= std::min(gy - 1, j0 + reach); ++j)
      for (long i = std::max(0L, i0 - reach); i <= std::min(gx - 1, i0 + reach); ++i) {
        if (!side[static_cast<std::size_t>(j * gx + i)]) continue;
        const Vec2 d = sample(i, j) - x;
        const double l = norm(d);
        if (l <= tie) sum = sum + d * (1.0 / l);
      }
    const double l = norm(sum);
    s.normal[k] = l > 0 ? sum * (1.0 / l) : Vec2{0.0, 0.0};
  }

  // Layers: 0 for the boundary particles facing the flow (open space within r + 0.75 dx),
  // then the rows behind them counted in steps between boundary neighbours (1.5 dx apart at
  // most: a diagonal corner particle lies one row behind, as discretize lays it).
  std::vector<int> layer(static_cast<std::size_t>(n), -1);
  std::deque<int> rows;
  for (int k = 0; k < n; ++k)
    if (s.pmat[k] == 0 && depth[k] < r + 0.75 * dx) {
      layer[k] = 0;
      rows.push_back(k);
    }
  while (!rows.empty()) {
    const int k = rows.front();
    rows.pop_front();
    long ci, cj;
    cell_of(s.x[k], ci, cj);
    for (long b = std::max(0L, cj - 2); b <= std::min(cy - 1, cj + 2); ++b)
      for (long a = std::max(0L, ci - 2); a <= std::min(cx - 1, ci + 2); ++a)
        for (int q : cells[static_cast<std::size_t>(b * cx + a)])
          if (layer[q] < 0 && norm(s.x[q] - s.x[k]) <= 1.5 * dx) {
            layer[q] = layer[k] + 1;
            rows.push_back(q);
          }
  }
  for (int k = 0; k < n; ++k) {
    if (s.pmat[k] != 0) continue;
    if (layer[k] < 0 && std::isfinite(depth[k]))  // not reached through neighbours
      layer[k] = std::max(0, static_cast<int>(std::floor((depth[k] - r) / dx + 0.25)));
    s.layer[k] = std::max(0, layer[k]);
    rep.layers = std::max(rep.layers, s.layer[k] + 1);
  }

  // Normals along a row: the row (the particles of the same layer within 2.5 dx) is fitted by
  // its principal axis, and the normal is the axis across it, turned to the flow's side. A
  // straight or inclined wall gets its exact normal, its open ends included; where the row
  // bends (a corner) the normal turns with it; a particle alone in its row keeps the direction
  // to the open point nearest it.
  std::vector<Vec2> towards = s.normal;
  for (int k = 0; k < n; ++k) {
    if (s.pmat[k] != 0 || norm(towards[k]) == 0.0) continue;
    long ci, cj;
    cell_of(s.x[k], ci, cj);
    Vec2 mean{0.0, 0.0};
    std::vector<Vec2> row;
    for (long b = std::max(0L, cj - 3); b <= std::min(cy - 1, cj + 3); ++b)
      for (long a = std::max(0L, ci - 3); a <= std::min(cx - 1, ci + 3); ++a)
        for (int q : cells[static_cast<std::size_t>(b * cx + a)])
          if (s.layer[q] == s.layer[k] && norm(s.x[q] - s.x[k]) <= 2.5 * dx) {
            row.push_back(s.x[q]);
            mean = mean + s.x[q];
          }
    if (row.size() < 3) continue;
    mean = mean * (1.0 / row.size());
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (const Vec2& p : row) {
      const Vec2 d = p - mean;
      sxx += d.x * d.x;
      sxy += d.x * d.y;
      syy += d.y * d.y;
    }
    const double spread = std::hypot(0.5 * (sxx - syy), sxy), centre = 0.5 * (sxx + syy);
    if (!(spread > 0.5 * centre)) continue;  // no clear direction: a blob, not a row
    const double along = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    Vec2 across{-std::sin(along), std::cos(along)};
    if (dot(across, towards[k]) < 0) across = across * -1.0;
    s.normal[k] = across;
  }
  return rep;
}

}  // namespace sph::geometry
