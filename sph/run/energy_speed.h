#pragma once
// The speed the scene's energy allows a material particle, for the health check of every mode
// (issue "numerical defects", item 2: a run that goes wrong must say so). A particle starting
// at speed v0 that falls a height H under gravity, with nothing else feeding it, reaches
// sqrt(v0^2 + 2 g H) at most; walls that move at U can add up to 2 U to what meets them.
//
//   v_E = sqrt(v0_max^2 + 2 max(Phi_start - Phi_reach)) + 2 U_max,   Phi(x) = -g . x
//
// with v0_max the fastest material particle at the start, Phi_start taken over the material
// at the start and Phi_reach over the region it can reach (every particle's bounding box, or
// with OUTFLOW the whole domain it may leave by). A body force that varies (tilt, shaking) is
// bounded by its largest magnitude acting along the region's diagonal.
//
// One particle may exceed v_E legitimately: the pressure of a flow passes energy to its thin
// front, and Ritter's dry-bed front runs at 2 sqrt(g h0), sqrt(2) times v_E. The run driver
// therefore warns at kEnergySpeedWarnFactor v_E: a particle beyond it has been given energy the
// scene does not hold, by the scheme (a pressure spike on a detached particle, a step too large
// for the forces), and the flow near it is not to be trusted.
#include "sph/core/vec.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/body_force.h"

namespace sph::run {

struct EnergySpeed {
  double initial = 0.0;   // fastest material particle at the start [m/s]
  double fall = 0.0;      // the largest drop of potential over g [m]
  double gravity = 0.0;   // the magnitude of the body force used [m/s2]
  double walls = 0.0;     // fastest boundary particle (a prescribed velocity) [m/s]
  double speed() const;   // v_E [m/s]
};

// Over the set as it stands; the reach is the box [lo, hi] the material can move in.
template <int D>
EnergySpeed energy_speed(const ParticleSetOf<D>& s, const Vec<D>& lo, const Vec<D>& hi,
                         const physics::BodyForceOf<D>& body, double time);

constexpr double kEnergySpeedWarnFactor = 2.0;

}  // namespace sph::run
