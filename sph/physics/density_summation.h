#pragma once
// Density by kernel summation, book eq. 2.51 (and 2.15): rho_i = sum_j m_j W_ij, self included.
// The normalised form 2.52 divides by the Shepard sum sum_j (m_j / rho_j) W_ij, which restores
// the density of particles with a truncated support (free surface, material interfaces).
#include <vector>

#include "sph/neighbors/pair_list.h"

namespace sph::physics {

template <class V>
void density_summation(const neighbors::PairListOf<V>& pairs, const std::vector<double>& m,
                       std::vector<double>& rho_out);
// The summation over the partners flagged in `among` alone, for the rows flagged there (other
// rows untouched), in the order of density_summation: a flagged particle none of whose
// partners is unflagged gets the same bits from either.
template <class V>
void density_summation_among(const neighbors::PairListOf<V>& pairs, const std::vector<double>& m,
                             const std::vector<char>& among, std::vector<double>& rho_out);
// (rho_out must not be rho_old.)
template <class V>
void density_summation_normalised(const neighbors::PairListOf<V>& pairs,
                                  const std::vector<double>& m,
                                  const std::vector<double>& rho_old,
                                  std::vector<double>& rho_out);

// The number density sum_j W_ij of an interior particle of a square lattice of spacing dx
// (the reference n0 of eq. 2.43): masses m = rho0 / n0 give summation density rho0 there.
double lattice_number_density(const kernels::Kernel2& kernel, double dx);
// The same sum over a cubic lattice (3D) [1/m3].
double lattice_number_density(const kernels::Kernel3& kernel, double dx);

}  // namespace sph::physics
