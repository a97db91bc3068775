#include "sph/analysis/thin_film.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph::analysis {

ThinFilm::ThinFilm(const ThinFilmBox& box) : box_(box) {
  if (!(box.length > 0 && box.depth > 0 && box.density > 0 && box.viscosity > 0) || box.cells < 4 ||
      !box.force)
    throw std::invalid_argument("thin film: length, depth, density, viscosity and force are needed");
  dx_ = box.length / box.cells;
  h_.assign(box.cells, box.depth);
  G_.assign(box.cells + 1, 0.0);
  q_.assign(box.cells + 1, 0.0);
}

void ThinFilm::fluxes(double t) {
  double gx = 0.0, gz = 0.0;
  box_.force(t, gx, gz);
  const int n = cells();
  const double c = box_.density / (3.0 * box_.viscosity);
  q_[0] = q_[n] = 0.0;
  for (int f = 1; f < n; ++f) {
    const double hf = 0.5 * (h_[f - 1] + h_[f]);
    G_[f] = gx - std::abs(gz) * (h_[f] - h_[f - 1]) / dx_;
    q_[f] = c * G_[f] * hf * hf * hf;
  }
  // The walls: no flux; G there from the neighbouring face (the velocity profile's shape).
  G_[0] = G_[1];
  G_[n] = G_[n - 1];
}

double ThinFilm::height(double x) const {
  const double s = x / dx_ - 0.5;
  const int n = cells();
  if (s <= 0) return h_[0];
  if (s >= n - 1) return h_[n - 1];
  const int i = static_cast<int>(s);
  const double a = s - i;
  return (1 - a) * h_[i] + a * h_[i + 1];
}

void ThinFilm::velocity(double x, double z, double& u, double& w) const {
  const int n = cells();
  const double k = box_.density / box_.viscosity;
  // G and h at x from the faces (G) and the cells (h); dF/dx of F = G (h z^2/2 - z^3/6) by
  // the difference across the cell holding x.
  const int c = std::clamp(static_cast<int>(x / dx_), 0, n - 1);
  const double a = std::clamp(x / dx_ - c, 0.0, 1.0);
  const double G = (1 - a) * G_[c] + a * G_[c + 1];
  const double h = height(x);
  u = k * G * (h * z - 0.5 * z * z);
  auto F = [&](int face) {
    const double hf = face == 0 ? h_[0] : face == n ? h_[n - 1] : 0.5 * (h_[face - 1] + h_[face]);
    // At the walls the flux is 0: there is no along-floor flow, so F = 0 there.
    if (face == 0 || face == n) return 0.0;
    return G_[face] * (hf * z * z / 2 - z * z * z / 6);
  };
  w = -k * (F(c + 1) - F(c)) / dx_;
}

void ThinFilm::advance_to(double t_end, std::vector<ThinFilmPoint>& points) {
  const int n = cells();
  while (t_ < t_end - 1e-12) {
    double hmax = 0.0;
    for (double h : h_) hmax = std::max(hmax, h);
    double gx = 0.0, gz = 0.0;
    box_.force(t_, gx, gz);
    const double D = box_.density * std::abs(gz) * hmax * hmax * hmax / (3.0 * box_.viscosity);
    double dt = D > 0 ? 0.2 * dx_ * dx_ / D : t_end - t_;
    dt = std::min({dt, t_end - t_, 1e-3});
    fluxes(t_);
    for (ThinFilmPoint& p : points) {
      // Midpoint rule on the frozen field of this step.
      double u, w;
      velocity(p.x, p.z, u, w);
      double u2, w2;
      velocity(p.x + 0.5 * dt * u, p.z + 0.5 * dt * w, u2, w2);
      p.x += dt * u2;
      p.z += dt * w2;
      p.speed = std::hypot(u2, w2);
    }
    for (int i = 0; i < n; ++i) h_[i] -= dt * (q_[i + 1] - q_[i]) / dx_;
    t_ += dt;
  }
  fluxes(t_);
  for (ThinFilmPoint& p : points) {
    double u, w;
    velocity(p.x, p.z, u, w);
    p.speed = std::hypot(u, w);
  }
}

}  // namespace sph::analysis
