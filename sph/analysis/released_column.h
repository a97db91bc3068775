#pragma once
// The first instant of a dam break: a column of width a and height H at rest against a wall
// (x = 0) on a bed (y = 0), released at t = 0. Its pressure at t = 0+ solves Laplace's equation
// with p = 0 on the free faces (x = a, y = H), dp/dy = -rho g on the bed and dp/dx = 0 at the
// wall. With q = p + rho g (y - H) = sum_n A_n cosh(k_n x) cos(k_n y), k_n = (2n + 1) pi / (2H),
// the horizontal acceleration is
//   a_x(x, y) = sum_n 2 g sinh(k_n x) cos(k_n y) / (H k_n cosh(k_n a)),
// infinite at the toe (x = a, y = 0), zero at the top corner and at the wall. For t << sqrt(H/g)
// a particle has moved a_x t^2 / 2 (the leading order of the early stage; Korobkin and Yilmaz
// 2009, J. Eng. Math. 63, resolve the toe). For a -> infinity the face's value is the classical
// a_x(a, y) = (2 g / pi) ln cot(pi y / (4 H)).
namespace sph::analysis {

// a_x(x, y) of the released column [m/s2], from `terms` terms of the series (0 <= x <= a,
// 0 < y <= H).
double released_column_acceleration_x(double x, double y, double a, double H, double g,
                                      int terms = 20000);

}  // namespace sph::analysis
