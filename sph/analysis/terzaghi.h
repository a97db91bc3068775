#pragma once
// Terzaghi's one-dimensional consolidation of a layer of thickness H drained at its top and
// impermeable at its base, for the self-weight start: the pore water carries the layer's
// buoyant weight at t = 0 (excess pore pressure u0 = gamma' z, z the depth below the top).
// Series solution of du/dt = c_v d2u/dz2, u(0, t) = 0, du/dz(H, t) = 0:
//   u(z, T) = sum_m 2 gamma' H (-1)^m / M^2 sin(M z / H) exp(-M^2 T),  M = pi (2m + 1) / 2
//   U(T) = 1 - sum_m 4 (-1)^m / M^3 exp(-M^2 T)   (degree of consolidation: settlement over
//                                                   its final value m_v gamma' H^2 / 2)
// with T = c_v t / H^2. For a compressible pore water (bulk modulus K_w) and incompressible
// grains, c_v = k / (gamma_w (m_v + n / K_w)), m_v = 1 / E_oed (Biot 1941; Verruijt, Soil
// Mechanics, ch. 15).
namespace sph::analysis {

// u / (gamma' H) at depth ratio z / H.
double terzaghi_excess_self_weight(double z_over_h, double time_factor);
double terzaghi_degree_self_weight(double time_factor);
// c_v [m2/s] from the permeability k [m/s], gamma_w = rho_w g, the constrained modulus E_oed,
// porosity n and the water's bulk modulus K_w (infinite: pass 0).
double consolidation_coefficient(double k, double gamma_w, double e_oed, double porosity,
                                 double k_water);

}  // namespace sph::analysis
