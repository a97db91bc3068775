#pragma once
// Linear (hypo)elasticity in plane strain, EP = 1: Hooke's law of eqs. 2.65-2.70.
//
//   lambda = nu E / ((1 + nu)(1 - 2 nu))   (eq. 2.68),   G = mu = E / (2 (1 + nu))   (eq. 2.69)
//   d sxx = (lambda + 2G) d exx + lambda d eyy
//   d syy = lambda d exx + (lambda + 2G) d eyy
//   d szz = lambda (d exx + d eyy)                 (plane strain: d ezz = 0, szz is kept)
//   d sxy = 2G d exy = G d gamma_xy
// and in 3D the full isotropic law d sigma = lambda tr(d eps) I + 2G d eps.
//
// Misprints corrected: eqs. 2.70 and 2.71 print mu in the off-diagonal normal terms, where the
// isotropic stiffness of eq. 2.67 has lambda; and eq. 2.71's matrix has the shear modulus in
// the wrong column (it multiplies gamma_xy, not exx/eyy). The form above follows eq. 2.67.
#include "sph/physics/stress3.h"

namespace sph::physics {

struct ElasticModuli {
  double lambda = 0.0;   // Lame's first parameter [Pa]
  double G = 0.0;        // shear modulus mu [Pa]
  double K = 0.0;        // bulk modulus lambda + 2G/3 [Pa]
};

// From Young's modulus and Poisson's ratio (eqs. 2.68, 2.69). Throws std::invalid_argument
// unless E > 0 and -1 < nu < 0.5.
ElasticModuli elastic_moduli(double young, double poisson);
// From bulk modulus and Poisson's ratio (Cam-Clay: K depends on p', nu is constant).
// G = 3K (1 - 2nu) / (2 (1 + nu)). K <= 0 gives zero moduli; no throw.
ElasticModuli elastic_moduli_from_bulk(double bulk, double poisson);

// The stress increment C : d eps (the eqs. above).
Stress2 hooke_increment(const ElasticModuli& m, const Strain2& de);
// sigma + C : d eps; the EP = 1 law for jaumann_step.
Stress2 linear_elastic_update(const ElasticModuli& m, const Stress2& s, const Strain2& de);
Stress3 hooke_increment(const ElasticModuli& m, const Strain3& de);
Stress3 linear_elastic_update(const ElasticModuli& m, const Stress3& s, const Strain3& de);

}  // namespace sph::physics
