#pragma once
// Initial velocity profiles a scene can give a material (`velocity_profile` in the scene file).
//
// cantilever: the first bending mode of a plate clamped at one end, the initial condition of
// the oscillating plate of Gray, Monaghan and Swift (2001, Comput. Methods Appl. Mech. Eng.
// 190, 6641-6662, eq. 33):
//   v_y(x) = V_f c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,   kL = 1.875,
//   M = sin kL + sinh kL,  N = cos kL + cosh kL,  Q = 2 (cos kL sinh kL - sin kL cosh kL),
// x measured from the clamp, c0 = sqrt(E / rho); v_y(L) = V_f c0 and v_y(0) = 0.
//
// axial: the first longitudinal mode of a bar clamped at one end and free at the other,
//   v_x(x) = V0 sin(pi x / (2 L)),
// x measured from the clamp; v_x(L) = V0 and v_x(0) = 0 (the mode shape of the wave equation
// u_tt = c^2 u_xx with u(0) = 0 and u_x(L) = 0).
namespace sph::geometry {

// kL of the first mode of a clamped-free beam (the root of cos kL cosh kL = -1).
constexpr double kCantileverKL = 1.875;

// v_y at distance x from the clamp (0 for x < 0: the clamp does not move).
double cantilever_mode1_velocity(double x, double length, double vf, double c0);

// v_x at distance x from the clamp (0 for x < 0; V0 beyond the free end x = L).
double bar_mode1_velocity(double x, double length, double v0);

}  // namespace sph::geometry
