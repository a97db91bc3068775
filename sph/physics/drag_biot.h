#pragma once
// The soil-water interaction force of Biot's mixture theory, book eqs. 6.6-6.7:
//   R = n^2 rho_w g / k (v_w - v_s)   per unit volume of the mixture
// (n porosity, rho_w the water's density, k the permeability [m/s], g the unit of k), with
// "the other phase's velocity interpolated at each particle" (6.6).
//
// Where it acts. At every particle p of either phase (the points where the phases are),
// both phases' velocities are interpolated with the same kernel, as Shepard averages
//   v~own(p) = sum_own b_pj v_j,   b_pj = V_j W_pj / S_own(p)   (p itself among the j)
//   v~other(p) = sum_other a_pi v_i,   a_pi = V_i W_pi / S_other(p),
// and the drag dissipates  Phi = C/2 sum_p V_p phi_p |delta_p|^2,  C = n^2 rho_w g / k, with
//   delta_p = theta v~own(p) + (1 - theta) v_p - v~other(p),
// phi_p = min(1, S_other(p) / S_own(p)) / 2 (the other phase's share of the support: 0 in dry
// soil and in free water; half, since both phases' points count). The force on each particle
// is -dPhi/dv.
// - Both interpolants smooth a common velocity field in the same way, so phases that move
//   together feel only the (1 - theta) part of the drag's smoothing error. The pair form used
//   before, C V_i V_j W_ij (v_j - v_i), compared a particle's own velocity with the other
//   phase's kernel average: for a common field it left C kappa h^2 / 2 lap v (kappa h^2 the
//   kernel's second moment), a spurious viscosity C kappa h^2 / 2 that grows as 1/k: about
//   600 Pa s in 6.2.3 at k = 1e-4 m/s, 7e7 Pa s in the embankment of 6.4 at k = 1e-6.
// - With theta = 1 the relative modes that the averages smooth away (a checkerboard of
//   seepage) would feel no drag. The own values' share 1 - theta damps them at the rate
//   (1 - theta)^2 lambda dt = 0.2 per solve (dt the solve's interval, the step), lambda the
//   drag's relaxation rate; it leaves (1 - theta)^2 of the old smoothing viscosity, about
//   0.2 kappa h^2 n rho_w / (2 dt): the size of a weak artificial viscosity. theta = 0 where
//   lambda dt <= 0.2.
// - Shepard weights sum to one, so the forces sum to zero exactly: momentum is kept to
//   round-off. A uniform relative velocity u feels C u per unit volume (Darcy), the kernel's
//   truncation at floors and free surfaces cancelling in the normalised averages.
//
// It is applied by backward Euler over dt: the velocities u solve (M + dt K) u = M v, K the
// symmetric positive semi-definite matrix of Phi, by conjugate gradients (warm-started from
// the last solve's change u - v, to a relative residual of 1e-8), and each particle then
// takes the impulse -dt (K u)_i. The preconditioner is the diagonal, or, in 2D where the drag
// is stiff (lambda dt > 20), a sparse LDL^T factorisation of M + dt K made at some step and
// kept while the solve needs at most 6 iterations with it (the matrix changes slowly as the
// particles move): the embankment of 6.4 then takes about 5 iterations a solve, against 341
// with the diagonal (measured at half the step). The impulses sum to zero whatever the
// residual. Backward Euler is stable at any step (for k -> 0 the phases move together), and
// "kick by the other forces, then drag" leaves a steady seepage at exactly its Darcy value
// a / lambda: the pair-by-pair exponential used before gave
// (a dt / 2) coth(lambda dt / 2) there, too fast by (lambda dt)^2 / 12 for small lambda dt
// and by lambda dt / 2 for large. Phases moving together are nearly K's null space, so the
// spectrum falls in two clusters (about 1 and 1 + lambda dt) and the solve needs few
// iterations.
#include <memory>
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"

namespace sph::physics {

struct DragSolve {
  int iterations = 0;
  double residual = 0.0;   // relative, in the Jacobi norm
};

// The sparse factorisation of M + dt K kept as the solve's preconditioner (2D).
struct DragFactor;

template <class V>
struct BiotDragWork {
  std::vector<V> u, r, z, p, q, delta, Ku;
  std::vector<V> change;   // u - v of the last solve: the next one's warm start
  std::vector<V> y;        // the factorisation's sweeps
  std::vector<double> diag, s_own, s_other, phi, own;
  // The stencils of B (delta = B u) and of its weighted transpose, row i from row_start[i],
  // b_count[i] / bt_count[i] entries long.
  std::vector<int> row_start, b_count, bt_count, b_col, bt_col;
  std::vector<double> b_val, bt_val;
  // The stencils (with the supports, phi, theta and the diagonal) hold for the configuration
  // and the dt they were made for: the caller sets stencils_valid = false whenever particles
  // move or their masses, densities or pairs change; another dt or count makes them again.
  bool stencils_valid = false;
  double stencils_dt = 0.0;
  double largest_lambda_dt = 0.0;
  // 2D: a factorisation of an earlier M + dt K, used while it keeps the iterations few and
  // made again when it does not (or when the particles change).
  std::shared_ptr<DragFactor> factor;
  int factor_n = -1;
  long factorisations = 0;
};

// cross: full rows of the soil-water pairs (a soil particle's water neighbours and a water
// particle's soil neighbours); water_pairs, soil_pairs: each phase's rows of its own (and
// wall) neighbours, with W0 = W(0); phase: 0 wall, 1 water, 2 soil. inverse_mass: 1 / m
// (positive); volume: mixture volumes m / rho; lambda_dt: the drag's relaxation rate times
// dt (it sets theta). scale (optional, one factor per particle): the drag coefficient and
// lambda at each point times that factor (soil layers: (n_p / n)^2 k / k_p, the point's
// porosity and permeability against the coefficient's). Throws std::runtime_error if the solve does not reach its
// tolerance.
template <class V>
DragSolve apply_biot_drag(const neighbors::PairListOf<V>& cross,
                          const neighbors::PairListOf<V>& water_pairs,
                          const neighbors::PairListOf<V>& soil_pairs,
                          const std::vector<char>& phase, const std::vector<double>& inverse_mass,
                          const std::vector<double>& volume, double coefficient, double lambda_dt,
                          double dt, std::vector<V>& v, BiotDragWork<V>& work,
                          const std::vector<double>* scale = nullptr);

}  // namespace sph::physics
