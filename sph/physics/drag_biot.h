#pragma once
// The soil-water interaction force of Biot's mixture theory, book eqs. 6.6-6.7:
//   R = n^2 rho_w g / k (v_w - v_s)   per unit volume of the mixture
// (n porosity, rho_w the water's density, k the permeability [m/s], g the unit of k). In SPH it
// acts between each soil particle i and each water particle j as the pair force
//   F_ij = C V_i V_j W_ij (v_j - v_i),   C = n^2 rho_w g / k,
// whose sum over j is C V_i (v^sf_i - v_i sum_j V_j W_ij): the book's v^sf = sum_j m_j v_j /
// rho_j W_ij (6.6), and equally for the water (6.7), with the two totals equal and opposite.
//
// It is applied implicitly, pair by pair: over dt the relative velocity of the pair relaxes as
// the two-body solution exp(-c (1/m_i + 1/m_j) dt), c = C V_i V_j W_ij, and the two particles
// get equal and opposite impulses. The pairs are swept in order (each sees the velocities the
// earlier ones left: a Gauss-Seidel sweep), so momentum is kept to round-off and no step size
// is unstable: for k -> 0 the phases move together.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"

namespace sph::physics {

// Over the rows of the particles with soil[i] != 0 in `cross` (their water neighbours):
// v changes for both particles of every pair. inverse_mass: 1 / m, 0 for a particle held
// fixed (it gives impulses and takes none); volume: mixture volumes m / rho.
template <class V>
void apply_biot_drag(const neighbors::PairListOf<V>& cross, const std::vector<char>& soil,
                     const std::vector<double>& inverse_mass, const std::vector<double>& volume,
                     double coefficient, double dt, std::vector<V>& v);

}  // namespace sph::physics
