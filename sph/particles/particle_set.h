#pragma once
// The particle set as a structure of arrays. Every scene has positions, velocities, mass and
// density; the other fields exist only when the mode's terms need them: a water scene has a
// pressure and no stress arrays, a solid scene has stress and strain and no pressure solve.
#include <vector>

#include "sph/core/vec.h"
#include "sph/config/mode.h"

namespace sph {

// Degree-of-freedom flag pnbf of book 2.5.4. 3D only: kFixedAcross fixes y (across an
// extruded section) alone, the rollers closing its ends (`side_walls roller`).
enum Dof : int { kFree = 0, kFixedX = 1, kFixedY = 2, kFixedXY = 3, kFixedAcross = 4 };
template <int D>
constexpr int largest_dof() { return D == 3 ? kFixedAcross : kFixedXY; }

struct StressFields {
  // Cauchy stress (tension positive) and total strain. 2D: plane strain keeping sigma_zz (the
  // out-of-plane component); 3D (z vertical) adds the components below, empty in 2D.
  std::vector<double> sxx, syy, szz, sxy;
  std::vector<double> exx, eyy, exy;
  std::vector<double> sxz, syz, ezz, exz, eyz;   // 3D only
  std::vector<double> plastic_strain;   // accumulated equivalent plastic strain
  std::vector<double> pc;               // MCC preconsolidation pressure (EP = 3 only)
  std::vector<double> void_ratio;       // MCC void ratio (EP = 3 only)
};

// D = 2 (plane strain, the book's 2D) or 3. Positions, velocities and wall normals are Vec<D>;
// the stress fields are the plane-strain components in 2D and the full tensor in 3D.
template <int D>
struct ParticleSetOf {
  using V = Vec<D>;
  static constexpr int kDim = D;
  // From 1.dat
  std::vector<int> id;        // 1-based, as written
  std::vector<int> pmat;      // material; 0 = boundary
  std::vector<int> pnbf;      // Dof flag
  std::vector<int> layer;     // boundary layer: 0 next to the wall line, 1, 2, ... outward
  std::vector<int> gauge;     // force gauge index (1-based), 0 = none
  std::vector<V> x;           // position [m]
  std::vector<V> v;           // velocity [m/s]; boundary: the prescribed velocity
  std::vector<V> normal;      // boundary: unit wall normal pointing into the material
  // Set by fc
  std::vector<V> x0;          // initial position (for displacements)
  std::vector<double> m;      // mass per metre of width [kg/m in 2D, kg in 3D]
  std::vector<double> rho;    // density [kg/m3]
  // Hydrodynamic modes
  std::vector<double> p;          // pressure [Pa]
  std::vector<char> free_surface; // eq. 2.115 flag
  // Soil-water mode: the excess pore pressure u_e (physics/excess_pore_pressure.h), an output
  // made from the state before each frame [Pa]
  std::vector<double> pex;
  // Elasto-plastic modes
  StressFields stress;
  bool stress_allocated = false;
  // The solid scheme's acceleration at the end of the last step (its velocity Verlet kicks with
  // it first). Empty until the scheme sets it; checkpoints and RESTART.DAT carry it, so that a
  // restart continues exactly where the unbroken run would be.
  std::vector<V> a;

  int size() const { return static_cast<int>(x.size()); }
  bool is_boundary(int i) const { return pmat[i] == 0; }
  int material_count() const;
  void resize_geometry(int n);              // the 1.dat fields
  void allocate_state(Mode mode);           // mass, density and what the mode needs
  // Removes the particles i with gone[i] != 0 from every allocated array, keeping the order
  // of the others; returns how many were removed.
  int remove(const std::vector<char>& gone);
  bool has_pressure() const { return !p.empty(); }
  bool has_stress() const { return stress_allocated; }
  std::size_t bytes() const;                // memory held by the arrays
};

using ParticleSet = ParticleSetOf<2>;
using ParticleSet3 = ParticleSetOf<3>;

extern template struct ParticleSetOf<2>;
extern template struct ParticleSetOf<3>;

}  // namespace sph
