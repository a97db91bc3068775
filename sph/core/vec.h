#pragma once
// The vector type of a dimension: Vec<2> is Vec2, Vec<3> is Vec3. Code written once for both
// dimensions is templated on D (or on the vector type V, with V::kDim).
#include "sph/core/vec2.h"
#include "sph/core/vec3.h"

namespace sph {

template <int D>
struct VecOf;
template <>
struct VecOf<2> {
  using type = Vec2;
};
template <>
struct VecOf<3> {
  using type = Vec3;
};
template <int D>
using Vec = typename VecOf<D>::type;

}  // namespace sph
