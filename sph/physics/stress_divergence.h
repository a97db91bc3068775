#pragma once
// The stress term of the solid momentum equation, book eq. 2.59:
//   dv_i/dt += sum_j m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) . grad_i W_ij
// (Cauchy stress, tension positive). In 2D the in-plane components sxx, syy, sxy act and szz
// is carried by the constitutive law only; in 3D all six act. The symmetric form conserves
// linear momentum exactly and vanishes for a uniform stress on a uniform lattice.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// acc_i += the sum above for each particle with active[i]; stress and density of every
// particle (boundary particles included: they carry the stress the scheme gives them).
template <class V>
void add_stress_divergence(const neighbors::PairListOf<V>& pairs, const std::vector<double>& m,
                           const std::vector<double>& rho, const StressFields& stress,
                           const std::vector<char>& active, std::vector<V>& acc);

}  // namespace sph::physics
