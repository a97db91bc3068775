#pragma once
// The run parameters of a scene: what 2.dat holds (book 3.2.2: density, viscosity, horizontal
// and vertical acceleration, total steps, time interval, file and screen output intervals),
// plus the further parameters each mode needs. One table (parameter_table) names every field,
// its 2.dat key, scene key, unit and the modes that use it; the scene reader, the 2.dat writer
// and reader and docs/formats.md all follow it.
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/config/mode.h"

namespace sph {

struct Track {
  int id = 0;           // particle id (1-based, as in 1.dat)
  std::string label;    // a name for plots, e.g. "toe"
};

struct Parameters {
  long particle_count = 0;
  Mode mode = Mode::Water;
  double density = 1000.0;          // rho0 [kg/m3]
  double viscosity = 1.0e-3;        // eta (eta0 for Bingham) [Pa s]
  long dimension = 2;               // NDIM: 2 (plane strain, x-y, y up) or 3 (x-y-z, z up)
  double gx = 0.0, gy = -9.8;       // body acceleration [m/s2]; 2D: y is up
  double gz = 0.0;                  // 3D: z is up (a 3D scene's gravity is gz -9.8)
  long steps = 100;                 // total steps
  double dt = 1.0e-3;               // time interval [s]
  long output_every = 10;           // steps between file outputs
  long history_every = 0;           // steps between STEP.DAT rows (0: output_every)
  long screen_every = 50;           // steps between progress lines
  double spacing = 0.01;            // initial particle spacing dx [m]
  double smoothing_length = 0.01;   // kernel h [m] (support 2h for the B-spline)
  std::string kernel = "bspline";
  long substep = 1;                 // 1: sub-step when dt exceeds the stable bound; 0: stop
  long outflow = 0;                 // 1: material leaving the domain is removed; 0: stop
  // Checkpoints (CHECKPOINT.DAT, the one before kept as CHECKPOINT.1.DAT, the tables so far
  // put in place): at the first output step after this many minutes of wall time (0: never)
  // or this many steps (0: never) since the last one.
  double checkpoint_minutes = 10.0;
  long checkpoint_every = 0;
  long vtk = 0;                     // 1: ParaView frames (MOVE.pvd, MOVE_NNNNN.vtu) beside MOVE.MGF
  long stop_on_warning = 0;         // 1: a health warning (run/energy_speed.h, run/health_check.h, the scheme's) stops the run
  double stop_at_rest = 0.0;        // end once kinetic energy < this fraction of its peak (0: off)
  // Loading of the container (physics/body_force.h; book 6.2.1 shaking, 6.3 tilt): gravity turned
  // by `tilt` degrees from tilt_time over tilt_ramp seconds, less a base acceleration
  // shake_amplitude sin(2 pi shake_frequency (t - shake_start)) along x until shake_end (0: no end).
  double tilt = 0.0;                // [deg], the floor descending towards +x
  double tilt_time = 0.0;           // [s]
  double tilt_ramp = 0.0;           // [s] (0: at once)
  double shake_amplitude = 0.0;     // [m/s2] (0: no shaking)
  double shake_frequency = 1.0;     // [Hz]
  double shake_start = 0.0;         // [s]
  double shake_end = 0.0;           // [s] (0: no end)
  // Or a recorded base acceleration along x (io/acceleration_record.h): times [s] counted from
  // shake_start and values [m/s2], linear between rows, none outside them; empty: no record.
  std::vector<double> shake_record_t, shake_record_a;

  // Soil-water: soil layers, the soil materials (2, 3, ...) with a porosity or a permeability
  // of their own (2.dat rows 'M SOIL n k', scene 'material M NAME [porosity N]
  // [permeability K]'); the other soil materials take PORO and PERM.
  struct SoilMaterial {
    int material = 2;
    double porosity = 0.0;       // n [-]
    double permeability = 0.0;   // k [m/s]
  };
  std::vector<SoilMaterial> soil_materials;
  double porosity_of(int m) const {
    for (const SoilMaterial& e : soil_materials)
      if (e.material == m) return e.porosity;
    return porosity;
  }
  double permeability_of(int m) const {
    for (const SoilMaterial& e : soil_materials)
      if (e.material == m) return e.permeability;
    return permeability;
  }

  // Hydrodynamic modes (NNB = 1, 2)
  double free_surface_beta = 0.95;   // eq. 2.115
  // Also free where div r < this and rho* < rho0 (Lee et al. 2008; D inside, about D/2 on the
  // surface); 0: the book's density criterion alone (physics/free_surface.h); -1: by the mode,
  // free_surface_divr_of() below
  double free_surface_divr = -1.0;
  // Also free, whatever its density, where the material neighbours alone give div r < this (a
  // particle alone against a wall, whose density the wall makes); 0: off; -1: by the mode,
  // free_surface_alone_of() below
  double free_surface_alone = -1.0;
  // The pressure of the free-surface particles, as the depth below the free surface it is
  // taken at, in spacings: p = rho0 |g| depth dx (0: p = 0, the book); -1: by the mode,
  // free_surface_depth_of() below
  double free_surface_depth = -1.0;
  double xsph = 0.0;                // chi of eq. 2.116 (0: off)
  double noslip_beta_max = 1.5;     // eq. 2.120
  double ppe_tolerance = 1.0e-6;    // relative residual of the pressure Poisson solve
  // Pressure solver: "iccg", the book's incomplete-Cholesky CG, or "amg", CG preconditioned by
  // hypre's BoomerAMG (iterations that do not grow with resolution; physics/pressure_solver_amg.h)
  std::string ppe_solver = "iccg";
  // With amg: the steps one BoomerAMG hierarchy serves (1: a setup every solve); rebuilt sooner
  // when the iterations grow by half (physics/pressure_solver_amg.h)
  long amg_reuse = 20;
  // Implicit viscous step: "auto" (sparse Cholesky in 2D up to 2e5 unknowns, scaled ICCG
  // beyond and in 3D) or "amg" (CG with BoomerAMG, the others as fallback)
  std::string viscous_solver = "auto";
  std::string viscous_form = "morris";   // or "central" (physics/viscosity_morris.h)
  std::string wall_viscosity = "wall";   // or "material" (physics/viscosity_morris.h)
  // Where the implicit viscous step stands in the projection scheme (terms/projection_viscosity.h):
  // "after" the pressure correction, over the whole step, or "strang", V(dt/2) P V(dt/2)
  std::string viscous_split = "after";
  // Source of the pressure Poisson equation: (div u*)/dt + alpha (rho0 - rho*)/(rho0 dt^2).
  // divergence 0 with alpha 1 is the book's density-invariant source (eq. 2.45); the default
  // mixes in the divergence-free source (Asai et al. 2012) for a smoother pressure.
  long ppe_divergence = 1;          // 1: include (div u*)/dt, 0: density source only
  double shifting = 0.0;            // A of the particle shifting of Lind et al. 2012 (0: off)
  long shift_velocity = 1;          // 1: a shifted particle's velocity follows by a Taylor step
  double ppe_alpha = 0.02;          // weight of the density-invariant term

  // Water (NNB = 1): the scheme, and the weakly compressible one's constants (eq. 6.2)
  std::string scheme = "projection";  // or "weakly-compressible"
  double sound_speed = 0.0;         // c0 [m/s]; 0: 10 sqrt(2 |g| H), H the column height
  double tait_gamma = 7.0;          // gamma of eq. 6.2 (Monaghan 1994)
  double density_diffusion = 0.1;   // delta of Molteni and Colagrossi (2009); 0: off
  double artificial_viscosity = 0.0;  // alpha of Monaghan's viscosity (2.60-2.64); 0: off
  bool weakly_compressible() const { return mode == Mode::Water && scheme == "weakly-compressible"; }

  // Bingham (NNB = 2), eqs. 4.6-4.10
  double cohesion = 0.0;            // c [Pa]
  double friction_angle = 0.0;      // phi [deg]
  double eta_max = 1.0e8;           // [Pa s]
  double wall_friction = 0.0;       // delta [deg]: Coulomb walls; 0: no-slip walls

  // Elasto-plastic modes (EP = 1, 2, 3)
  double young = 1.0e5;             // E [Pa]
  double poisson = 0.3;             // nu
  double av_alpha = 1.0;            // a of eq. 2.61
  double av_beta = 1.0;             // b of eq. 2.61
  double av_eps = 0.01;             // k of eq. 2.62
  double artificial_stress = 0.0;   // epsilon of Monaghan (2000); 0: off
  long gradient_correction = 0;     // 1: corrected velocity gradient in the material too
  // Stress of the walls: "extrapolated" from the material every step, "integrated" by the wall
  // particles from their own velocity gradient, "auto": extrapolated for the plastic modes
  // (EP = 2, 3) when every wall is at rest, integrated for an elastic body (bonded supports)
  // or when some wall is driven (a shear frame).
  std::string wall_stress = "auto";
  std::string stress_divergence = "symmetric";   // or "corrected" (kernel_correction.h)
  double k0 = 0.0;                  // geostatic lateral ratio (0: no initial stress)
  long continuity = 1;              // 1: summation 2.51, 2: normalised 2.52, 3: rate 2.55
  double dilatancy_angle = 0.0;     // psi [deg] (EP = 2; psi = phi: associated)
  double tension_cutoff = 0.0;      // largest allowed mean stress p [Pa] (EP = 2)
  double mcc_lambda = 0.2, mcc_kappa = 0.05, mcc_e0 = 1.0, mcc_M = 1.2;
  double mcc_p0 = 1.0e5;            // initial mean effective stress [Pa]
  double mcc_ocr = 1.0;             // overconsolidation ratio p_c0 / p0

  // Soil-water coupled (NNB = 3, book 6.1.4): water (material 1) of density RHO, weakly
  // compressible (C0, GAMMA), and elastic soil (material 2, E, NU) of grain density RHOS and
  // porosity n, exchanging the Biot drag n^2 rho_w g / k (eqs. 6.6-6.7).
  double soil_density = 2650.0;     // rho_s, the grains [kg/m3]
  double porosity = 0.4;            // n [-] (Table 6.2 prints it as "e")
  double permeability = 1.0e-4;     // k, hydraulic conductivity [m/s]
  // The soil's modulus decaying with shear strain (book 6.2.3, "the elastic module decayed";
  // Hardin and Drnevich 1972): E = E0 / (1 + gamma / gamma_ref), gamma the accumulated shear
  // strain; 0: no decay.
  double shear_strain_reference = 0.0;
  // 1: the soil starts without effective stress, its buoyant weight carried by the pore water
  // (excess pore pressure ratio r_u = 1: a liquefied or freshly deposited layer); K0 unused.
  long excess_pore_pressure = 0;
  // A mean hydraulic gradient i along +x (a head difference i L over a length L), imposed on
  // the pore pressure as the uniform gradient -rho_w g i: the water is driven by g i per unit
  // mass and the soil by (rho_w / rho_s) g i, the seepage force of a permeameter; 0: none.
  double head_gradient = 0.0;
  // The domain periodic along x over [periodic_x0, periodic_x1) (both 0: not periodic).
  double periodic_x0 = 0.0, periodic_x1 = 0.0;

  std::vector<Track> tracks;
  std::vector<std::string> gauges;  // gauge k (1-based in 1.dat) is gauges[k-1]

  // 2.dat was in the book's layout (ten bare values, io/book_files.h): the spacing, h and the
  // tracks are not in it and were derived from the 1.dat beside it.
  bool book_layout = false;

  Vec2 gravity() const { return {gx, gy}; }
  template <int D>
  Vec<D> gravity() const {
    if constexpr (D == 2) return {gx, gy};
    else return {gx, gy, gz};
  }
};

enum class FieldKind { Real, Integer, Text };

struct ParameterField {
  const char* key;          // 2.dat name (upper case)
  const char* scene_key;    // scene-file keyword
  const char* unit;
  const char* description;
  FieldKind kind;
  unsigned modes;           // bit set of mode_bit(); all modes if ~0u
  bool required_in_scene;
  double* (*real)(Parameters&);
  long* (*integer)(Parameters&);
  std::string* (*text)(Parameters&);
};

const std::vector<ParameterField>& parameter_table();
bool field_applies(const ParameterField& f, Mode m);

// Checks the values for physical sense; returns a list of "field: problem" messages.
std::vector<std::string> check_parameters(const Parameters& p);

// The position-divergence limit of the free surface (FSDIVR) a run uses: the given one, or for
// -1 (not given) 1.5 in 2D for water with the projection scheme and for Bingham soil (Lee et
// al. 2008 take 1.5 in 2D; docs/validation.md, "Hydrostatic tank"; docs/physics-bingham.md) and
// 0 otherwise, so that a scene, a 2.dat and the book's files without the row run alike.
constexpr double kDefaultFreeSurfaceDivr2 = 1.5;
double free_surface_divr_of(const Parameters& p);

// The limit of the material's own position divergence below which a particle is free whatever
// its density (FSALONE): the given one, or for -1 (not given) 0.5 in 2D for water with the
// projection scheme (a quarter of a full support; docs/physics.md, step 4, "A particle alone at
// a wall") and 0 (off) otherwise: a Bingham particle flagged free loses its strength, and the
// toe of a heap at rest crept ten times faster with it.
constexpr double kDefaultFreeSurfaceAlone2 = 0.5;
double free_surface_alone_of(const Parameters& p);

// The depth of the free-surface particles below the free surface (FSDEPTH) a run takes their
// pressure at: the given one, or for -1 (not given) half a spacing for 3D Bingham soil, whose
// yield stress c + p tan(phi) the surface rows would otherwise lose (docs/physics-bingham.md,
// "The free surface's pressure"), and 0 (p = 0, the book) otherwise.
constexpr double kDefaultFreeSurfaceDepth3 = 0.5;
double free_surface_depth_of(const Parameters& p);

}  // namespace sph
