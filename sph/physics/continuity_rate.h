#pragma once
// The rate form of the continuity equation, book eq. 2.55:
//   d rho_i / dt = sum_j m_j (v_i - v_j) . grad_i W_ij
// Unlike the summation (2.51), it keeps the density of particles with a truncated support
// (free surfaces, the edges of a column) at rho0 as long as the material does not compress.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"

namespace sph::physics {

template <class V>
void continuity_rate(const neighbors::PairListOf<V>& pairs, const std::vector<double>& m,
                     const std::vector<V>& v, std::vector<double>& drho_dt);

}  // namespace sph::physics
