#pragma once
// Analytical references of the Bingham (NNB = 2) validation cases.
#include <vector>

#include "sph/core/vec2.h"

namespace sph::analysis {

// Plane Poiseuille flow of a Bingham fluid between no-slip walls a distance 2H apart, driven
// by the body force rho g along the channel (Bird, Dai and Yarusso 1983). With s the distance
// from the centre line and s0 = tau_y / (rho g) the plug half-width (s0 < H):
//   u(s) = [rho g (H^2 - s^2) / 2 - tau_y (H - s)] / eta0   for s0 <= s <= H,
//   u(s) = u(s0)                                             in the plug |s| < s0;
// zero flow when s0 >= H. Newtonian (tau_y = 0): rho g (H^2 - s^2) / (2 eta0).
double bingham_poiseuille(double s, double H, double rho, double g, double eta0, double tau_y);

// The static shallow-layer deposit of a yield-stress fluid on a no-slip bed (Liu and Mei 1989;
// the balance rho g h dh/dx = -tau_y): h(x) = sqrt(2 k (L - x)), k = tau_y / (rho g), front at
// x = L. From the centre x = 0 of a symmetric deposit of half-area A: A = (2/3) sqrt(2k) L^1.5.
double yield_deposit_height(double x, double L, double k);
double yield_deposit_front(double half_area, double k);

// A rigid block on a plane with Coulomb friction delta (wall_friction_coulomb.h), the plane
// drawn level with gravity g_along down it and g_normal into it: it slides with
//   a = g_along - g_normal tan(delta)  when that is positive (g sin(theta) - g cos(theta) tan(delta)
//   on a slope theta), and stays at rest otherwise (a = 0).
double sliding_block_acceleration(double g_along, double g_normal, double tan_delta);

// Surface height of a set of particles in columns of width dx from x0: for each column the
// largest y + dx/2 (0 where the column is empty). Column c covers [x0 + c dx, x0 + (c+1) dx).
std::vector<double> column_heights(const std::vector<Vec2>& x, double x0, double dx, int columns,
                                   double bed_y = 0.0);

// The same for a deposit symmetric about x = xc, folded onto its right half: column c covers
// |x - xc| in [c dx, (c+1) dx), and takes the higher of the two sides.
std::vector<double> folded_column_heights(const std::vector<Vec2>& x, double xc, double dx,
                                          int columns, double bed_y = 0.0);

}  // namespace sph::analysis
