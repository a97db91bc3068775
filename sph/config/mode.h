#pragma once
// The computation modes: the five of book ch. 3.1, the hydrodynamic program (NNB = 1 water,
// NNB = 2 Bingham soil) and the elasto-plastic program (EP = 1 elastic, EP = 2 Drucker-Prager,
// EP = 3 Modified Cam-Clay), and the soil-water coupled model of book 6.1.4 (NNB = 3: water
// particles, material 1, and elastic soil particles, material 2, that may overlap and exchange
// a drag force).
#include <string>

namespace sph {

enum class Mode { Water, Bingham, Elastic, DruckerPrager, CamClay, SoilWater };

// The single-phase hydrodynamic modes (NNB 1, 2) and the elasto-plastic ones (EP 1-3).
inline bool is_hydrodynamic(Mode m) { return m == Mode::Water || m == Mode::Bingham; }
inline bool is_elastoplastic(Mode m) {
  return m == Mode::Elastic || m == Mode::DruckerPrager || m == Mode::CamClay;
}
// Which particle fields a mode holds: a pressure (and free-surface flag), a stress.
inline bool mode_has_pressure(Mode m) { return is_hydrodynamic(m) || m == Mode::SoilWater; }
inline bool mode_has_stress(Mode m) { return is_elastoplastic(m) || m == Mode::SoilWater; }
// "NNB" or "EP", and the value within that family, as 2.dat writes them.
inline const char* mode_family(Mode m) { return is_elastoplastic(m) ? "EP" : "NNB"; }
inline int mode_value(Mode m) {
  switch (m) {
    case Mode::Water: return 1;
    case Mode::Bingham: return 2;
    case Mode::Elastic: return 1;
    case Mode::DruckerPrager: return 2;
    case Mode::CamClay: return 3;
    case Mode::SoilWater: return 3;
  }
  return 0;
}
// The scene-file word for a mode.
inline const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Water: return "water";
    case Mode::Bingham: return "bingham";
    case Mode::Elastic: return "elastic";
    case Mode::DruckerPrager: return "drucker-prager";
    case Mode::CamClay: return "cam-clay";
    case Mode::SoilWater: return "soil-water";
  }
  return "?";
}
// From family and value (2.dat) or from the scene word; false if unknown.
bool mode_from_code(const std::string& family, long value, Mode& out);
bool mode_from_name(const std::string& name, Mode& out);
inline unsigned mode_bit(Mode m) { return 1u << static_cast<unsigned>(m); }

}  // namespace sph
