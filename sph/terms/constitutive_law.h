#pragma once
// A constitutive law as a unit: chosen once for a run, it updates the stress of the whole
// solid phase in one call (one loop, no per-particle dispatch) and gives the elastic wave
// speed the time step and the artificial viscosity read. Each law is one file
// (linear_elastic_law, drucker_prager_law, cam_clay_law, decaying_elastic_law) over the
// pointwise update of physics/; make_constitutive_law is the registration list (one line per
// law).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sph/config/parameters.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/linear_elastic.h"
#include "sph/physics/stress_fields.h"
#include "sph/physics/velocity_gradient.h"

namespace sph::terms {

template <int D>
class ConstitutiveLawOf {
 public:
  virtual ~ConstitutiveLawOf() = default;
  // The line `dlsph` prints: the Jaumann rate, the law and its constants.
  virtual std::string describe() const = 0;
  // sigma^{n+1} of every particle i with !skip[i]: the Jaumann step (2.92-2.101) of the law
  // over dt from the velocity gradient L[i], the total strain and the plastic strain (and the
  // law's state variables) updated; returns how many particles are on the yield surface.
  virtual int update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
                     const std::vector<char>& skip, double dt,
                     physics::RotationScheme rotation) const = 0;
  // The P-wave speed sqrt((K + 4G/3) / rho) of each particle into c; returns the largest.
  virtual double wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                            std::vector<double>& c) const = 0;
  // True when the wave speed follows the state (and is taken again each step).
  virtual bool wave_speed_varies() const { return false; }
};

// The law of an elasto-plastic mode (EP = 1, 2, 3), or of the soil-water mode's skeleton
// (decaying_elastic_law), with the constants of p. Throws std::invalid_argument when they do
// not make a valid law.
template <int D>
std::unique_ptr<ConstitutiveLawOf<D>> make_constitutive_law(const Parameters& p);

// The wave speed of a law of constant stiffness: one speed sqrt((K + 4G/3) / rho0) for every
// particle; returns it.
double uniform_wave_speed(double K, double G, double rho0, int n, std::vector<double>& c);

// The wave speed of a law whose stiffness follows the state: sqrt((K + 4G/3) / rho_i) with the
// moduli `moduli_of(i)` of each particle into c; returns the largest.
template <class ModuliOf>
double state_wave_speed(int n, const std::vector<double>& rho, std::vector<double>& c,
                        ModuliOf&& moduli_of) {
  c.assign(n, 0.0);
  double cmax = 0.0;
  for (int i = 0; i < n; ++i) {
    const physics::ElasticModuli el = moduli_of(i);
    c[i] = std::sqrt((el.K + 4.0 * el.G / 3.0) / rho[i]);
    cmax = std::max(cmax, c[i]);
  }
  return cmax;
}

}  // namespace sph::terms

