#pragma once
// The terms of the soil-water scheme (book 6.1.4; schemes/soil_water_coupled): two phases that
// overlap, water and soil, and the walls that serve both. Each term reads the pair list of its
// phase (water-water and water-wall, soil-soil and soil-wall, water-soil) and the views the
// scheme keeps of each phase: the porosity at the water particles, the water's intrinsic
// density, the soil's masses and partial densities with the walls as the soil sees them, the
// velocity the walls present to the soil. The scheme evaluates its list in the stages of
// term.h: the density rate, the state that follows from the densities, the forces; the soil's
// law and the implicit drag stay the integrator's. A new term is one file here plus one
// registration line in soil_water_terms.cpp plus its parameter rows.
#include <memory>
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/terms/term.h"

namespace sph::terms {

// The phase of each particle.
enum MixturePhase : char { kWallPhase = 0, kWaterPhase = 1, kSoilPhase = 2 };

template <int D>
struct MixtureOf {
  ParticleSetOf<D>& s;
  const neighbors::PairListOf<Vec<D>>& water;   // water-water and water-wall pairs
  const neighbors::PairListOf<Vec<D>>& soil;    // soil-soil and soil-wall pairs
  const neighbors::PairListOf<Vec<D>>& cross;   // water-soil pairs
  const std::vector<char>& phase;
  const std::vector<char>& water_mask;
  const std::vector<char>& soil_mask;
  const std::vector<char>& wall_mask;
  const std::vector<double>& nloc;      // porosity at the water particles (1 elsewhere)
  std::vector<double>& rho_w;           // water view: intrinsic density; the walls' Tait density
  const std::vector<double>& m_s;       // soil view: masses (the walls soil-like)
  const std::vector<double>& rho_s;     // soil view: partial densities
  const std::vector<Vec<D>>& v_seen;    // the velocity the soil sees (walls: presented)
  const std::vector<double>& c;         // signal speed per particle [m/s]
  std::vector<double>& drho;            // density rate [kg/m3/s]
  std::vector<Vec<D>>& acc;             // acceleration [m/s2], without the body force
  Vec<D> g;                             // body force of the evaluation [m/s2]
  bool has_water = false;               // any water particle
};

template <int D>
class MixtureTermOf {
 public:
  virtual ~MixtureTermOf() = default;
  virtual Stage stage() const = 0;
  virtual std::string describe() const = 0;
  virtual std::string reads() const = 0;
  virtual std::string writes() const = 0;
  virtual void apply(MixtureOf<D>& m) = 0;
};

template <int D>
using MixtureTermListOf = std::vector<std::unique_ptr<MixtureTermOf<D>>>;

// term_line and apply_stage: term.h.

}  // namespace sph::terms
