#pragma once
// Modified Cam-Clay, EP = 3 (book 4.5.1; Roscoe and Burland 1968), for effective stress.
// Soil convention here: p = -(sxx + syy + szz)/3 is compression positive, q = sqrt(3 J2).
//
//   yield surface   f = q^2 + M^2 p (p - p_c) = 0
//   elasticity      K = (1 + e) p / kappa,  G = 3K (1 - 2nu) / (2 (1 + nu))  (nu constant)
//   hardening       dp_c = p_c (1 + e) / (lambda - kappa) d eps_v^p  (compaction positive)
//   flow            associated, d eps^p = d gamma df/dsigma
//   void ratio      1 + e = (1 + e_n) exp(-d eps_v)        (d eps_v compaction positive)
//   initial state   isotropic p0, p_c0 = OCR p0, e = e0.
//
// Misprint corrected: eq. 4.23 prints q^2/p^2 + M^2 p (1 - p0/p) = 0, which is dimensionally
// inconsistent; the Modified Cam-Clay ellipse is q^2 + M^2 p (p - p_c) = 0 (equivalently
// q^2/p^2 + M^2 (1 - p_c/p) = 0), with p_c the preconsolidation pressure (the book's p0 there).
//
// Integration (modified_cam_clay_update): the strain increment is split into n equal
// sub-increments so that each changes ln p (elastically) and q/p by at most ~0.1; each
// sub-increment is an implicit (backward-Euler, closest-point) return with the volumetric
// laws integrated exactly in ln p and ln p_c:
//   p   = p_tr exp(-v x / kappa),   p_tr = p_n exp(v d eps_v / kappa),   v = 1 + e_n
//   p_c = p_cn exp(v x / (lambda - kappa)),    x = d eps_v^p = d gamma M^2 (2p - p_c)
//   s   = s_tr / (1 + 6 G d gamma)   (G at the start of the sub-increment)
// and f(p, q, p_c) = 0 is solved for the scaled multiplier t = 6G dgamma / (1 + 6G dgamma) in
// [0, 1) by bracketed (Illinois) root finding, the inner equation for x likewise, kept
// in the exact bracket [0, ln(2 p_tr / p_cn) / (v/kappa + v/(lambda - kappa))]. Under constant volume
// this keeps kappa ln(p/p0) + (lambda - kappa) ln(p_c/p_c0) = 0 exactly for any step size, so
// undrained paths end on the closed-form critical state p_f = p0 (p_c0 / (2 p0))^Lambda,
// Lambda = (lambda - kappa) / lambda, q_f = M p_f.
// p and p_c are kept within [p_min, p_max] (p' -> 0 has no stiffness: p_min is the floor the
// law restarts from), so no input gives NaN.
// 3D: the same update on the full tensor (Stress3); the 2D one is its plane-strain case.
#include "sph/physics/stress3.h"

namespace sph::physics {

struct CamClay {
  double lambda = 0.2;        // compression index (ln p)
  double kappa = 0.05;        // swelling index
  double M = 1.2;             // critical state stress ratio
  double poisson = 0.3;       // nu (constant)
  double p_min = 1.0;         // floor for p and p_c [Pa]
  double p_max = 1.0e12;      // ceiling for p and p_c [Pa]
  int max_substeps = 200;
  double substep_size = 0.1;  // largest change of ln p or q/p per sub-increment
};

template <class S>
struct CamClayStateOf {
  S stress;                   // effective Cauchy stress, tension positive
  double pc = 0.0;            // preconsolidation pressure p_c [Pa]
  double e = 1.0;             // void ratio
};
using CamClayState = CamClayStateOf<Stress2>;

// Throws std::invalid_argument unless 0 < kappa < lambda, M > 0, -1 < nu < 0.5.
CamClay make_cam_clay(double lambda, double kappa, double M, double poisson);
// Isotropic p0 (compression positive), p_c = OCR p0, e = e0.
CamClayState cam_clay_initial_state(double p0, double ocr, double e0);

// f = q^2 + M^2 p (p - p_c) [Pa^2]; yield_ratio = f / (M p_c)^2 is dimensionless.
double cam_clay_yield(const CamClay& m, const Stress2& s, double pc);
double cam_clay_yield(const CamClay& m, const Stress3& s, double pc);
// K = (1 + e) p / kappa (p floored at p_min).
double cam_clay_bulk_modulus(const CamClay& m, double p, double e);
// Undrained critical state from an isotropic start: p_f = p0 (p_c0 / (2 p0))^Lambda.
double cam_clay_undrained_critical_p(const CamClay& m, double p0, double pc0);

template <class S>
struct CamClayResultOf {
  CamClayStateOf<S> state;
  bool plastic = false;
  int substeps = 0;
  double plastic_shear = 0.0;        // equivalent deviatoric plastic strain increment
  double plastic_volumetric = 0.0;   // d eps_v^p, compaction positive
};
using CamClayResult = CamClayResultOf<Stress2>;

CamClayResult modified_cam_clay_update(const CamClay& m, const CamClayState& in,
                                       const Strain2& de);
CamClayResultOf<Stress3> modified_cam_clay_update(const CamClay& m,
                                                  const CamClayStateOf<Stress3>& in,
                                                  const Strain3& de);

}  // namespace sph::physics
