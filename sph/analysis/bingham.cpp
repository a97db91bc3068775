#include "sph/analysis/bingham.h"

#include <algorithm>
#include <cmath>

namespace sph::analysis {

double bingham_poiseuille(double s, double H, double rho, double g, double eta0, double tau_y) {
  const double s0 = tau_y / (rho * g);
  if (s0 >= H) return 0.0;
  const double a = std::max(std::abs(s), s0);
  if (a >= H) return 0.0;
  return (rho * g * (H * H - a * a) / 2.0 - tau_y * (H - a)) / eta0;
}

double yield_deposit_height(double x, double L, double k) {
  return x >= L ? 0.0 : std::sqrt(2.0 * k * (L - x));
}

double yield_deposit_front(double half_area, double k) {
  return std::pow(1.5 * half_area / std::sqrt(2.0 * k), 2.0 / 3.0);
}

double sliding_block_acceleration(double g_along, double g_normal, double tan_delta) {
  return std::max(0.0, g_along - g_normal * tan_delta);
}

std::vector<double> column_heights(const std::vector<Vec2>& x, double x0, double dx, int columns,
                                   double bed_y) {
  std::vector<double> h(columns, 0.0);
  for (const Vec2& p : x) {
    const int c = static_cast<int>(std::floor((p.x - x0) / dx));
    if (c < 0 || c >= columns) continue;
    h[c] = std::max(h[c], p.y - bed_y + 0.5 * dx);
  }
  return h;
}

std::vector<double> folded_column_heights(const std::vector<Vec2>& x, double xc, double dx,
                                          int columns, double bed_y) {
  std::vector<Vec2> folded;
  folded.reserve(x.size());
  for (const Vec2& p : x) folded.push_back({xc + std::abs(p.x - xc), p.y});
  return column_heights(folded, xc, dx, columns, bed_y);
}

}  // namespace sph::analysis
