#include "sph/physics/excess_pore_pressure.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace sph::physics {

namespace {

// Unit vectors across g: one in 2D, two in 3D (any pair orthogonal to g and to each other).
template <int D>
void across(const Vec<D>& up, Vec<D> (&t)[D - 1]) {
  if constexpr (D == 2) {
    t[0] = Vec<D>{up.y, -up.x};
  } else {
    const Vec<D> a = std::fabs(up.x) < 0.9 ? Vec<D>{1, 0, 0} : Vec<D>{0, 1, 0};
    Vec<D> t0 = a - up * dot(a, up);
    t0 = t0 / norm(t0);
    t[0] = t0;
    t[1] = Vec<D>{up.y * t0.z - up.z * t0.y, up.z * t0.x - up.x * t0.z, up.x * t0.y - up.y * t0.x};
  }
}

}  // namespace

template <int D>
void excess_pore_pressure(const std::vector<Vec<D>>& x, const std::vector<double>& p,
                          const std::vector<char>& water, const std::vector<char>& fluid,
                          const Vec<D>& g, double rho_w, double dx, std::vector<double>& out) {
  using V = Vec<D>;
  const int n = static_cast<int>(x.size());
  out.assign(n, 0.0);
  const double gn = norm(g);
  if (n == 0 || !(gn > 0)) {
    for (int i = 0; i < n; ++i)
      if (fluid[i]) out[i] = p[i];
    return;
  }
  const V up = g * (-1.0 / gn);
  V t[D - 1];
  across<D>(up, t);
  // Column keys: the bin indices across g, packed.
  auto key = [&](const V& xi, int d0, int d1) {
    const std::int64_t a = static_cast<std::int64_t>(std::floor(dot(xi, t[0]) / dx)) + d0;
    std::int64_t b = 0;
    if constexpr (D == 3) b = static_cast<std::int64_t>(std::floor(dot(xi, t[1]) / dx)) + d1;
    (void)d1;
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xffffffffu);
  };
  std::unordered_map<std::uint64_t, double> top;
  top.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (!water[i]) continue;
    const double z = dot(x[i], up) + 0.5 * dx;
    auto it = top.try_emplace(key(x[i], 0, 0), z).first;
    it->second = std::max(it->second, z);
  }
  const int reach = 1;
  for (int i = 0; i < n; ++i) {
    if (!fluid[i]) continue;
    double eta = -std::numeric_limits<double>::infinity();
    for (int a = -reach; a <= reach; ++a)
      for (int b = (D == 3 ? -reach : 0); b <= (D == 3 ? reach : 0); ++b) {
        const auto it = top.find(key(x[i], a, b));
        if (it != top.end()) eta = std::max(eta, it->second);
      }
    const double depth = std::isfinite(eta) ? std::max(0.0, eta - dot(x[i], up)) : 0.0;
    out[i] = p[i] - rho_w * gn * depth;
  }
}

template void excess_pore_pressure<2>(const std::vector<Vec2>&, const std::vector<double>&,
                                      const std::vector<char>&, const std::vector<char>&,
                                      const Vec2&, double, double, std::vector<double>&);
template void excess_pore_pressure<3>(const std::vector<Vec3>&, const std::vector<double>&,
                                      const std::vector<char>&, const std::vector<char>&,
                                      const Vec3&, double, double, std::vector<double>&);

}  // namespace sph::physics
