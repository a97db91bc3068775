#pragma once
// The soil-water interaction force of Biot's mixture theory, book eqs. 6.6-6.7:
//   R = n^2 rho_w g / k (v_w - v_s)   per unit volume of the mixture
// (n porosity, rho_w the water's density, k the permeability [m/s], g the unit of k). In SPH it
// acts between each soil particle i and each water particle j as the pair force
//   F_ij = C V_i V_j W_ij (v_j - v_i),   C = n^2 rho_w g / k,
// whose sum over j is C V_i (v^sf_i - v_i sum_j V_j W_ij): the book's v^sf = sum_j m_j v_j /
// rho_j W_ij (6.6), and equally for the water (6.7), with the two totals equal and opposite.
//
// It is applied by backward Euler over dt, all pairs at once: the velocities u solve
//   m_i u_i + dt sum_j c_ij (u_i - u_j) = m_i v_i,   c_ij = C V_i V_j W_ij,
// a symmetric positive definite system solved by conjugate gradients (Jacobi-preconditioned,
// warm-started from the last solve's change u - v, to a relative residual of 1e-10). Each
// pair then passes the equal and opposite impulse dt c_ij (u_j - u_i), so that momentum is
// kept to round-off whatever the solver's residual. Backward Euler is stable at any step (for k -> 0 the phases move together), and a step "kick by the other
// forces, then drag" leaves a steady seepage at exactly its Darcy value a / lambda: the
// pair-by-pair exponential it replaces gave (a dt / 2) coth(lambda dt / 2) there, too fast by
// (lambda dt)^2 / 12 for small lambda dt and by lambda dt / 2 for large (docs/physics.md).
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"

namespace sph::physics {

struct DragSolve {
  int iterations = 0;
  double residual = 0.0;   // relative, in the Jacobi norm
};

template <class V>
struct BiotDragWork {
  std::vector<V> u, r, z, p, q;
  std::vector<V> change;   // u - v of the last solve: the next one's warm start
  std::vector<double> diag;
};

// Over the pairs of `cross` (full rows: soil i sees its water j and j sees i); `soil` marks
// the rows whose pairs pass the impulses (each pair once). inverse_mass: 1 / m, 0 for a
// particle held fixed (it gives impulses and takes none); volume: mixture volumes m / rho.
// Throws std::runtime_error if the solve does not reach its tolerance.
template <class V>
DragSolve apply_biot_drag(const neighbors::PairListOf<V>& cross, const std::vector<char>& soil,
                          const std::vector<double>& inverse_mass,
                          const std::vector<double>& volume, double coefficient, double dt,
                          std::vector<V>& v, BiotDragWork<V>& work);

}  // namespace sph::physics
