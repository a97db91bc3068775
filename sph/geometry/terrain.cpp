#include "sph/geometry/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sph/core/error.h"

namespace sph::geometry {

namespace {
std::string metres(double v) {
  std::ostringstream os;
  os.precision(8);
  os << v << " m";
  return os.str();
}
}  // namespace

double profile_elevation(const std::vector<Vec2>& prof, double x) {
  if (prof.empty() || x < prof.front().x || x > prof.back().x)
    return std::numeric_limits<double>::quiet_NaN();
  auto it = std::lower_bound(prof.begin(), prof.end(), x,
                             [](const Vec2& p, double v) { return p.x < v; });
  if (it == prof.begin()) return it->y;
  const Vec2 b = *it, a = *(it - 1);
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

void check_profile(const std::vector<Vec2>& prof, const std::string& file, int line,
                   const std::string& what) {
  if (prof.size() < 2) throw InputError({file, line, what}, "needs at least two points");
  for (std::size_t k = 1; k < prof.size(); ++k)
    if (!(prof[k].x > prof[k - 1].x))
      throw InputError({file, line, what},
                       "stations must increase from point to point (point " + std::to_string(k + 1) +
                           " at x " + metres(prof[k].x) + " follows x " + metres(prof[k - 1].x) +
                           ")");
}

namespace {

// The surface with its ends on the profile; checks that it lies below the profile.
std::vector<Vec2> placed_surface(const TerrainSpec& t, const ReleaseSpec& r, double snap,
                                 const std::string& file) {
  const Where at{file, r.line, "release " + std::to_string(r.id)};
  check_profile(r.surface, file, r.line, at.field);
  std::vector<Vec2> s = r.surface;
  const double x0 = t.profile.front().x, x1 = t.profile.back().x;
  if (s.front().x < x0 - 1e-9 || s.back().x > x1 + 1e-9)
    throw InputError(at, "the sliding surface runs from x " + metres(s.front().x) + " to " +
                             metres(s.back().x) + ", beyond the terrain '" + t.name + "' (x " +
                             metres(x0) + " to " + metres(x1) + ")");
  for (Vec2* end : {&s.front(), &s.back()}) {
    end->x = std::max(x0, std::min(x1, end->x));
    const double zt = profile_elevation(t.profile, end->x);
    if (std::abs(end->y - zt) > snap)
      throw InputError(at, "the sliding surface must start and end on the terrain: at x " +
                               metres(end->x) + " it lies at z " + metres(end->y) +
                               ", the terrain at " + metres(zt));
    end->y = zt;
  }
  const double tol = 1e-6 * (1.0 + std::abs(x1 - x0));
  for (const Vec2& q : s) {
    const double zt = profile_elevation(t.profile, q.x);
    if (q.y > zt + tol)
      throw InputError(at, "the sliding surface lies above the terrain at x " + metres(q.x) +
                               " (z " + metres(q.y) + ", terrain " + metres(zt) + ")");
  }
  for (const Vec2& q : t.profile) {
    if (q.x <= s.front().x || q.x >= s.back().x) continue;
    const double zs = profile_elevation(s, q.x);
    if (zs > q.y + tol)
      throw InputError(at, "the sliding surface lies above the terrain at x " + metres(q.x) +
                               " (z " + metres(zs) + ", terrain " + metres(q.y) + ")");
  }
  return s;
}

}  // namespace

Polygon release_contour(const TerrainSpec& t, const ReleaseSpec& r, double snap,
                        const std::string& file) {
  const std::vector<Vec2> s = placed_surface(t, r, snap, file);
  Polygon poly = s;
  for (auto it = t.profile.rbegin(); it != t.profile.rend(); ++it)
    if (it->x > s.front().x && it->x < s.back().x) poly.push_back(*it);
  if (!(std::abs(signed_area(poly)) > 0))
    throw InputError({file, r.line, "release " + std::to_string(r.id)},
                     "the sliding surface coincides with the terrain: the release holds no volume");
  return poly;
}

std::vector<Vec2> bed_profile(const TerrainSpec& t, const std::vector<ReleaseSpec>& releases,
                              double snap, const std::string& file) {
  std::vector<std::vector<Vec2>> surfaces;
  for (const ReleaseSpec& r : releases) surfaces.push_back(placed_surface(t, r, snap, file));
  std::vector<std::size_t> order(surfaces.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return surfaces[a].front().x < surfaces[b].front().x;
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (surfaces[order[k]].front().x < surfaces[order[k - 1]].back().x)
      throw InputError({file, releases[order[k]].line, "release " + std::to_string(releases[order[k]].id)},
                       "its sliding surface overlaps the one of line " +
                           std::to_string(releases[order[k - 1]].line));
  std::vector<Vec2> bed;
  double x = -std::numeric_limits<double>::infinity();
  auto push = [&](Vec2 p) {
    if (bed.empty() || p.x > bed.back().x + 1e-12) bed.push_back(p);
    else if (std::abs(p.x - bed.back().x) <= 1e-12) bed.back() = p;
  };
  std::size_t next = 0;
  for (const Vec2& q : t.profile) {
    while (next < order.size() && surfaces[order[next]].front().x <= q.x) {
      for (const Vec2& p : surfaces[order[next]]) push(p);
      x = surfaces[order[next]].back().x;
      ++next;
    }
    if (q.x > x) push(q);
  }
  return bed;
}

std::vector<ReleaseSpec> releases_below(const std::vector<Vec2>& profile,
                                        const std::vector<Vec2>& surface, double tol, int id,
                                        const std::string& name, int line,
                                        const std::string& file) {
  const Where at{file, line, "release " + std::to_string(id)};
  std::vector<ReleaseSpec> out;
  std::vector<int> state(surface.size());  // 1 below the profile, 0 on it, -1 no data
  for (std::size_t k = 0; k < surface.size(); ++k) {
    const double zt = profile_elevation(profile, surface[k].x);
    const double zs = surface[k].y;
    if (!std::isfinite(zs) || !std::isfinite(zt)) { state[k] = -1; continue; }
    if (zs > zt + tol)
      throw InputError(at, "the sliding surface lies above the terrain at station " +
                               metres(surface[k].x) + " (z " + metres(zs) + ", terrain " +
                               metres(zt) + ")");
    state[k] = zs < zt - tol ? 1 : 0;
  }
  std::size_t k = 0;
  while (k < surface.size()) {
    if (state[k] != 1) { ++k; continue; }
    std::size_t e = k;
    while (e + 1 < surface.size() && state[e + 1] == 1) ++e;
    if (k == 0 || e + 1 >= surface.size() || state[k - 1] < 0 || state[e + 1] < 0) {
      const double s = (k == 0 || state[k - 1] < 0) ? surface[k].x : surface[e].x;
      throw InputError(at, "the release zone near station " + metres(s) +
                               " does not close on the terrain (no data, or the section ends, "
                               "before the sliding surface meets the terrain)");
    }
    ReleaseSpec r;
    r.id = id;
    r.name = name;
    r.line = line;
    r.surface.push_back({surface[k - 1].x, profile_elevation(profile, surface[k - 1].x)});
    for (std::size_t q = k; q <= e; ++q) r.surface.push_back(surface[q]);
    r.surface.push_back({surface[e + 1].x, profile_elevation(profile, surface[e + 1].x)});
    out.push_back(r);
    k = e + 1;
  }
  if (out.empty())
    throw InputError(at, "the sliding surface lies nowhere below the terrain along the section");
  return out;
}

Raster extruded_raster(const std::vector<Vec2>& profile, double cell, double width) {
  Raster r;
  const double x_first = profile.front().x, x_last = profile.back().x;
  r.cols = static_cast<int>(std::floor((x_last - x_first) / cell + 1e-9)) + 1;
  r.rows = std::max(2, static_cast<int>(std::ceil(width / cell)));
  r.cell_x = cell;
  r.cell_y = -cell;
  r.x0 = x_first - 0.5 * cell;
  r.y0 = r.rows * cell;
  r.z.resize(static_cast<std::size_t>(r.cols) * r.rows);
  for (int row = 0; row < r.rows; ++row)
    for (int col = 0; col < r.cols; ++col)
      r.z[static_cast<std::size_t>(row) * r.cols + col] =
          profile_elevation(profile, std::min(x_last, r.centre_x(col)));
  return r;
}

}  // namespace sph::geometry
