#pragma once
// Artificial stress against the tensile instability, Monaghan (2000, J. Comput. Phys. 159,
// 290-311) in the form of Gray, Monaghan and Swift (2001, Comput. Methods Appl. Mech. Eng.
// 190, 6641-6662), book ch. 1.2 ("tensile instability"):
//   dv_i/dt += sum_j m_j f_ij^n (R_i + R_j) . grad_i W_ij,   f_ij = W(r_ij) / W(dp)
// with dp the initial particle spacing and n = 4. R_i is built in the principal frame of the
// in-plane stress: each principal component sigma'_a > 0 (tension) gives
// R'_a = -epsilon sigma'_a / rho_i^2, a compressive one gives 0 (Gray et al. 2001, eq. 22);
// R_i is R' rotated back. The term is a short-range repulsion that switches on only where the
// material is in tension, where SPH pairs otherwise clump (Swegle et al. 1995).
// Gray et al. use epsilon = 0.3 for elastic solids. In 3D the principal frame is that of the
// full stress tensor (three principal components; Eigen's closed-form 3x3 eigensolver).
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/stress3.h"

namespace sph::physics {

struct ArtificialStress {
  double epsilon = 0.3;
  double exponent = 4.0;   // n
  double W_dp = 0.0;       // W(dp, h)
};

struct StressTerm2 {
  double xx = 0.0, yy = 0.0, xy = 0.0;
};

// R_i for one particle (principal-frame construction above).
StressTerm2 artificial_stress_tensor(double epsilon, double sxx, double syy, double sxy,
                                     double rho);

// 3D: R_i of the full tensor (a symmetric tensor, Stress3-shaped).
Stress3 artificial_stress_tensor(double epsilon, const Stress3& s, double rho);

template <int D>
struct ArtificialStressTermType;
template <>
struct ArtificialStressTermType<2> {
  using type = StressTerm2;
};
template <>
struct ArtificialStressTermType<3> {
  using type = Stress3;
};
template <int D>
using ArtificialStressTerm = typename ArtificialStressTermType<D>::type;

// Fills R for every particle (boundary ones included, from the stress they carry) and adds
// the term to acc_i for active particles.
void add_artificial_stress(const ArtificialStress& as, const neighbors::PairList& pairs,
                           const std::vector<double>& m, const std::vector<double>& rho,
                           const StressFields& stress, const std::vector<char>& active,
                           std::vector<StressTerm2>& R, std::vector<Vec2>& acc);
void add_artificial_stress(const ArtificialStress& as, const neighbors::PairList3& pairs,
                           const std::vector<double>& m, const std::vector<double>& rho,
                           const StressFields& stress, const std::vector<char>& active,
                           std::vector<Stress3>& R, std::vector<Vec3>& acc);

}  // namespace sph::physics
