#include "sph/geometry/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sph/core/error.h"

namespace sph::geometry {

double sample(const Raster& r, double x, double y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (r.cols < 1 || r.rows < 1) return nan;
  // Continuous cell index of the point, 0 at the first centre.
  const double fc = (x - r.x0) / r.cell_x - 0.5;
  const double fr = (y - r.y0) / r.cell_y - 0.5;
  const double eps = 1e-9;
  if (fc < -eps || fr < -eps || fc > r.cols - 1 + eps || fr > r.rows - 1 + eps) return nan;
  const int c = std::clamp(static_cast<int>(std::floor(fc)), 0, std::max(0, r.cols - 2));
  const int w = std::clamp(static_cast<int>(std::floor(fr)), 0, std::max(0, r.rows - 2));
  const int c1 = std::min(c + 1, r.cols - 1), w1 = std::min(w + 1, r.rows - 1);
  const double a = std::max(0.0, std::min(1.0, fc - c)), b = std::max(0.0, std::min(1.0, fr - w));
  const double z00 = r.value(c, w), z10 = r.value(c1, w), z01 = r.value(c, w1), z11 = r.value(c1, w1);
  // A weight of zero does not let a no-data neighbour through.
  auto term = [](double wgt, double z) { return wgt == 0.0 ? 0.0 : wgt * z; };
  return term((1 - a) * (1 - b), z00) + term(a * (1 - b), z10) + term((1 - a) * b, z01) +
         term(a * b, z11);
}

std::vector<Vec2> drop_collinear(const std::vector<Vec2>& pts, double tol) {
  if (pts.size() < 3) return pts;
  std::vector<Vec2> out{pts.front()};
  for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
    const Vec2 a = out.back(), b = pts[k], c = pts[k + 1];
    const Vec2 ac = c - a;
    const double len = norm(ac);
    const double off = len > 0 ? std::abs(cross(ac, b - a)) / len : norm(b - a);
    if (off > tol) out.push_back(b);
  }
  out.push_back(pts.back());
  return out;
}

std::vector<Vec2> section_samples(const Raster& r, Vec2 from, Vec2 to, double every) {
  const double length = norm(to - from);
  auto where = [&](const char* field) { return Where{r.path, 0, field}; };
  if (!(length > 0)) throw InputError(where("section"), "the section line has zero length");
  if (!(every > 0)) throw InputError(where("section"), "the sampling interval must be positive");
  const long n = std::max(1L, static_cast<long>(std::ceil(length / every - 1e-9)));
  std::vector<Vec2> prof;
  prof.reserve(n + 1);
  for (long k = 0; k <= n; ++k) {
    const double s = k == n ? length : k * every;
    const Vec2 p = from + (to - from) * (s / length);
    prof.push_back({s, sample(r, p.x, p.y)});
  }
  return prof;
}

std::vector<Vec2> section_profile(const Raster& r, Vec2 from, Vec2 to, double every) {
  const double length = norm(to - from);
  std::vector<Vec2> prof = section_samples(r, from, to, every);
  for (const Vec2& q : prof) {
    const double s = q.x, z = q.y;
    const Vec2 p = from + (to - from) * (s / length);
    if (!std::isfinite(z)) {
      const double xa = std::min(r.centre_x(0), r.centre_x(r.cols - 1));
      const double xb = std::max(r.centre_x(0), r.centre_x(r.cols - 1));
      const double ya = std::min(r.centre_y(0), r.centre_y(r.rows - 1));
      const double yb = std::max(r.centre_y(0), r.centre_y(r.rows - 1));
      const bool off = p.x < xa - 1e-9 || p.x > xb + 1e-9 || p.y < ya - 1e-9 || p.y > yb + 1e-9;
      std::ostringstream os;
      os.precision(10);
      os << "the section line at station " << s << " m (map x " << p.x << ", y " << p.y << ") "
         << (off ? "lies off the raster" : "meets a no-data cell") << " (cell centres x " << xa
         << " .. " << xb << ", y " << ya << " .. " << yb << ")";
      throw InputError({r.path, 0, "section"}, os.str());
    }
  }
  return drop_collinear(prof, 1e-9 * (1.0 + length));
}

}  // namespace sph::geometry
