#pragma once
// Columns across gravity: a point's column is its cell (of width dx) along one axis across the
// downward unit vector in 2D, two in 3D. fc takes depths below a surface per column, the
// excess pore pressure its water surface.
#include <utility>

#include "sph/core/vec.h"

namespace sph::geometry {

using Column = std::pair<long, long>;

struct GravityColumns {
  Vec2 across2;
  Vec3 e1, e2;
  double dx = 0.0;
  long cell(double d) const;
  Column of(Vec2 x) const { return {cell(dot(x, across2)), 0}; }
  Column of(Vec3 x) const { return {cell(dot(x, e1)), cell(dot(x, e2))}; }
};

// down: the unit vector along gravity.
GravityColumns columns_across(Vec2 down, double dx);
GravityColumns columns_across(Vec3 down, double dx);

}  // namespace sph::geometry
