#include "sph/geometry/gravity_columns.h"

#include <cmath>

namespace sph::geometry {

long GravityColumns::cell(double d) const { return static_cast<long>(std::floor(d / dx)); }

GravityColumns columns_across(Vec2 down, double dx) { return {{-down.y, down.x}, {}, {}, dx}; }

GravityColumns columns_across(Vec3 down, double dx) {
  // Any two unit vectors normal to `down` and to each other.
  const Vec3 t = std::abs(down.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 e1 = t - down * dot(t, down);
  e1 = e1 / norm(e1);
  const Vec3 e2{down.y * e1.z - down.z * e1.y, down.z * e1.x - down.x * e1.z,
                down.x * e1.y - down.y * e1.x};
  return {{}, e1, e2, dx};
}

}  // namespace sph::geometry
