#include "sph/io/terrain_file.h"

#include <algorithm>
#include <cmath>

#include "sph/io/atomic_file.h"

namespace sph::io {

void write_terrain_profile(const std::string& path, const geometry::Scene& sc,
                           const std::string& provenance) {
  std::vector<double> xs;
  for (const Vec2& p : sc.terrain.profile) xs.push_back(p.x);
  for (const Vec2& p : sc.bed) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(),
                       [](double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(a)); }),
           xs.end());
  AtomicFile f(path);
  std::ostream& os = f.stream();
  configure_stream(os);
  os << "# " << provenance << "\n";
  os << "# terrain " << sc.terrain.name << " from " << sc.terrain.source << "\n";
  os << "# columns: x[m] bed[m] surface[m] release[m]\n";
  for (double x : xs) {
    const double zs = geometry::profile_elevation(sc.terrain.profile, x);
    const double zb = geometry::profile_elevation(sc.bed, x);
    os << x << " " << zb << " " << zs << " " << std::max(0.0, zs - zb) << "\n";
  }
  f.commit();
}

}  // namespace sph::io
