#pragma once
// Elastic-perfectly-plastic Drucker-Prager law, EP = 2 (book eqs. 2.86-2.91), with a
// non-associated flow rule (dilatancy angle psi) and a tension cut-off.
//
// Yield function, tension positive, I1 = sxx + syy + szz, J2 = s:s / 2:
//   f = alpha_phi I1 + sqrt(J2) - k_c <= 0
//   alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),   k_c = 3 c / sqrt(9 + 12 tan^2 phi)
// (eqs. 2.90, 2.91). These are the constants that make the Drucker-Prager cone coincide with
// Mohr-Coulomb under plane strain at failure (plane-strain matching, as used by Bui et al.
// 2008 for SPH soil); for phi = 0 the law is von Mises with k_c = c (Tresca's c in plane
// strain). Plastic potential g = alpha_psi I1 + sqrt(J2), alpha_psi from psi by the same
// formula (psi = phi: associated).
//
// Misprint corrected: eq. 2.86 writes f = q + alpha p - kappa with q = sqrt(3 J2) (2.88) and
// p = I1/3 (2.87); the constants of 2.90-2.91 belong to the form alpha I1 + sqrt(J2) - k used
// here (in the book's variables: q + 3 sqrt(3) alpha p - sqrt(3) k, not q + alpha p - kappa).
//
// Return mapping (exact for linear elasticity and the cone, no iteration), from the elastic
// trial sigma_tr = sigma + C : d eps:
//   cone:    d lambda = f_tr / (9 K alpha_phi alpha_psi + G),
//            sqrt(J2) = sqrt(J2_tr) - G d lambda,  I1 = I1_tr - 9 K alpha_psi d lambda
//   apex:    if the cone return would give sqrt(J2) < 0: I1 = k_c / alpha_phi, s = 0
//   tension: the mean stress I1/3 may not exceed T = min(tension_cutoff, apex mean stress);
//            if it would, it is set to T and sqrt(J2) to min(sqrt(J2_tr), k_c - 3 alpha_phi T)
//            (return to the cut-off plane, or to the cone/cut-off corner), deviator radial.
// The returned stress always satisfies f <= 0 (= 0 up to rounding when plastic) and
// I1/3 <= T.
//
// 3D: the same law on the full tensor (drucker_prager_update for Stress3), with the same
// constants: the cone of eqs. 2.90-2.91 is the plane-strain match, which in 3D lies inside the
// Mohr-Coulomb pyramid, below the cones through its extension and compression meridians (the
// book gives no 3D constants; docs/physics-ep.md).
#include "sph/physics/linear_elastic.h"
#include "sph/physics/stress3.h"

namespace sph::physics {

struct DruckerPrager {
  ElasticModuli elastic;
  double alpha_phi = 0.0;        // eq. 2.90
  double k_c = 0.0;              // eq. 2.91 [Pa]
  double alpha_psi = 0.0;        // eq. 2.90 with psi
  double tension_cutoff = 0.0;   // largest mean stress I1/3 (tension > 0) [Pa], <= apex
};

// alpha of eq. 2.90 for an angle in degrees; k of eq. 2.91.
double dp_alpha(double angle_deg);
double dp_k(double phi_deg, double cohesion);

// Throws std::invalid_argument for E <= 0, nu outside (-1, 0.5), phi outside [0, 90),
// psi outside [0, phi], c < 0.
DruckerPrager make_drucker_prager(double young, double poisson, double phi_deg,
                                  double cohesion, double psi_deg, double tension_cutoff);

// f = alpha_phi I1 + sqrt(J2) - k_c [Pa].
double dp_yield(const DruckerPrager& m, const Stress2& s);
double dp_yield(const DruckerPrager& m, const Stress3& s);
// A stress scale for relative tests of f: k_c + |alpha I1| + sqrt(J2) (never below 1 Pa).
double dp_yield_scale(const DruckerPrager& m, const Stress2& s);
double dp_yield_scale(const DruckerPrager& m, const Stress3& s);

enum class DPReturn { Elastic, Cone, Apex, Tension };

template <class S>
struct DPResultOf {
  S stress;
  DPReturn kind = DPReturn::Elastic;
  double plastic_shear = 0.0;        // equivalent deviatoric plastic strain sqrt(2/3 e:e)
  double plastic_volumetric = 0.0;   // tr(d eps^p), dilation positive
};
using DPResult = DPResultOf<Stress2>;

// Elastic predictor (linear_elastic) and return to the yield surface, for the strain
// increment de from stress s.
DPResult drucker_prager_update(const DruckerPrager& m, const Stress2& s, const Strain2& de);
DPResultOf<Stress3> drucker_prager_update(const DruckerPrager& m, const Stress3& s,
                                          const Strain3& de);

}  // namespace sph::physics
