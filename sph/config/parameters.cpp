#include "sph/config/parameters.h"

#include <cmath>
#include <set>
#include <sstream>

#include "sph/kernels/kernels.h"

namespace sph {

namespace {
constexpr unsigned kAll = ~0u;
const unsigned kHydro = mode_bit(Mode::Water) | mode_bit(Mode::Bingham);
const unsigned kBingham = mode_bit(Mode::Bingham);
const unsigned kSoilWater = mode_bit(Mode::SoilWater);
const unsigned kWater = mode_bit(Mode::Water);
const unsigned kTait = mode_bit(Mode::Water) | mode_bit(Mode::SoilWater);
const unsigned kEP =
    mode_bit(Mode::Elastic) | mode_bit(Mode::DruckerPrager) | mode_bit(Mode::CamClay);
const unsigned kSoil = kEP | mode_bit(Mode::SoilWater);  // a stressed soil skeleton
const unsigned kFriction =
    mode_bit(Mode::Bingham) | mode_bit(Mode::DruckerPrager) | mode_bit(Mode::SoilWater);
const unsigned kDPLaw = mode_bit(Mode::DruckerPrager) | mode_bit(Mode::SoilWater);
const unsigned kMCC = mode_bit(Mode::CamClay);
const unsigned kElasticModulus =
    mode_bit(Mode::Elastic) | mode_bit(Mode::DruckerPrager) | mode_bit(Mode::SoilWater);

#define REAL(member) [](Parameters& p) -> double* { return &p.member; }, nullptr, nullptr
#define INTEGER(member) nullptr, [](Parameters& p) -> long* { return &p.member; }, nullptr
#define TEXT(member) nullptr, nullptr, [](Parameters& p) -> std::string* { return &p.member; }

std::vector<ParameterField> make_table() {
  return {
      {"RHO", "density", "kg/m3", "density", FieldKind::Real, kAll, true, REAL(density)},
      {"ETA", "viscosity", "Pa s", "viscosity (eta0 of a Bingham soil)", FieldKind::Real, kAll,
       false, REAL(viscosity)},
      {"NDIM", "dimension", "-", "dimension: 2 (x-y section, y up) or 3 (z up)", FieldKind::Integer,
       kAll, false, INTEGER(dimension)},
      {"GX", "", "m/s2", "horizontal acceleration", FieldKind::Real, kAll, false, REAL(gx)},
      {"GY", "", "m/s2", "vertical acceleration", FieldKind::Real, kAll, false, REAL(gy)},
      {"GZ", "", "m/s2", "acceleration along z (3D: the vertical)", FieldKind::Real, kAll, false,
       REAL(gz)},
      {"NSTEP", "steps", "-", "total steps", FieldKind::Integer, kAll, true, INTEGER(steps)},
      {"DT", "dt", "s", "time interval", FieldKind::Real, kAll, true, REAL(dt)},
      {"NOUT", "output_every", "steps", "file output interval", FieldKind::Integer, kAll, false,
       INTEGER(output_every)},
      {"NHIST", "history_every", "steps", "STEP.DAT interval (0: the file output interval)",
       FieldKind::Integer, kAll, false, INTEGER(history_every)},
      {"NSCREEN", "screen_every", "steps", "screen output interval", FieldKind::Integer, kAll,
       false, INTEGER(screen_every)},
      {"DX", "spacing", "m", "initial particle spacing", FieldKind::Real, kAll, true,
       REAL(spacing)},
      {"H", "smoothing_length", "m", "kernel smoothing length h", FieldKind::Real, kAll, false,
       REAL(smoothing_length)},
      {"KERNEL", "kernel", "-", "smoothing kernel", FieldKind::Text, kAll, false, TEXT(kernel)},
      {"SUBSTEP", "substep", "-", "1: sub-step when DT is unstable, 0: stop", FieldKind::Integer,
       kAll, false, INTEGER(substep)},
      {"OUTFLOW", "outflow", "-", "1: material leaving the domain is removed (an open end), 0: stop",
       FieldKind::Integer, kAll, false, INTEGER(outflow)},
      {"CKPTMIN", "checkpoint_minutes", "min", "checkpoint (CHECKPOINT.DAT) every this many minutes of wall time, 0 = never",
       FieldKind::Real, kAll, false, REAL(checkpoint_minutes)},
      {"CKPTSTEPS", "checkpoint_every", "steps", "checkpoint every this many steps, 0 = never",
       FieldKind::Integer, kAll, false, INTEGER(checkpoint_every)},
      {"VTK", "vtk", "-", "1: also write ParaView frames MOVE.pvd + MOVE_NNNNN.vtu (VTK XML), 0: none",
       FieldKind::Integer, kAll, false, INTEGER(vtk)},
      {"KESTOP", "stop_at_rest", "-", "end the run once the kinetic energy of the material has "
       "fallen below this fraction of its peak (the deposit is at rest), 0 = run every step",
       FieldKind::Real, kAll, false, REAL(stop_at_rest)},
      {"TILT", "tilt", "deg", "tilt of the container, floor descending towards +x (gravity turned; book 6.3), 0 = none",
       FieldKind::Real, kAll, false, REAL(tilt)},
      {"TILTT", "tilt_time", "s", "time the tilt starts", FieldKind::Real, kAll, false,
       REAL(tilt_time)},
      {"TILTRAMP", "tilt_ramp", "s", "duration of the tilt (linear in angle), 0 = at once",
       FieldKind::Real, kAll, false, REAL(tilt_ramp)},
      {"SHAKEA", "shake_amplitude", "m/s2", "base acceleration amplitude along x (shaking table; book 6.2.1), 0 = none",
       FieldKind::Real, kAll, false, REAL(shake_amplitude)},
      {"SHAKEF", "shake_frequency", "Hz", "base shaking frequency", FieldKind::Real, kAll, false,
       REAL(shake_frequency)},
      {"SHAKET0", "shake_start", "s", "time the shaking starts", FieldKind::Real, kAll, false,
       REAL(shake_start)},
      {"SHAKET1", "shake_end", "s", "time the shaking ends, 0 = never", FieldKind::Real, kAll,
       false, REAL(shake_end)},
      {"STOPWARN", "stop_on_warning", "-", "1: a health warning (a material particle faster than twice the speed the scene's energy allows; particle pairing in the EP modes; the water's density or speed in the soil-water mode) stops the run",
       FieldKind::Integer, kAll, false, INTEGER(stop_on_warning)},
      {"BETA", "free_surface_beta", "-", "free-surface density ratio (eq. 2.115)",
       FieldKind::Real, kHydro, false, REAL(free_surface_beta)},
      {"FSDIVR", "free_surface_divr", "-", "also free where the position divergence div r is below this (Lee et al. 2008), 0 = density alone",
       FieldKind::Real, kHydro, false, REAL(free_surface_divr)},
      {"FSALONE", "free_surface_alone", "-", "also free, whatever its density, where the material neighbours alone give div r below this (a particle alone against a wall), 0 = off; -1 = by the mode",
       FieldKind::Real, kHydro, false, REAL(free_surface_alone)},
      {"FSDEPTH", "free_surface_depth", "dx", "the free-surface particles take the pressure rho0 |g| FSDEPTH dx of this depth below the surface, 0 = p = 0 (the book); -1 = by the mode",
       FieldKind::Real, kHydro, false, REAL(free_surface_depth)},
      {"XSPH", "xsph", "-", "XSPH factor chi (eq. 2.116), 0 = off", FieldKind::Real, kHydro,
       false, REAL(xsph)},
      {"BETAMAX", "noslip_beta_max", "-", "no-slip wall factor cap (eq. 2.120)",
       FieldKind::Real, kHydro, false, REAL(noslip_beta_max)},
      {"PPETOL", "ppe_tolerance", "-", "pressure solve relative residual", FieldKind::Real,
       kHydro, false, REAL(ppe_tolerance)},
      {"PPESOLVER", "ppe_solver", "-", "pressure solver: iccg (the book's incomplete-Cholesky CG) or amg (CG with hypre's BoomerAMG)",
       FieldKind::Text, kHydro, false, TEXT(ppe_solver)},
      {"AMGREUSE", "amg_reuse", "steps", "with ppe_solver amg or viscous_solver amg: steps one BoomerAMG hierarchy serves before it is built again (1: every solve; sooner when the iterations grow by half)",
       FieldKind::Integer, kHydro, false, INTEGER(amg_reuse)},
      {"VISCSOLVER", "viscous_solver", "-", "implicit viscous solver: auto (sparse Cholesky in 2D, scaled ICCG in 3D) or amg (CG with hypre's BoomerAMG)",
       FieldKind::Text, kHydro, false, TEXT(viscous_solver)},
      {"VISCFORM", "viscous_form", "-", "viscous pair term between material particles: morris (Morris et al. 1997, the book's eq. 2.29 form) or central (Monaghan 2005: conserves angular momentum, so a rigid block can turn)",
       FieldKind::Text, kHydro, false, TEXT(viscous_form)},
      {"WALLMU", "wall_viscosity", "-",
       "viscosity of a no-slip wall pair: wall (mu_i + mu_wall, the wall at eta0) or material (2 mu_i, the wall as the material's mirror image)",
       FieldKind::Text, kHydro, false, TEXT(wall_viscosity)},
      {"VSPLIT", "viscous_split", "-", "implicit viscous step of the projection scheme: after (the pressure correction, then the viscous step over dt, which the yield stress resists whole) or strang (V(dt/2) P V(dt/2), each half with half the body force)",
       FieldKind::Text, kHydro, false, TEXT(viscous_split)},
      {"PPEDIV", "ppe_divergence", "-", "1: pressure source with div u* (Asai 2012), 0: density only (eq. 2.45)",
       FieldKind::Integer, kHydro, false, INTEGER(ppe_divergence)},
      {"SHIFT", "shifting", "-", "particle shifting A (Lind et al. 2012), 0 = off", FieldKind::Real,
       kHydro, false, REAL(shifting)},
      {"SHIFTV", "shift_velocity", "-", "with SHIFT: 1, a shifted particle's velocity is corrected by its Taylor step (Lind et al. 2012); 0, it keeps its velocity",
       FieldKind::Integer, kHydro, false, INTEGER(shift_velocity)},
      {"PPEALPHA", "ppe_alpha", "-", "weight of the density-invariant source (1 with PPEDIV 0: book)",
       FieldKind::Real, kHydro, false, REAL(ppe_alpha)},
      {"SCHEME", "scheme", "-", "water scheme: projection (book 2.3.4) or weakly-compressible (eq. 6.2)",
       FieldKind::Text, kWater, false, TEXT(scheme)},
      {"C0", "sound_speed", "m/s", "weakly compressible: sound speed c0, 0 = 10 sqrt(2 g H) of the column",
       FieldKind::Real, kTait, false, REAL(sound_speed)},
      {"GAMMA", "tait_gamma", "-", "weakly compressible: exponent of the Tait equation (6.2)",
       FieldKind::Real, kTait, false, REAL(tait_gamma)},
      {"DELTA", "density_diffusion", "-", "weakly compressible: delta-SPH density diffusion (Molteni 2009), 0 = off",
       FieldKind::Real, kTait, false, REAL(density_diffusion)},
      {"ALPHA", "artificial_viscosity", "-", "weakly compressible: Monaghan artificial viscosity alpha, 0 = off",
       FieldKind::Real, kTait, false, REAL(artificial_viscosity)},
      {"RHOS", "soil_density", "kg/m3", "soil-water: density of the soil grains", FieldKind::Real,
       kSoilWater, true, REAL(soil_density)},
      {"PORO", "porosity", "-", "soil-water: porosity n of the soil (Table 6.2 prints it as e)",
       FieldKind::Real, kSoilWater, true, REAL(porosity)},
      {"PERM", "permeability", "m/s", "soil-water: permeability (hydraulic conductivity) k of the soil",
       FieldKind::Real, kSoilWater, true, REAL(permeability)},
      {"GAMMAREF", "shear_strain_reference", "-", "soil-water: reference shear strain of the modulus decay E0 / (1 + gamma / gamma_ref) (Hardin and Drnevich 1972), 0 = none",
       FieldKind::Real, kSoilWater, false, REAL(shear_strain_reference)},
      {"EXCESS", "excess_pore_pressure", "-", "soil-water: 1 = the soil starts without effective stress, its buoyant weight carried by excess pore pressure (r_u = 1, liquefied), 0 = hydrostatic pore water",
       FieldKind::Integer, kSoilWater, false, INTEGER(excess_pore_pressure)},
      {"HEADGRAD", "head_gradient", "-", "soil-water: mean hydraulic gradient i along +x (head difference over length), imposed as the pore-pressure gradient -rho_w g i on both phases (a permeameter), 0 = none",
       FieldKind::Real, kSoilWater, false, REAL(head_gradient)},
      {"PERX0", "periodic_x0", "m", "soil-water: the domain is periodic along x from here (with PERX1; both 0 = not periodic)",
       FieldKind::Real, kSoilWater, false, REAL(periodic_x0)},
      {"PERX1", "periodic_x1", "m", "soil-water: the end of the periodic range along x (a whole number of spacings from PERX0)",
       FieldKind::Real, kSoilWater, false, REAL(periodic_x1)},
      {"COHESION", "cohesion", "Pa", "cohesion c", FieldKind::Real, kFriction, false,
       REAL(cohesion)},
      {"PHI", "friction_angle", "deg", "internal friction angle", FieldKind::Real, kFriction,
       false, REAL(friction_angle)},
      {"ETAMAX", "eta_max", "Pa s", "largest equivalent viscosity (eq. 4.7)", FieldKind::Real,
       kBingham, false, REAL(eta_max)},
      {"WALLPHI", "wall_friction", "deg", "wall friction angle delta (Coulomb walls), 0 = no-slip",
       FieldKind::Real, kBingham, false, REAL(wall_friction)},
      {"E", "young", "Pa", "Young's modulus", FieldKind::Real, kElasticModulus, true,
       REAL(young)},
      {"NU", "poisson", "-", "Poisson's ratio", FieldKind::Real, kSoil, true, REAL(poisson)},
      {"AVA", "av_alpha", "-", "artificial viscosity a (eq. 2.61)", FieldKind::Real, kSoil, false,
       REAL(av_alpha)},
      {"AVB", "av_beta", "-", "artificial viscosity b (eq. 2.61)", FieldKind::Real, kSoil, false,
       REAL(av_beta)},
      {"AVK", "av_eps", "-", "artificial viscosity k (eq. 2.62)", FieldKind::Real, kSoil, false,
       REAL(av_eps)},
      {"ASTRESS", "artificial_stress", "-", "artificial stress epsilon, 0 = off",
       FieldKind::Real, kEP, false, REAL(artificial_stress)},
      {"GRADCORR", "gradient_correction", "-",
       "1: corrected velocity gradient (Randles-Libersky) in the material, 0: walls only",
       FieldKind::Integer, kEP, false, INTEGER(gradient_correction)},
      {"STRDIV", "stress_divergence", "-",
       "stress divergence: symmetric (eq. 2.59) or corrected (kernel-gradient correction)",
       FieldKind::Text, kEP, false, TEXT(stress_divergence)},
      {"WALLSTRESS", "wall_stress", "-",
       "wall stress: extrapolated from the material, integrated by the wall, or auto",
       FieldKind::Text, kEP, false, TEXT(wall_stress)},
      {"K0", "k0", "-", "lateral stress ratio of the geostatic start, 0 = unstressed",
       FieldKind::Real, kSoil, false, REAL(k0)},
      {"CONT", "continuity", "-", "1 summation 2.51, 2 normalised 2.52, 3 rate 2.55",
       FieldKind::Integer, kEP, false, INTEGER(continuity)},
      {"PSI", "dilatancy_angle", "deg", "dilatancy angle (psi = phi: associated)",
       FieldKind::Real, kDPLaw, false, REAL(dilatancy_angle)},
      {"TCUT", "tension_cutoff", "Pa", "largest mean stress p allowed (tension > 0)",
       FieldKind::Real, kDPLaw, false, REAL(tension_cutoff)},
      {"LAMBDA", "lambda", "-", "compression index", FieldKind::Real, kMCC, true,
       REAL(mcc_lambda)},
      {"KAPPA", "kappa", "-", "swelling index", FieldKind::Real, kMCC, true, REAL(mcc_kappa)},
      {"E0", "e0", "-", "initial void ratio", FieldKind::Real, kMCC, true, REAL(mcc_e0)},
      {"M", "M", "-", "critical state stress ratio", FieldKind::Real, kMCC, true, REAL(mcc_M)},
      {"P0", "p0", "Pa", "initial mean effective stress", FieldKind::Real, kMCC, true,
       REAL(mcc_p0)},
      {"OCR", "ocr", "-", "overconsolidation ratio", FieldKind::Real, kMCC, false,
       REAL(mcc_ocr)},
  };
}
#undef REAL
#undef INTEGER
#undef TEXT
}  // namespace

const std::vector<ParameterField>& parameter_table() {
  static const std::vector<ParameterField> table = make_table();
  return table;
}

bool field_applies(const ParameterField& f, Mode m) { return (f.modes & mode_bit(m)) != 0; }

double free_surface_divr_of(const Parameters& p) {
  if (p.free_surface_divr >= 0) return p.free_surface_divr;
  const bool projection = p.mode == Mode::Bingham || (p.mode == Mode::Water && p.scheme == "projection");
  return projection && p.dimension == 2 ? kDefaultFreeSurfaceDivr2 : 0.0;
}

double free_surface_alone_of(const Parameters& p) {
  if (p.free_surface_alone >= 0) return p.free_surface_alone;
  return p.mode == Mode::Water && p.scheme == "projection" && p.dimension == 2
             ? kDefaultFreeSurfaceAlone2
             : 0.0;
}

double free_surface_depth_of(const Parameters& p) {
  if (p.free_surface_depth >= 0) return p.free_surface_depth;
  return p.mode == Mode::Bingham && p.dimension == 3 ? kDefaultFreeSurfaceDepth3 : 0.0;
}

std::vector<std::string> check_parameters(const Parameters& p) {
  std::vector<std::string> bad;
  auto need = [&](bool ok, const char* key, const std::string& what) {
    if (!ok) bad.push_back(std::string(key) + ": " + what);
  };
  need(p.density > 0, "RHO", "density must be positive");
  need(p.viscosity >= 0, "ETA", "viscosity must not be negative");
  need(p.steps >= 0, "NSTEP", "total steps must not be negative");
  need(p.dt > 0, "DT", "time interval must be positive");
  need(p.output_every > 0, "NOUT", "file output interval must be at least 1");
  need(p.history_every >= 0, "NHIST", "STEP.DAT interval must not be negative (0: NOUT)");
  need(p.screen_every > 0, "NSCREEN", "screen output interval must be at least 1");
  need(p.spacing > 0, "DX", "particle spacing must be positive");
  need(p.smoothing_length > 0, "H", "smoothing length must be positive");
  // h below dx leaves a particle with almost no neighbour inside the support (2h for the
  // B-spline): the sums of every term lose their meaning and the run fails later, blaming the
  // time step (a smoothing_ratio of 0.1 stopped at step 41).
  if (p.smoothing_length > 0 && p.spacing > 0)
    need(p.smoothing_length >= p.spacing * (1 - 1e-9), "H",
         "smoothing length " + std::to_string(p.smoothing_length) + " m is below the spacing DX " +
             std::to_string(p.spacing) + " m: the kernel would reach too few neighbours (use h >= dx, "
             "smoothing_ratio >= 1; the scenes use 1.0-1.3)");
  need(p.outflow == 0 || p.outflow == 1, "OUTFLOW", "must be 0 or 1");
  need(p.dimension == 2 || p.dimension == 3, "NDIM",
       "must be 2 or 3, found " + std::to_string(p.dimension));
  need(p.dimension == 3 || p.gz == 0, "GZ", "a 2D run has no z axis: its vertical is y (GY)");
  need(p.vtk == 0 || p.vtk == 1, "VTK", "must be 0 or 1");
  need(p.checkpoint_minutes >= 0, "CKPTMIN", "must not be negative (0: no checkpoints by time)");
  need(p.checkpoint_every >= 0, "CKPTSTEPS", "must not be negative (0: no checkpoints by steps)");
  need(p.stop_on_warning == 0 || p.stop_on_warning == 1, "STOPWARN", "must be 0 or 1");
  need(p.stop_at_rest >= 0 && p.stop_at_rest < 1, "KESTOP",
       "the kinetic energy fraction must lie in [0, 1) (0 = off)");
  need(std::isfinite(p.tilt) && std::abs(p.tilt) < 45, "TILT",
       "must lie in (-45, 45) degrees (a container is tilted a few degrees; beyond, draw the scene inclined)");
  need(p.tilt_time >= 0, "TILTT", "must not be negative");
  need(p.tilt_ramp >= 0, "TILTRAMP", "must not be negative (0: at once)");
  need(std::isfinite(p.shake_amplitude), "SHAKEA", "must be a number");
  if (!p.shake_record_t.empty()) {
    need(p.shake_amplitude == 0, "SHAKEA",
         "a sine (SHAKEA) and a record (NSHAKE) cannot both drive the base: give one");
    need(p.shake_record_t.size() >= 2 && p.shake_record_t.size() == p.shake_record_a.size(),
         "NSHAKE", "a record needs at least two rows of time and acceleration");
    need(p.shake_start >= 0, "SHAKET0", "must not be negative");
    bool ordered = true, finite = true;
    for (std::size_t k = 0; k < p.shake_record_t.size(); ++k) {
      finite = finite && std::isfinite(p.shake_record_t[k]) &&
               (k >= p.shake_record_a.size() || std::isfinite(p.shake_record_a[k]));
      if (k > 0) ordered = ordered && p.shake_record_t[k] > p.shake_record_t[k - 1];
    }
    need(finite, "SHAKE", "every row must be finite");
    need(ordered, "SHAKE", "the record's times must increase");
  }
  if (!p.soil_materials.empty()) {
    need(p.mode == Mode::SoilWater, "SOIL", "soil layers are for the soil-water mode (NNB 3)");
    std::set<int> seen;
    for (const Parameters::SoilMaterial& e : p.soil_materials) {
      const std::string m = "material " + std::to_string(e.material);
      need(e.material >= 2, "SOIL", m + ": the soil materials are 2, 3, ... (1 is the water)");
      need(e.porosity >= 0.02 && e.porosity <= 0.98, "SOIL",
           m + ": the porosity must lie in [0.02, 0.98] (the two phases each need a share of the volume)");
      need(e.permeability > 0 && std::isfinite(e.permeability), "SOIL",
           m + ": the permeability must be positive [m/s]");
      need(seen.insert(e.material).second, "SOIL", m + " is given twice");
    }
  }
  if (p.shake_amplitude != 0) {
    need(p.shake_frequency > 0, "SHAKEF", "must be positive when SHAKEA is given");
    need(p.shake_start >= 0, "SHAKET0", "must not be negative");
    need(p.shake_end == 0 || p.shake_end > p.shake_start, "SHAKET1",
         "must be after SHAKET0 (or 0: no end)");
  }
  kernels::Kernel2 k;
  need(kernels::make_kernel(p.kernel, 1.0, k), "KERNEL",
       "unknown kernel '" + p.kernel + "' (known: " + kernels::kernel_names() + ")");
  if (is_hydrodynamic(p.mode)) {
    need(p.free_surface_beta > 0 && p.free_surface_beta < 1, "BETA", "must lie in (0, 1)");
    need(p.free_surface_divr == -1 || (p.free_surface_divr >= 0 && p.free_surface_divr < p.dimension),
         "FSDIVR", "must lie in [0, NDIM) (div r is NDIM inside the fluid), or be -1 (by the mode)");
    need(p.free_surface_alone == -1 || (p.free_surface_alone >= 0 && p.free_surface_alone < p.dimension),
         "FSALONE", "must lie in [0, NDIM) (div r is NDIM inside the fluid), or be -1 (by the mode)");
    need(p.free_surface_depth == -1 || (p.free_surface_depth >= 0 && p.free_surface_depth <= 2),
         "FSDEPTH", "must lie in [0, 2] spacings, or be -1 (by the mode)");
    need(p.xsph >= 0 && p.xsph <= 1, "XSPH", "must lie in [0, 1]");
    need(p.noslip_beta_max >= 1, "BETAMAX", "must be at least 1");
    need(p.ppe_tolerance > 0 && p.ppe_tolerance < 1, "PPETOL", "must lie in (0, 1)");
    need(p.ppe_solver == "iccg" || p.ppe_solver == "amg", "PPESOLVER", "must be iccg or amg");
    need(p.amg_reuse >= 1 && p.amg_reuse <= 1000000, "AMGREUSE", "must lie in [1, 1e6]");
    need(p.viscous_solver == "auto" || p.viscous_solver == "amg", "VISCSOLVER", "must be auto or amg");
    need(p.viscous_form == "morris" || p.viscous_form == "central", "VISCFORM",
         "must be morris or central");
    need(p.wall_viscosity == "wall" || p.wall_viscosity == "material", "WALLMU",
         "unknown '" + p.wall_viscosity + "' (known: wall, material)");
    need(p.viscous_split == "after" || p.viscous_split == "strang", "VSPLIT",
         "unknown '" + p.viscous_split + "' (known: after, strang)");
    need(p.ppe_divergence == 0 || p.ppe_divergence == 1, "PPEDIV", "must be 0 or 1");
    need(p.ppe_alpha >= 0 && p.ppe_alpha <= 1, "PPEALPHA", "must lie in [0, 1]");
    need(p.shifting >= 0 && p.shifting <= 20, "SHIFT", "must lie in [0, 20]");
    need(p.shift_velocity == 0 || p.shift_velocity == 1, "SHIFTV", "must be 0 or 1");
    need(p.ppe_divergence == 1 || p.ppe_alpha > 0, "PPEALPHA", "must be positive when PPEDIV is 0");
  }
  if (p.mode == Mode::Water) {
    need(p.scheme == "projection" || p.scheme == "weakly-compressible", "SCHEME",
         "unknown scheme '" + p.scheme + "' (known: projection, weakly-compressible)");
    need(p.sound_speed >= 0, "C0", "must not be negative (0: from the column height)");
    need(p.tait_gamma >= 1 && p.tait_gamma <= 10, "GAMMA", "must lie in [1, 10]");
    need(p.density_diffusion >= 0 && p.density_diffusion <= 1, "DELTA", "must lie in [0, 1]");
    need(p.artificial_viscosity >= 0 && p.artificial_viscosity <= 1, "ALPHA",
         "must lie in [0, 1]");
  }
  if (p.mode == Mode::SoilWater) {
    need(p.sound_speed >= 0, "C0", "must not be negative (0: from the column height)");
    need(p.tait_gamma >= 1 && p.tait_gamma <= 10, "GAMMA", "must lie in [1, 10]");
    need(p.artificial_viscosity >= 0 && p.artificial_viscosity <= 1, "ALPHA",
         "must lie in [0, 1]");
    need(p.density_diffusion >= 0 && p.density_diffusion <= 1, "DELTA", "must lie in [0, 1]");
    need(p.soil_density > 0, "RHOS", "grain density must be positive");
    // Near n = 0 a water particle inside the soil carries almost no mass and its pressure
    // (from rho / n) no longer follows its neighbours; near 1 the soil particle carries none.
    need(p.porosity >= 0.02 && p.porosity <= 0.98, "PORO",
         "must lie in [0.02, 0.98] (the two phases each need a share of the volume)");
    need(p.permeability > 0 && std::isfinite(p.permeability), "PERM", "must be positive [m/s]");
    need(p.young > 0, "E", "Young's modulus must be positive");
    need(p.poisson > -1 && p.poisson < 0.5, "NU", "Poisson's ratio must lie in (-1, 0.5)");
    need(p.av_alpha >= 0 && p.av_beta >= 0 && p.av_eps > 0, "AVA/AVB/AVK",
         "a, b must not be negative and k must be positive");
    need(p.k0 >= 0, "K0", "must not be negative");
    need(p.shear_strain_reference >= 0, "GAMMAREF", "must not be negative (0: no decay)");
    need(p.excess_pore_pressure == 0 || p.excess_pore_pressure == 1, "EXCESS", "must be 0 or 1");
    need(std::isfinite(p.head_gradient) && std::fabs(p.head_gradient) <= 10, "HEADGRAD",
         "must lie in [-10, 10] (a hydraulic gradient)");
    if (p.periodic_x0 != 0 || p.periodic_x1 != 0) {
      const double cells = (p.periodic_x1 - p.periodic_x0) / p.spacing;
      need(p.periodic_x1 > p.periodic_x0, "PERX1", "must exceed PERX0");
      need(std::fabs(cells - std::round(cells)) < 1e-6 * std::max(1.0, cells), "PERX1",
           "the periodic length PERX1 - PERX0 must be a whole number of spacings DX (the lattice "
           "closes on itself)");
      need(cells >= 8, "PERX1", "the periodic length must be at least 8 spacings");
    }
    need(p.excess_pore_pressure == 0 || p.k0 == 0, "K0",
         "must be 0 with EXCESS 1 (the soil then starts without effective stress)");
  }
  if (p.mode == Mode::SoilWater) {
    need(p.friction_angle >= 0 && p.friction_angle < 90, "PHI", "must lie in [0, 90) degrees (0 with COHESION 0: elastic soil)");
    need(p.cohesion >= 0, "COHESION", "must not be negative");
    need(p.dilatancy_angle >= 0 && p.dilatancy_angle <= p.friction_angle, "PSI",
         "must lie in [0, PHI]");
  }
  if (p.mode == Mode::Bingham || p.mode == Mode::DruckerPrager) {
    need(p.cohesion >= 0, "COHESION", "must not be negative");
    need(p.friction_angle >= 0 && p.friction_angle < 90, "PHI", "must lie in [0, 90) degrees");
  }
  if (p.mode == Mode::Bingham) {
    need(p.eta_max >= p.viscosity, "ETAMAX", "must be at least ETA");
    need(p.wall_friction >= 0 && p.wall_friction < 90, "WALLPHI", "must lie in [0, 90) degrees");
  }
  if (is_elastoplastic(p.mode)) {
    if (p.mode != Mode::CamClay) need(p.young > 0, "E", "Young's modulus must be positive");
    need(p.poisson > -1 && p.poisson < 0.5, "NU", "Poisson's ratio must lie in (-1, 0.5)");
    need(p.av_alpha >= 0 && p.av_beta >= 0 && p.av_eps > 0, "AVA/AVB/AVK",
         "a, b must not be negative and k must be positive");
    need(p.continuity >= 1 && p.continuity <= 3, "CONT", "must be 1, 2 or 3");
    need(p.k0 >= 0, "K0", "must not be negative");
    need(p.gradient_correction == 0 || p.gradient_correction == 1, "GRADCORR", "must be 0 or 1");
    need(p.stress_divergence == "symmetric" || p.stress_divergence == "corrected", "STRDIV",
         "unknown '" + p.stress_divergence + "' (known: symmetric, corrected)");
    need(p.wall_stress == "auto" || p.wall_stress == "extrapolated" || p.wall_stress == "integrated",
         "WALLSTRESS", "unknown '" + p.wall_stress + "' (known: auto, extrapolated, integrated)");
  }
  if (p.mode == Mode::CamClay) {
    need(p.mcc_lambda > p.mcc_kappa && p.mcc_kappa > 0, "LAMBDA/KAPPA",
         "need lambda > kappa > 0");
    need(p.mcc_e0 > 0, "E0", "void ratio must be positive");
    need(p.mcc_M > 0, "M", "must be positive");
    need(p.mcc_p0 > 0, "P0", "must be positive (compression)");
    need(p.mcc_ocr >= 1, "OCR", "must be at least 1");
  }
  for (std::size_t k2 = 0; k2 < p.tracks.size(); ++k2)
    need(p.tracks[k2].id >= 1 && p.tracks[k2].id <= p.particle_count, "TRACK",
         "tracked particle id " + std::to_string(p.tracks[k2].id) + " is not a particle");
  return bad;
}

}  // namespace sph
