#pragma once
// The lubrication (thin-film) solution of a Newtonian layer in a closed container whose body
// force turns or shakes (book 6.3, Hamada's tilted box): the reference of the tilted-layer
// validation. With x along the floor, z across it, a no-slip floor, a stress-free surface
// h(x, t) and the layer thin against its length (h/L = 0.11 in Hamada's box) and slow
// (Reynolds number rho u h / eta below 0.1), the along-floor velocity is the half-Poiseuille
// profile
//   u(x, z) = G (h z - z^2 / 2) rho / eta,   G = g_x - |g_z| dh/dx,
// the flux q = rho G h^3 / (3 eta), and the surface follows
//   dh/dt + dq/dx = 0,   q = 0 at both end walls
// (Oron, Davis and Bankoff 1997, eq. 2.26 without surface tension; Huppert 1982). The steady
// state is the level surface dh/dx = g_x / |g_z|. The equation is solved by finite volumes,
// explicit in time within its diffusive bound; material points move with u and with the
// w = -d/dx (rho G (h z^2/2 - z^3/6) / eta) that continuity gives.
#include <functional>
#include <vector>

namespace sph::analysis {

struct ThinFilmBox {
  double length = 1.0;        // inner length of the container [m]
  double depth = 0.1;         // initial uniform layer depth [m]
  double density = 1000.0;    // [kg/m3]
  double viscosity = 1.0;     // [Pa s]
  // Body force along the floor and across it at time t [m/s2] (gz < 0: into the floor).
  std::function<void(double t, double& gx, double& gz)> force;
  int cells = 400;
};

struct ThinFilmPoint {
  double x = 0.0, z = 0.0;    // position (z above the floor) [m]
  double speed = 0.0;         // |(u, w)| at the last time [m/s]
};

class ThinFilm {
 public:
  explicit ThinFilm(const ThinFilmBox& box);
  // Advances to time t (>= the present time); the points given move with the layer.
  void advance_to(double t, std::vector<ThinFilmPoint>& points);
  double time() const { return t_; }
  // Surface height at x (linear between cell centres, the end cells' values at the walls).
  double height(double x) const;
  // Along-floor and across-floor velocity at (x, z).
  void velocity(double x, double z, double& u, double& w) const;
  int cells() const { return static_cast<int>(h_.size()); }
  double cell_size() const { return dx_; }

 private:
  void fluxes(double t);      // face fluxes q_ and face G_ for the present h_
  ThinFilmBox box_;
  double dx_, t_ = 0.0;
  std::vector<double> h_;     // cell-centred heights
  std::vector<double> G_;     // G at the faces (0 and n: the walls)
  std::vector<double> q_;     // flux at the faces
};

}  // namespace sph::analysis
