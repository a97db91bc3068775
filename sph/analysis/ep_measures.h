#pragma once
// Measures of the elasto-plastic validation scenes (docs/validation-ep.md): the stress path of
// a tracked particle, the same strain path integrated at one material point, the period of an
// oscillation and the final deposit of a collapsed column.
#include <string>
#include <vector>

#include "sph/config/parameters.h"

namespace sph::analysis {

// The stress history of one tracked particle of STEP.DAT; gamma = 2 exy (engineering shear
// strain from the tensor component written), p compression positive, q = sqrt(3 J2).
struct StressPath {
  std::vector<double> time, gamma, sxx, syy, szz, sxy, p, q;
};
// A 3D STEP.DAT (with sxz) is read in its x-z section plane: sxx, szz, syy, sxz become the
// path's sxx, syy, szz (out of plane), sxy.
StressPath read_stress_path(const std::string& step_dat, int track_id = 0);

// Homogeneous simple shear v_x = gamma_dot y of one material point with the Modified Cam-Clay
// law of `par` (isotropic p0, p_c0 = OCR p0, e0) and the Jaumann step the SPH scheme uses, in
// `steps` equal increments to `gamma_max`.
StressPath simple_shear_cam_clay(const Parameters& par, double gamma_max, int steps);

// Times at which y crosses its mean value (linear interpolation between samples), after
// t_start; the period of a steady oscillation is twice the mean spacing of these.
std::vector<double> mean_crossings(const std::vector<double>& t, const std::vector<double>& y);
double period_from_crossings(const std::vector<double>& crossings);   // 0 if < 2 crossings

// Angular frequency of the first bending mode of a clamped plate (thin-plate theory, plane
// strain): omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k = 1.875 / L.
double plate_omega(double young, double poisson, double rho, double length, double thickness);
// The same mode of a cantilever beam with free sides (Euler-Bernoulli, the 3D run of a narrow
// plate): omega^2 = E H^2 k^4 / (12 rho), without the plane-strain factor.
double beam_omega(double young, double rho, double length, double thickness);

// Angular frequency of the first longitudinal mode of a bar clamped at one end and free at the
// other, omega = (pi / 2L) c, with the lateral inertia of Rayleigh and Love (the Love rod; Graff
// 1975, Wave Motion in Elastic Solids): omega^2 = c^2 k^2 / (1 + nu^2 k^2 r^2), k = pi / (2L),
// r^2 the section's polar radius of gyration. 3D (a bar of section width x thickness with
// free sides): c^2 = E / rho, r^2 = (width^2 + thickness^2) / 12. 2D (a plane-strain strip of
// the given thickness): c^2 = E / (rho (1 - nu^2)), nu' = nu / (1 - nu) in place of nu,
// r^2 = thickness^2 / 12.
double bar_omega(double young, double poisson, double rho, double length, double thickness,
                 double width, bool plane_strain);

// The deposit of a collapsed column: the height of the material (top particle + dx/2) in bins
// of width dx along x from x0, the front (largest x of a particle) and the toe, the largest x
// where the deposit is at least `min_layers` particles deep.
struct Deposit {
  std::vector<double> x, height;
  double front = 0.0, toe = 0.0, height_at_wall = 0.0;
};
Deposit final_deposit(const std::string& move_mgf, double dx, double x0, int min_layers);
// The same for an axisymmetric 3D deposit about x = y = 0 (a revolved column): x holds ring
// radii (rings of width dx), height the mean thickness of the plan cells (dx x dx, empty ones
// counted as 0) whose centres lie in the ring, from the top particle of each cell; toe is the
// outer radius of the last ring at least min_layers - 1/2 spacings thick; front the farthest
// particle's radius; height_at_wall the thickness of the innermost ring (at the axis).
Deposit final_deposit_radial(const std::string& move_mgf, double dx, int min_layers);

}  // namespace sph::analysis
